#pragma once
// The local topology of a hexahedron, defined once for the whole code base.
//
// Corner order is VTK's (= MEDIT's): 0 1 2 3 the bottom quad, counter-clockwise seen
// from above, 4 5 6 7 above them. On the unit cube corner i sits at kCornerLattice[i].
// Faces are counter-clockwise seen from outside. Everything below the primary tables is
// derived from them at compile time, so the tables cannot disagree with each other.

#include <array>
#include <cstdint>

namespace hexforge::kernel::hex {

inline constexpr int kCorners = 8;
inline constexpr int kFaces = 6;
inline constexpr int kEdges = 12;

// Corner positions on the unit cube (x, y, z in {0, 1}).
inline constexpr std::array<std::array<int, 3>, 8> kCornerLattice = {{
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

// f0 bottom (z=0), f1 top (z=1), f2 front (y=0), f3 right (x=1), f4 back (y=1), f5 left (x=0).
inline constexpr std::array<std::array<int, 4>, 6> kFaceCorners = {{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

inline constexpr std::array<int, 6> kOppositeFace = {1, 0, 4, 5, 2, 3};

// Bottom ring, top ring, then the vertical edges.
inline constexpr std::array<std::array<int, 2>, 12> kEdgeCorners = {{
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

// For each corner, its three edge-neighbours ordered so that the edge vectors
// (n0 - c, n1 - c, n2 - c) form a right-handed frame on a positively oriented hex.
// This is the corner convention of Verdict's hex scaled Jacobian.
inline constexpr std::array<std::array<int, 3>, 8> kCornerFrame = {{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

namespace detail {
constexpr bool faceHasCorner(int face, int corner) {
  for (int c : kFaceCorners[face]) if (c == corner) return true;
  return false;
}
constexpr auto makeEdgeIndex() {
  std::array<std::array<int, 8>, 8> index{};
  for (auto& row : index) row.fill(-1);
  for (int e = 0; e < kEdges; ++e) {
    index[kEdgeCorners[e][0]][kEdgeCorners[e][1]] = e;
    index[kEdgeCorners[e][1]][kEdgeCorners[e][0]] = e;
  }
  return index;
}
constexpr auto makeCornerFaces() {
  std::array<std::array<int, 3>, 8> result{};
  for (int c = 0; c < kCorners; ++c) {
    int n = 0;
    for (int f = 0; f < kFaces; ++f) if (faceHasCorner(f, c)) result[c][n++] = f;
  }
  return result;
}
constexpr auto makeEdgeFaces() {
  std::array<std::array<int, 2>, 12> result{};
  for (int e = 0; e < kEdges; ++e) {
    int n = 0;
    for (int f = 0; f < kFaces; ++f)
      if (faceHasCorner(f, kEdgeCorners[e][0]) && faceHasCorner(f, kEdgeCorners[e][1])) result[e][n++] = f;
  }
  return result;
}
constexpr auto makeFaceEdges() {
  std::array<std::array<int, 4>, 6> result{};
  auto index = makeEdgeIndex();
  for (int f = 0; f < kFaces; ++f)
    for (int k = 0; k < 4; ++k) result[f][k] = index[kFaceCorners[f][k]][kFaceCorners[f][(k + 1) % 4]];
  return result;
}
}  // namespace detail

// kEdgeIndex[a][b] = local edge joining corners a and b, or -1.
inline constexpr auto kEdgeIndex = detail::makeEdgeIndex();
// The three faces meeting at each corner (ascending).
inline constexpr auto kCornerFaces = detail::makeCornerFaces();
// The two faces containing each edge (ascending).
inline constexpr auto kEdgeFaces = detail::makeEdgeFaces();
// Edge k of face f joins face corners k and k+1.
inline constexpr auto kFaceEdges = detail::makeFaceEdges();

// Index of `corner` within kFaceCorners[face], or -1.
constexpr int cornerSlotInFace(int face, int corner) {
  for (int k = 0; k < 4; ++k) if (kFaceCorners[face][k] == corner) return k;
  return -1;
}

}  // namespace hexforge::kernel::hex
