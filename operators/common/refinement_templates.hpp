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

inline constexpr RefinementTemplate kSubdivide2Template{"2x2x2", 2, kGrid2Children};
inline constexpr RefinementTemplate kRefine3Template{"3x3x3", 3, kGrid3Children};
inline constexpr RefinementTemplate kFaceRefineTemplate{"face", 3, kFaceRefineChildren};

}  // namespace hexforge::operators
