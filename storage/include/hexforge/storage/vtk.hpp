#pragma once
// VTK export of hexahedral meshes: legacy `.vtk` and XML `.vtu` (hexahedron cells, VTK type 12).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hexforge::storage {

struct CellScalar {
  std::string name;            // e.g. "scaled_jacobian"
  std::vector<double> values;  // one per cell
};

struct VtkHexMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::uint32_t, 8>> hexes;  // 0-based, VTK order
  std::vector<CellScalar> cellData;
};

std::string formatVtkLegacy(const VtkHexMesh& mesh);  // ASCII legacy format, version 4.2 header
std::string formatVtu(const VtkHexMesh& mesh);        // XML UnstructuredGrid, ASCII data arrays

}  // namespace hexforge::storage
