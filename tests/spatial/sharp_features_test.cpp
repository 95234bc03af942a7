// Sharp features of a target: which edges are sharp, how they chain between corners, and
// the closest point of a curve — on surfaces whose answer is known (a box, a cylinder, a
// surface with a hole), exactly.

#include <gtest/gtest.h>

#include "hexforge/spatial/sharp_features.hpp"
#include "target_shapes.hpp"

namespace hexforge::spatial {
namespace {

using kernel::TriangleSurface;
using kernel::Vec3;

// The unit cube's surface, two triangles a face, outward.
TriangleSurface box() {
  TriangleSurface s;
  for (int i = 0; i < 8; ++i) s.points.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  const std::array<std::array<std::uint32_t, 4>, 6> faces{{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (const auto& f : faces) {
    s.triangles.push_back({f[0], f[1], f[2]});
    s.triangles.push_back({f[0], f[2], f[3]});
  }
  return s;
}

TEST(SharpFeatures, ABoxHasTwelveEdgesBetweenEightCorners) {
  const SharpFeatures f = sharpFeatures(box(), 30);
  EXPECT_EQ(f.sharpEdges, 12u);  // the face diagonals are flat
  EXPECT_EQ(f.corners, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  ASSERT_EQ(f.curves.size(), 12u);
  for (const FeatureCurve& c : f.curves) {
    EXPECT_FALSE(c.closed);
    EXPECT_EQ(c.points.size(), 2u);
  }
  // Over 90 degrees nothing is sharp.
  EXPECT_TRUE(sharpFeatures(box(), 95).curves.empty());
}

TEST(SharpFeatures, ACylindersRimsAreTwoClosedCurvesWithoutCorners) {
  const TriangleSurface c = hexforge::test::cylinder(1, 2, 64, 4, 3);
  const SharpFeatures f = sharpFeatures(c, 30);
  EXPECT_TRUE(f.corners.empty());
  ASSERT_EQ(f.curves.size(), 2u);
  for (const FeatureCurve& curve : f.curves) {
    EXPECT_TRUE(curve.closed);
    EXPECT_EQ(curve.points.size(), 64u);
    const double z = c.points[curve.points.front()].z();
    for (std::uint32_t p : curve.points) EXPECT_EQ(c.points[p].z(), z);
    EXPECT_NEAR(curveLength(c.points, curve), 64 * 2 * std::sin(3.14159265358979323846 / 64), 1e-12);
  }
  // The closest point of a rim: on its polyline, the chord between two rim points.
  const CurvePoint q = closestPointOnCurve(c.points, f.curves[0], Vec3(2, 0, c.points[f.curves[0].points[0]].z()));
  EXPECT_NEAR(q.distance, 1, 1e-12);
}

TEST(SharpFeatures, AHolesRimIsSharpWhateverTheAngle) {
  TriangleSurface s = box();
  s.triangles.pop_back();  // one triangle gone: its three edges border a hole
  const SharpFeatures f = sharpFeatures(s, 179);
  EXPECT_EQ(f.sharpEdges, 3u);
  ASSERT_EQ(f.curves.size(), 1u);
  EXPECT_TRUE(f.curves[0].closed);
  EXPECT_EQ(f.curves[0].points.size(), 3u);
}

}  // namespace
}  // namespace hexforge::spatial
