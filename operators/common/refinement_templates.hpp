#pragma once
// Refinement templates as data: each child hex is its 8 corners on the integer lattice
// 0..n of the parent (VTK corner order, positively oriented in the parent's frame).
// The refine operators and make-conforming's adapters share this one representation;
// the code that turns lattice points into vertices (lattice_vertices.hpp) knows no
// template.

#include <array>
#include <span>

#include "common/lattice.hpp"

namespace hexforge::operators {

using ChildCorners = std::array<LatticePoint, 8>;

struct RefinementTemplate {
  const char* name;
  int resolution;  // lattice 0..resolution
  std::span<const ChildCorners> children;
};

namespace detail {
// The n^3 children of a regular n×n×n split, x fastest, then y, then z.
template <int N>
constexpr std::array<ChildCorners, N * N * N> gridChildren() {
  std::array<ChildCorners, N * N * N> out{};
  int child = 0;
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i, ++child)
        for (int c = 0; c < 8; ++c) {
          const auto& l = kernel::hex::kCornerLattice[c];
          out[child][c] = {i + l[0], j + l[1], k + l[2]};
        }
  return out;
}
}  // namespace detail

inline constexpr auto kGrid2Children = detail::gridChildren<2>();
inline constexpr auto kGrid3Children = detail::gridChildren<3>();

// Face refinement (the ISS09 scheme of the HexBox paper, Fig. 3 right) written for face
// f0 (lattice z = 0), depth along +z. The face becomes five quads: the central one
// [1,2]^2 and four trapezoids around it. The central quad is extruded a third of the way
// in; four lateral hexes join each side of the face to the inner quad and to the
// opposite face, and one hex fills the rest up to the opposite face, which (like the
// four side faces) stays whole — so only the neighbour across f0 sees new vertices.
inline constexpr std::array<ChildCorners, 6> kFaceRefineChildren = {{
    // central: the inner face quad, extruded to depth 1
    {{{1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {1, 1, 1}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1}}},
    // opposite: from the inner quad at depth 1 to the whole far face z = 3
    {{{1, 1, 1}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1}, {0, 0, 3}, {3, 0, 3}, {3, 3, 3}, {0, 3, 3}}},
    // lateral y = 0, then its quarter turns about the face normal: x = 3, y = 3, x = 0
    {{{0, 0, 0}, {3, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 0, 3}, {3, 0, 3}, {2, 1, 1}, {1, 1, 1}}},
    {{{3, 0, 0}, {3, 3, 0}, {2, 2, 0}, {2, 1, 0}, {3, 0, 3}, {3, 3, 3}, {2, 2, 1}, {2, 1, 1}}},
    {{{3, 3, 0}, {0, 3, 0}, {1, 2, 0}, {2, 2, 0}, {3, 3, 3}, {0, 3, 3}, {1, 2, 1}, {2, 2, 1}}},
    {{{0, 3, 0}, {0, 0, 0}, {1, 1, 0}, {1, 2, 0}, {0, 3, 3}, {0, 0, 3}, {1, 1, 1}, {1, 2, 1}}},
}};
// The face of the reference orientation that face refinement splits.
inline constexpr int kFaceRefineFace = 0;

// ---- make-conforming's transition templates (Ito, Shih & Soni 2009, as used by HexBox) ----
// A coarse hex next to a 3-refined region sees either one edge split in three (an edge
// neighbour) or one face split 3×3 (a face neighbour). Each template conforms to that
// split and keeps the hex's other faces whole, except the faces that contain a split
// edge: those get the "T" pattern — the split edge, two points two thirds of the way
// across the face, and the opposite edge whole. Both sides of a shared face derive the T
// from the shared edge alone, so an edge template, a face template's side and another
// face template's side all meet conformingly.

namespace detail {
// The face template's first layer: the 9 hexes on the 3×3 face z = 0, each reaching up
// to a "dish" point above its lattice corner: the parent's corner (height 3) above a
// corner, the T point (height 2) above an edge point, height 1 above an interior point.
constexpr LatticePoint dish(int i, int j) {
  const int onBoundary = (i == 0 || i == 3) + (j == 0 || j == 3);
  return {i, j, onBoundary == 2 ? 3 : onBoundary == 1 ? 2 : 1};
}
constexpr std::array<ChildCorners, 13> faceTransitionChildren() {
  std::array<ChildCorners, 13> out{};
  int child = 0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i, ++child)
      out[child] = {{{i, j, 0}, {i + 1, j, 0}, {i + 1, j + 1, 0}, {i, j + 1, 0},
                     dish(i, j), dish(i + 1, j), dish(i + 1, j + 1), dish(i, j + 1)}};
  // Above the dish, four hexes: the middle one spans the centre cell and the two dish
  // cells at y = 0 and y = 3 up to the T points of those faces; the two side ones take
  // the dish cells at x = 0 / x = 3 with the corner cells beside them; the cap joins the
  // T points to the whole far face.
  out[child++] = {{dish(1, 1), dish(2, 1), dish(2, 2), dish(1, 2), {1, 0, 2}, {2, 0, 2}, {2, 3, 2}, {1, 3, 2}}};
  out[child++] = {{dish(0, 1), dish(1, 1), dish(1, 2), dish(0, 2), {0, 0, 3}, {1, 0, 2}, {1, 3, 2}, {0, 3, 3}}};
  out[child++] = {{dish(2, 1), dish(3, 1), dish(3, 2), dish(2, 2), {2, 0, 2}, {3, 0, 3}, {3, 3, 3}, {2, 3, 2}}};
  out[child++] = {{{1, 0, 2}, {2, 0, 2}, {2, 3, 2}, {1, 3, 2}, {0, 0, 3}, {3, 0, 3}, {3, 3, 3}, {0, 3, 3}}};
  return out;
}
}  // namespace detail

// One face split 3×3: written for face f0 (z = 0).
inline constexpr auto kFaceTransitionChildren = detail::faceTransitionChildren();
inline constexpr int kFaceTransitionFace = 0;

// One edge split in three: written for the edge from corner 0 to corner 1 (along x, on
// faces z = 0 and y = 0). A column of three hexes around the edge (a box in the middle,
// at each end a hex widening to the whole end face) and two hexes filling the rest, split
// by the diagonal plane y = z.
inline constexpr std::array<ChildCorners, 5> kEdgeTransitionChildren = {{
    {{{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 3, 0}, {0, 0, 3}, {1, 0, 2}, {1, 2, 2}, {0, 3, 3}}},
    {{{1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 2, 0}, {1, 0, 2}, {2, 0, 2}, {2, 2, 2}, {1, 2, 2}}},
    {{{2, 0, 0}, {3, 0, 0}, {3, 3, 0}, {2, 2, 0}, {2, 0, 2}, {3, 0, 3}, {3, 3, 3}, {2, 2, 2}}},
    {{{1, 2, 0}, {2, 2, 0}, {3, 3, 0}, {0, 3, 0}, {1, 2, 2}, {2, 2, 2}, {3, 3, 3}, {0, 3, 3}}},
    {{{1, 2, 2}, {2, 2, 2}, {3, 3, 3}, {0, 3, 3}, {1, 0, 2}, {2, 0, 2}, {3, 0, 3}, {0, 0, 3}}},
}};
inline constexpr std::array<int, 2> kEdgeTransitionCorners = {0, 1};

inline constexpr RefinementTemplate kSubdivide2Template{"2x2x2", 2, kGrid2Children};
inline constexpr RefinementTemplate kRefine3Template{"3x3x3", 3, kGrid3Children};
inline constexpr RefinementTemplate kFaceRefineTemplate{"face", 3, kFaceRefineChildren};
inline constexpr RefinementTemplate kFaceTransitionTemplate{"face transition", 3, kFaceTransitionChildren};
inline constexpr RefinementTemplate kEdgeTransitionTemplate{"edge transition", 3, kEdgeTransitionChildren};

}  // namespace hexforge::operators
