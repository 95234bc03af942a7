// The refinement templates are data; these checks are what makes the data right: every
// child positive, the children tile the parent (volume, and every child face is either
// shared with another child or lies on the parent's boundary), and the face template
// splits only its face, whichever way a rotation turns it.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "common/hex_rotations.hpp"
#include "common/refinement_templates.hpp"
#include "hexforge/kernel/quality.hpp"
#include "operator_test_support.hpp"

namespace hexforge::operators {
namespace {

namespace hex = kernel::hex;
using kernel::Vec3;

std::array<Vec3, 8> childCorners(const ChildCorners& child, int n, const HexRotation& r = kHexRotations[0]) {
  std::array<Vec3, 8> p;
  for (int c = 0; c < 8; ++c) {
    const auto l = r.apply(child[c], n);
    p[c] = Vec3(l[0], l[1], l[2]) / double(n);
  }
  return p;
}

using Quad = std::array<LatticePoint, 4>;
Quad sortedFace(const ChildCorners& child, int f, const HexRotation& r, int n) {
  Quad q;
  for (int k = 0; k < 4; ++k) q[k] = r.apply(child[hex::kFaceCorners[f][k]], n);
  std::sort(q.begin(), q.end());
  return q;
}

// Child faces not shared by two children, grouped by the parent face they lie on (-1: none).
std::map<int, int> unsharedFacesByParentFace(const RefinementTemplate& t, const HexRotation& r) {
  std::map<Quad, int> uses;
  for (const auto& child : t.children)
    for (int f = 0; f < 6; ++f) ++uses[sortedFace(child, f, r, t.resolution)];
  std::map<int, int> out;
  for (const auto& [q, n] : uses) {
    EXPECT_LE(n, 2);
    if (n == 2) continue;
    int parentFace = -1;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
        if (std::all_of(q.begin(), q.end(), [&](const LatticePoint& p) { return p[axis] == side * t.resolution; }))
          parentFace = lattice::kFaceOfAxisSide[axis][side];
    ++out[parentFace];
  }
  return out;
}

void expectTiling(const RefinementTemplate& t, const HexRotation& r = kHexRotations[0]) {
  double volume = 0;
  for (const auto& child : t.children) {
    const auto p = childCorners(child, t.resolution, r);
    EXPECT_TRUE(kernel::cornersPositive(p)) << t.name;
    volume += test::hexVolume(p);
  }
  EXPECT_NEAR(volume, 1.0, 1e-12) << t.name;
  EXPECT_EQ(unsharedFacesByParentFace(t, r).count(-1), 0u) << t.name << ": a child face is exposed inside the parent";
}

TEST(RefinementTemplates, GridTemplatesTileTheParent) {
  EXPECT_EQ(kSubdivide2Template.children.size(), 8u);
  EXPECT_EQ(kRefine3Template.children.size(), 27u);
  expectTiling(kSubdivide2Template);
  expectTiling(kRefine3Template);
  for (const auto& [face, count] : unsharedFacesByParentFace(kRefine3Template, kHexRotations[0])) EXPECT_EQ(count, 9);
}

TEST(RefinementTemplates, FaceRefinementSplitsOnlyItsFaceIntoFiveUnderEveryRotation) {
  EXPECT_EQ(kFaceRefineTemplate.children.size(), 6u);
  for (const auto& r : kHexRotations) {
    expectTiling(kFaceRefineTemplate, r);
    const auto byFace = unsharedFacesByParentFace(kFaceRefineTemplate, r);
    for (int f = 0; f < 6; ++f) EXPECT_EQ(byFace.at(f), f == r.face[kFaceRefineFace] ? 5 : 1);
  }
}

TEST(RefinementTemplates, FaceRefinementUsesFourFacePointsAndFourInteriorPointsAtAThirdDepth) {
  std::set<LatticePoint> points;
  for (const auto& child : kFaceRefineTemplate.children)
    for (const auto& p : child) points.insert(p);
  EXPECT_EQ(points.size(), 16u);  // 8 corners + 4 on the face + 4 inside
  for (const auto& p : points) {
    const bool corner = std::all_of(p.begin(), p.end(), [](int x) { return x == 0 || x == 3; });
    if (!corner) {
      EXPECT_TRUE(p[2] == 0 || p[2] == 1) << p[0] << p[1] << p[2];
    }
  }
}

// The lattice points a template puts on parent face f (corners included).
std::set<LatticePoint> pointsOnFace(const RefinementTemplate& t, int f) {
  std::set<LatticePoint> out;
  int axis = 0, side = 0;
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s)
      if (lattice::kFaceOfAxisSide[a][s] == f) axis = a, side = s;
  for (const auto& child : t.children)
    for (const auto& p : child)
      if (p[axis] == side * t.resolution) out.insert(p);
  return out;
}

// The T pattern on the face of the parent containing the split edge from corner a to
// corner b: the 4 face corners, the edge's 2 inner points, and 2 points two thirds of the
// way across the face from the edge.
std::set<LatticePoint> tPattern(int f, int a, int b) {
  std::set<LatticePoint> out;
  for (int c : hex::kFaceCorners[f]) out.insert({3 * hex::kCornerLattice[c][0], 3 * hex::kCornerLattice[c][1], 3 * hex::kCornerLattice[c][2]});
  const auto& la = hex::kCornerLattice[a];
  const auto& lb = hex::kCornerLattice[b];
  // The face corner next to a that is not b gives the direction across the face.
  int across = -1;
  for (int c : hex::kFaceCorners[f])
    if (c != a && c != b && hex::kEdgeIndex[a][c] >= 0) across = c;
  const auto& lc = hex::kCornerLattice[across];
  for (int t = 1; t <= 2; ++t)
    for (int depth : {0, 2}) {
      LatticePoint p;
      for (int d = 0; d < 3; ++d) p[d] = 3 * la[d] + t * (lb[d] - la[d]) + depth * (lc[d] - la[d]);
      out.insert(p);
    }
  return out;
}

TEST(TransitionTemplates, EdgeTemplateTilesItsParentUnderEveryRotation) {
  EXPECT_EQ(kEdgeTransitionTemplate.children.size(), 5u);
  for (const auto& r : kHexRotations) expectTiling(kEdgeTransitionTemplate, r);
}

TEST(TransitionTemplates, FaceTemplateTilesItsParentUnderEveryRotation) {
  EXPECT_EQ(kFaceTransitionTemplate.children.size(), 13u);
  for (const auto& r : kHexRotations) expectTiling(kFaceTransitionTemplate, r);
}

TEST(TransitionTemplates, EdgeTemplatePutsTheTOnBothFacesOfItsEdgeAndKeepsTheOthersWhole) {
  const auto [a, b] = kEdgeTransitionCorners;
  const auto byFace = unsharedFacesByParentFace(kEdgeTransitionTemplate, kHexRotations[0]);
  for (int f = 0; f < 6; ++f) {
    const bool onEdge = hex::kEdgeFaces[hex::kEdgeIndex[a][b]][0] == f || hex::kEdgeFaces[hex::kEdgeIndex[a][b]][1] == f;
    EXPECT_EQ(byFace.at(f), onEdge ? 4 : 1) << "face " << f;
    if (onEdge) {
      EXPECT_EQ(pointsOnFace(kEdgeTransitionTemplate, f), tPattern(f, a, b)) << "face " << f;
    } else {
      EXPECT_EQ(pointsOnFace(kEdgeTransitionTemplate, f).size(), 4u) << "face " << f;
    }
  }
}

TEST(TransitionTemplates, FaceTemplateSplitsItsFace3x3PutsTheTOnItsSidesAndKeepsTheFarFaceWhole) {
  const int split = kFaceTransitionFace;
  const auto byFace = unsharedFacesByParentFace(kFaceTransitionTemplate, kHexRotations[0]);
  EXPECT_EQ(byFace.at(split), 9);
  EXPECT_EQ(pointsOnFace(kFaceTransitionTemplate, split).size(), 16u);
  EXPECT_EQ(byFace.at(hex::kOppositeFace[split]), 1);
  for (int f = 0; f < 6; ++f) {
    if (f == split || f == hex::kOppositeFace[split]) continue;
    // The side's split edge is the one it shares with the split face.
    int e = hex::kFaceEdges[f][0];
    for (int k : hex::kFaceEdges[f])
      if (hex::kEdgeFaces[k][0] == split || hex::kEdgeFaces[k][1] == split) e = k;
    EXPECT_EQ(byFace.at(f), 4) << "face " << f;
    EXPECT_EQ(pointsOnFace(kFaceTransitionTemplate, f), tPattern(f, hex::kEdgeCorners[e][0], hex::kEdgeCorners[e][1]))
        << "face " << f;
  }
}

TEST(TransitionTemplates, EveryChildStaysPositiveInASkewedConvexParent) {
  // Trilinear placement in a convex but far from cubic parent: no inverted child.
  const std::array<Vec3, 8> parent = {Vec3(0, 0, 0),     Vec3(2, 0.2, 0),   Vec3(2.4, 1.6, 0.1), Vec3(-0.2, 1.1, 0),
                                      Vec3(0.1, 0.1, 1), Vec3(1.7, 0.3, 1.3), Vec3(2.0, 1.4, 1.2), Vec3(0.0, 1.2, 0.9)};
  for (const RefinementTemplate* t : {&kEdgeTransitionTemplate, &kFaceTransitionTemplate})
    for (const auto& r : kHexRotations)
      for (const auto& child : t->children) {
        std::array<Vec3, 8> p;
        for (int c = 0; c < 8; ++c) {
          const auto l = r.apply(child[c], 3);
          Vec3 x = Vec3::Zero();
          for (int k = 0; k < 8; ++k) {
            double w = 1;
            for (int d = 0; d < 3; ++d) w *= hex::kCornerLattice[k][d] ? l[d] / 3.0 : 1 - l[d] / 3.0;
            x += w * parent[k];
          }
          p[c] = x;
        }
        EXPECT_GT(kernel::scaledJacobian(p), 0.0) << t->name;
      }
}

}  // namespace
}  // namespace hexforge::operators
