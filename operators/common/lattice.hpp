#pragma once
// Integer lattice coordinates inside one hex. A refinement of resolution n places points
// at (i, j, k) with 0 <= i, j, k <= n; hex corner c sits at n * kCornerLattice[c]. Every
// refinement template, and the rotations that orient them, speak this language, so a
// template is data (lattice points) and never a list of vertex ids.

#include <array>

#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::operators {

using LatticePoint = std::array<int, 3>;

namespace lattice {

namespace hex = kernel::hex;

// Corner c of a hex whose lattice position is `unit` (each coordinate 0 or 1), or -1.
constexpr int cornerAt(const LatticePoint& unit) {
  for (int c = 0; c < hex::kCorners; ++c)
    if (hex::kCornerLattice[c] == unit) return c;
  return -1;
}

namespace detail {
constexpr auto makeFaceOfAxisSide() {
  std::array<std::array<int, 2>, 3> out{};
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int f = 0; f < hex::kFaces; ++f) {
        bool all = true;
        for (int c : hex::kFaceCorners[f]) all = all && hex::kCornerLattice[c][axis] == side;
        if (all) out[axis][side] = f;
      }
  return out;
}
}  // namespace detail

// kFaceOfAxisSide[axis][side]: the local face on which lattice coordinate `axis` is 0
// (side 0) or n (side 1).
inline constexpr auto kFaceOfAxisSide = detail::makeFaceOfAxisSide();

// Position of lattice point p in the flat (n+1)^3 array of one hex.
constexpr int index(const LatticePoint& p, int n) { return p[0] + (n + 1) * (p[1] + (n + 1) * p[2]); }

constexpr bool onBoundary(int coordinate, int n) { return coordinate == 0 || coordinate == n; }

}  // namespace lattice
}  // namespace hexforge::operators
