#pragma once
// Private to storage/: the hexahedron as OpenVolumeMesh sees it. OpenVolumeMesh's half-faces
// point into their cell (meshio's OVM module, by an OpenVolumeMesh author, builds hexes that
// way), so a cell's half-face for Hexforge's local face f is kFaceCorners[f] reversed, kept
// starting at the same corner: f0 (0,3,2,1) is (0,1,2,3), VTK's bottom as the cell sees it.
// The reader takes a cell's first half-face as its bottom and its first vertex as corner 0.

#include <array>

#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::storage::detail {

inline constexpr std::array<std::array<int, 4>, 6> kInwardFaceCorners = [] {
  std::array<std::array<int, 4>, 6> inward{};
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) inward[f][k] = kernel::hex::kFaceCorners[f][(4 - k) % 4];
  return inward;
}();

}  // namespace hexforge::storage::detail
