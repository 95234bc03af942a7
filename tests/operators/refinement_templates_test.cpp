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

}  // namespace
}  // namespace hexforge::operators
