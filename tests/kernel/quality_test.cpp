#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/hex_tables.hpp"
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

// The definition, written out: every sample's three vectors normalised on their own.
// scaledJacobian shares each edge's length between the two frames that use it; the
// smoothing operator caches values and compares them with recomputed ones, so the bits
// must be the same.
TEST(ScaledJacobian, SharedEdgeLengthsGiveTheDefinitionsBits) {
  auto normalised = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    if (la == 0 || lb == 0 || lc == 0) return 0.0;
    return a.dot(b.cross(c)) / (la * lb * lc);
  };
  auto reference = [&](const std::array<Vec3, 8>& p) {
    const Vec3 xi = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
    const Vec3 eta = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
    const Vec3 zeta = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
    double sj = normalised(xi, eta, zeta);
    for (int c = 0; c < 8; ++c) {
      const auto& n = hex::kCornerFrame[c];
      sj = std::min(sj, normalised(p[n[0]] - p[c], p[n[1]] - p[c], p[n[2]] - p[c]));
    }
    return sj;
  };
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> jitter(-0.6, 0.6);
  for (int i = 0; i < 20000; ++i) {
    auto p = unitCube();
    for (auto& x : p) x = 2.0 * x + Vec3(jitter(rng), jitter(rng), jitter(rng));
    if (i % 7 == 0) p[3] = p[0];  // a collapsed edge now and then
    const double fast = scaledJacobian(p), slow = reference(p);
    ASSERT_EQ(std::memcmp(&fast, &slow, sizeof fast), 0) << i << ": " << fast << " vs " << slow;
  }
}

// The cheap floor test decides as the scaled Jacobian does, also for floors at a sample's
// exact value (where only normalising decides), and the test at one corner agrees with the
// whole one after that corner moved from a hex that passed.
TEST(ScaledJacobian, AtLeastDecidesAsTheValueDoes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35), unit(0, 1);
  int agreedAbove = 0, agreedBelow = 0;
  for (int i = 0; i < 20000; ++i) {
    auto p = unitCube();
    for (auto& x : p) x = 2.0 * x + Vec3(jitter(rng), jitter(rng), jitter(rng));
    const double sj = scaledJacobian(p);
    for (double floor : {0.0, 0.2, 0.5, unit(rng), sj, std::nextafter(sj, 2.0), std::nextafter(sj, -2.0)}) {
      if (floor < 0) continue;
      const bool expected = sj >= floor && sj > 0;
      ASSERT_EQ(scaledJacobianAtLeast(p, floor), expected) << i << " floor " << floor << " sj " << sj;
      (expected ? agreedAbove : agreedBelow)++;
      if (!expected) continue;
      const int c = int(rng() % 8);
      auto q = p;
      q[c] += Vec3(jitter(rng), jitter(rng), jitter(rng));
      ASSERT_EQ(samplesAtCornerAtLeast(q, c, floor), scaledJacobianAtLeast(q, floor)) << i << " corner " << c;
    }
  }
  EXPECT_GT(agreedAbove, 1000);
  EXPECT_GT(agreedBelow, 1000);
}
