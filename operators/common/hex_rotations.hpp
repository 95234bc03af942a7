#pragma once
// The 24 proper rotations of a hexahedron, generated at compile time from the corner
// lattice of hex_tables.hpp. Templates (refinement, and make-conforming's adapters) are
// written once in a reference orientation; a rotation carries a template onto any face,
// edge or corner of a real hex. Each rotation is a signed axis permutation acting on
// lattice points of any resolution n, plus the corner and face permutations it induces.

#include <array>

#include "common/lattice.hpp"

namespace hexforge::operators {

struct HexRotation {
  // Image of a lattice point: out[d] = flip[d] ? n - p[axis[d]] : p[axis[d]].
  std::array<int, 3> axis{};
  std::array<bool, 3> flip{};
  std::array<int, 8> corner{};  // corner[c]: the corner that corner c is carried to
  std::array<int, 6> face{};    // face[f]: the face that face f is carried to

  constexpr LatticePoint apply(const LatticePoint& p, int n) const {
    LatticePoint out{};
    for (int d = 0; d < 3; ++d) out[d] = flip[d] ? n - p[axis[d]] : p[axis[d]];
    return out;
  }
};

namespace detail {

constexpr int permutationSign(const std::array<int, 3>& p) {
  int inversions = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) inversions += p[i] > p[j];
  return inversions % 2 ? -1 : 1;
}

constexpr int faceWithCorners(const std::array<int, 4>& corners) {
  for (int f = 0; f < kernel::hex::kFaces; ++f) {
    int hits = 0;
    for (int c : corners)
      for (int g : kernel::hex::kFaceCorners[f]) hits += c == g;
    if (hits == 4) return f;
  }
  return -1;
}

constexpr auto makeHexRotations() {
  std::array<HexRotation, 24> out{};
  int count = 0;
  constexpr std::array<std::array<int, 3>, 6> kPermutations = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& axis : kPermutations)
    for (int flips = 0; flips < 8; ++flips) {
      HexRotation r;
      r.axis = axis;
      int sign = permutationSign(axis);
      for (int d = 0; d < 3; ++d) {
        r.flip[d] = (flips >> d) & 1;
        if (r.flip[d]) sign = -sign;
      }
      if (sign < 0) continue;  // a reflection: it would turn hexes inside out
      for (int c = 0; c < kernel::hex::kCorners; ++c) r.corner[c] = lattice::cornerAt(r.apply(kernel::hex::kCornerLattice[c], 1));
      for (int f = 0; f < kernel::hex::kFaces; ++f) {
        std::array<int, 4> image{};
        for (int k = 0; k < 4; ++k) image[k] = r.corner[kernel::hex::kFaceCorners[f][k]];
        r.face[f] = faceWithCorners(image);
      }
      out[count++] = r;
    }
  return out;
}

}  // namespace detail

// Identity first; the order is fixed (it decides which of the four rotations taking one
// face to another is used, hence vertex ids).
inline constexpr std::array<HexRotation, 24> kHexRotations = detail::makeHexRotations();

// The first rotation that carries face `from` to face `to`.
constexpr const HexRotation& rotationTakingFace(int from, int to) {
  for (const HexRotation& r : kHexRotations)
    if (r.face[from] == to) return r;
  return kHexRotations[0];  // unreachable: every face reaches every face
}

}  // namespace hexforge::operators
