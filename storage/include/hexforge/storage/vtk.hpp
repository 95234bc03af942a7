#pragma once
// VTK hexahedral meshes: legacy `.vtk` and XML `.vtu` (hexahedron cells, VTK type 12),
// written and read.

#include <array>
#include <filesystem>
#include <string_view>
#include <cstdint>
#include <string>
#include <vector>

#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

// The value types Hexforge writes: doubles for quality, and the small integer types that
// carry groups (docs/mesh-formats.md, "VTK"): UInt8 0/1 for hex groups and node sets, Int8
// face masks for side sets.
enum class VtkScalarType : std::uint8_t { Float64, UInt8, Int8 };

struct CellScalar {
  std::string name;            // e.g. "scaled_jacobian"
  std::vector<double> values;  // one per cell (or point); integer types hold whole numbers
  VtkScalarType type = VtkScalarType::Float64;
};

struct VtkHexMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::uint32_t, 8>> hexes;  // 0-based, VTK order
  std::vector<CellScalar> cellData;
  std::vector<CellScalar> pointData;  // one value per point each
};

std::string formatVtkLegacy(const VtkHexMesh& mesh);  // ASCII legacy format, version 4.2 header
std::string formatVtu(const VtkHexMesh& mesh);        // XML UnstructuredGrid, ASCII data arrays

// A GroupedSoup as Hexforge writes it to VTK: the cells' scaled Jacobian, then one array
// per group (hex groups UInt8 0/1 and side sets Int8 face masks as cell data, node sets
// UInt8 0/1 as point data; docs/mesh-formats.md, "VTK").
VtkHexMesh vtkHexMesh(const GroupedSoup& mesh);

// Readers: hexahedral cells (VTK type 12) only; the group arrays above become groups and
// other arrays are ignored with a note. FileError(sourceName, line, problem) on anything
// malformed, nothing returned. Legacy: ASCII, file versions 2 to 5.1 (CELLS with counts or
// with OFFSETS/CONNECTIVITY), SCALARS and FIELD arrays. VTU: UnstructuredGrid, one Piece,
// arrays in ascii or inline binary (base64, raw or vtkZLibDataCompressor, UInt32 or UInt64
// headers, either byte order); appended data is refused.
GroupedSoup parseVtkLegacy(std::string_view text, const std::string& sourceName);
GroupedSoup readVtkLegacy(const std::filesystem::path& path);
GroupedSoup parseVtu(std::string_view text, const std::string& sourceName);
GroupedSoup readVtu(const std::filesystem::path& path);

}  // namespace hexforge::storage
