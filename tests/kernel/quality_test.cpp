#include <gtest/gtest.h>

#include <cmath>

#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"

using namespace hexforge::kernel;

namespace {
std::array<Vec3, 8> unitCube() {
  const auto soup = makeGrid(1, 1, 1);
  std::array<Vec3, 8> p;
  for (int c = 0; c < 8; ++c) p[c] = soup.points[soup.hexes[0][c]];
  return p;
}
}  // namespace

TEST(ScaledJacobian, UnitCubeIsOne) { EXPECT_DOUBLE_EQ(scaledJacobian(unitCube()), 1.0); }

TEST(ScaledJacobian, ScaleAndTranslationInvariant) {
  auto p = unitCube();
  for (auto& x : p) x = x * 7.5 + Vec3(3, -2, 1);
  EXPECT_NEAR(scaledJacobian(p), 1.0, 1e-15);
}

TEST(ScaledJacobian, ShearedHexHasKnownValue) {
  for (double s : {0.25, 1.0, 3.0}) {
    auto p = unitCube();
    for (int c = 4; c < 8; ++c) p[c].x() += s;
    EXPECT_NEAR(scaledJacobian(p), 1.0 / std::sqrt(1 + s * s), 1e-14) << "shear " << s;
  }
}

TEST(ScaledJacobian, MirroringFlipsTheSign) {
  auto p = unitCube();
  for (int c = 4; c < 8; ++c) p[c].x() += 0.5;
  const double sj = scaledJacobian(p);
  for (auto& x : p) x.x() = -x.x();
  EXPECT_NEAR(scaledJacobian(p), -sj, 1e-15);
  EXPECT_FALSE(cornersPositive(p));
}

TEST(ScaledJacobian, OneCornerPushedInwardIsNegativeThere) {
  auto p = unitCube();
  p[6] = Vec3(0.2, 0.2, 0.2);  // corner 6 pulled past the centre
  const auto det = cornerDeterminants(p);
  EXPECT_LT(det[6], 0);
  EXPECT_GT(det[0], 0);
  EXPECT_LT(scaledJacobian(p), 0);
}

TEST(ScaledJacobian, CollapsedEdgeIsZero) {
  auto p = unitCube();
  p[1] = p[0];
  EXPECT_EQ(scaledJacobian(p), 0.0);
  EXPECT_FALSE(cornersPositive(p));
}
