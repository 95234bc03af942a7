#pragma once
// Private to storage/: VTK data as the readers find it, and how groups travel as VTK arrays
// (docs/mesh-formats.md, "VTK"): a hex group is a UInt8 cell array holding 1 for members, a
// side set an Int8 cell array holding each hex's mask of faces in the set (bit f = local
// face f), a node set a UInt8 point array holding 1 for members.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage::detail {

struct VtkArray {
  std::string name;
  std::string type;  // VTU's names: "UInt8", "Int8", "Int32", "Float64", …
  std::size_t components = 1;
  std::vector<double> values;  // tuples × components
};

struct VtkRead {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::uint32_t, 8>> hexes;
  std::vector<VtkArray> cellArrays, pointArrays;
  std::vector<std::string> notes;
};

// The group arrays become groups (in array order: cell arrays, then point arrays); every
// other array is noted as ignored, except scaled_jacobian, which Hexforge writes itself.
GroupedSoup groupedFromVtk(VtkRead read);

// The cells from VTK's arrays (`ends[i]` = where cell i's points end in `connectivity`):
// every cell must be a hexahedron (type 12 with 8 points) of distinct points in 0..points-1.
// `fail` throws the FileError, worded by the caller's location.
std::vector<std::array<std::uint32_t, 8>> vtkHexCells(const std::vector<double>& ends,
                                                      const std::vector<double>& connectivity,
                                                      const std::vector<double>& types, std::size_t points,
                                                      const std::function<void(const std::string&)>& fail);

// VTK's cell type names, for messages ("tetra" for 10); "unknown" for others.
const char* vtkCellTypeName(std::int64_t type);

}  // namespace hexforge::storage::detail
