#pragma once
// Which children of a 3×3×3 refinement (kGrid3Children order, x fastest, in the parent's
// own frame: a child's local face f lies on the parent's face f) touch each local face
// (9) and each local edge (3) of the parent. Derived once from the corner lattice.

#include <array>

#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::operators::conform {

namespace hex = kernel::hex;

struct GridTouching {
  std::array<std::array<int, 9>, 6> face{};
  std::array<std::array<int, 3>, 12> edge{};
};

constexpr GridTouching makeGridTouching() {
  GridTouching t;
  for (int f = 0; f < 6; ++f) {
    int n = 0;
    for (int k = 0; k < 27; ++k) {
      const int cell[3] = {k % 3, (k / 3) % 3, k / 9};
      bool on = true;
      for (int c : hex::kFaceCorners[f])
        for (int d = 0; d < 3; ++d) {
          // The face is where every one of its corners agrees on coordinate d.
          bool agree = true;
          for (int c2 : hex::kFaceCorners[f]) agree = agree && hex::kCornerLattice[c2][d] == hex::kCornerLattice[c][d];
          if (agree) on = on && cell[d] == 2 * hex::kCornerLattice[c][d];
        }
      if (on) t.face[f][n++] = k;
    }
  }
  for (int e = 0; e < 12; ++e) {
    const auto& a = hex::kCornerLattice[hex::kEdgeCorners[e][0]];
    const auto& b = hex::kCornerLattice[hex::kEdgeCorners[e][1]];
    int n = 0;
    for (int k = 0; k < 27; ++k) {
      const int cell[3] = {k % 3, (k / 3) % 3, k / 9};
      bool on = true;
      for (int d = 0; d < 3; ++d)
        if (a[d] == b[d]) on = on && cell[d] == 2 * a[d];
      if (on) t.edge[e][n++] = k;
    }
  }
  return t;
}
inline constexpr GridTouching kGridTouching = makeGridTouching();


}  // namespace hexforge::operators::conform
