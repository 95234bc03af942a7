#pragma once
// A small mesh with awkward numbers, shared by the VTK tests.

#include <limits>

#include "hexforge/storage/vtk.hpp"

namespace hexforge::storage::test {

inline VtkHexMesh twoHexes() {
  VtkHexMesh m;
  m.points = {{0, 0, 0},
              {1, 0, 0},
              {1, 1, 0},
              {0, 1, 0},
              {0, 0, 1},
              {1, 0, 1},
              {1, 1, 1},
              {0, 1, 1},
              {2, 1e-300, -0.0},
              {2, 0.1 + 0.2, 0},
              {2, 1, std::numeric_limits<double>::denorm_min()},
              {2, -1.0 / 3.0, 1}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}, {1, 8, 9, 2, 5, 11, 10, 6}};
  m.cellData = {{"scaled_jacobian", {1.0, 0.12345678901234568}}, {"hex_index", {0, 1}}};
  return m;
}

}  // namespace hexforge::storage::test
