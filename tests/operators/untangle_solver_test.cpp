// The untangling solver on its own: the energy's gradient against finite differences,
// χ without cancellation, and the boundary-constraint hook (vertices kept on a plane).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/quality.hpp"
#include "untangle/foldover_energy.hpp"
#include "untangle/untangle_solver.hpp"

namespace hexforge::operators::untangle {
namespace {

using kernel::Vec3;

std::array<Vec3, 8> unitCube() {
  std::array<Vec3, 8> p;
  for (int c = 0; c < 8; ++c)
    p[c] = Vec3(kernel::hex::kCornerLattice[c][0], kernel::hex::kCornerLattice[c][1], kernel::hex::kCornerLattice[c][2]);
  return p;
}

TEST(UntangleEnergy, GradientMatchesFiniteDifferencesOnInvertedHexes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jiggle(-0.6, 0.6);
  for (int trial = 0; trial < 20; ++trial) {
    auto p = unitCube();
    for (Vec3& x : p) x += Vec3(jiggle(rng), jiggle(rng), jiggle(rng));
    const double eps = trial % 2 ? 0.3 : 0.05;  // tinier ε: too stiff for central differences
    std::array<Vec3, 8> g;
    hexEnergy(p, 0.8, eps, 0.5, 0, &g);
    for (int c = 0; c < 8; ++c)
      for (int k = 0; k < 3; ++k) {
        constexpr double h = 1e-6;
        auto plus = p, minus = p;
        plus[c][k] += h;
        minus[c][k] -= h;
        const double fd = (hexEnergy(plus, 0.8, eps, 0.5, 0, nullptr).energy -
                           hexEnergy(minus, 0.8, eps, 0.5, 0, nullptr).energy) / (2 * h);
        EXPECT_NEAR(g[c][k], fd, 1e-5 * std::max(1.0, std::abs(fd))) << trial << " " << c << " " << k;
      }
  }
}

TEST(UntangleEnergy, TheUnitCubeIsTheMinimumAndEverySampleCounts) {
  const auto p = unitCube();
  const HexEnergy e = hexEnergy(p, 1.0, 0, 0.5, 0, nullptr);
  // Each of the 9 samples: 0.5 * 1 + 0.5 * 2 / 1.
  EXPECT_DOUBLE_EQ(e.energy, 9 * 1.5);
  EXPECT_EQ(e.minDet, 1.0);
  EXPECT_EQ(e.samplesAtOrBelowFloor, 0);
  EXPECT_EQ(hexEnergy(p, 1.0, 0, 0.5, 0.99999, nullptr).samplesAtOrBelowFloor, 0);
  auto flat = p;
  flat[4].z() = flat[5].z() = flat[6].z() = flat[7].z() = -0.1;  // inverted: all 9 samples
  EXPECT_EQ(hexEnergy(flat, 1.0, 0.1, 0.5, 0, nullptr).samplesAtOrBelowFloor, 9);
}

TEST(UntangleEnergy, ChiHasNoCancellationForNegativeDeterminants) {
  EXPECT_GT(chi(-1e6, 1e-10), 0);
  EXPECT_NEAR(chi(-1e6, 1e-10) * 4 * 1e6 / 1e-20, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(chi(2, 0), 2);
  EXPECT_DOUBLE_EQ(chi(0, 2), 1);
}

// A 4×4×4 grid's problem with interior vertex (2,2,2) pushed past its neighbour.
UntangleProblem tangledProblem(bool freeBoundary) {
  const kernel::HexSoup soup = kernel::makeGrid(4, 4, 4);
  UntangleProblem pb;
  pb.positions = soup.points;
  for (const Vec3& p : soup.points) {
    const bool boundary = (p.array() == 0).any() || (p.array() == 4).any();
    pb.free.push_back(!boundary || freeBoundary);
  }
  for (const auto& h : soup.hexes) pb.hexes.push_back(h);
  pb.positions[kernel::gridVertexId(4, 4, 2, 2, 2)] += Vec3(1.4, 0.3, 0);
  pb.positions[kernel::gridVertexId(4, 4, 2, 2, 1)] += Vec3(0, 0, 1.5);
  return pb;
}

TEST(UntangleSolver, UntanglesAndIsDeterministic) {
  UntangleProblem a = tangledProblem(false), b = tangledProblem(false);
  ASSERT_FALSE(invalidHexes(a, 0).empty());
  const UntangleResult ra = untangle(a), rb = untangle(b);
  EXPECT_TRUE(ra.untangled);
  EXPECT_TRUE(ra.invalid.empty());
  EXPECT_GT(ra.minScaledJacobianAfter, 0);
  EXPECT_LT(ra.minScaledJacobianBefore, 0);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_TRUE(a.positions == b.positions);
}

TEST(UntangleSolver, RandomlyScrambledInteriorsAreUntangled) {
  // Every interior vertex of a 6³ grid thrown up to `amount` spacings per axis: the grid
  // itself shows a valid shape exists with this boundary, so the solver must find one.
  int tangled = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const kernel::HexSoup soup = kernel::makeGrid(6, 6, 6);
    UntangleProblem pb;
    pb.positions = soup.points;
    for (const auto& h : soup.hexes) pb.hexes.push_back(h);
    std::mt19937 rng(seed);
    const double amount = 0.4 + 0.3 * (seed % 6);  // up to 1.9 spacings
    std::uniform_real_distribution<double> push(-amount, amount);
    for (Vec3& p : pb.positions) {
      const bool boundary = (p.array() == 0).any() || (p.array() == 6).any();
      pb.free.push_back(!boundary);
      if (!boundary) p += Vec3(push(rng), push(rng), push(rng));
    }
    tangled += !invalidHexes(pb, 0).empty();
    const UntangleResult r = untangle(pb);
    EXPECT_TRUE(r.untangled) << "seed " << seed << ": " << r.invalid.size() << " left after " << r.iterations;
    EXPECT_GT(r.minScaledJacobianAfter, 0) << seed;
  }
  EXPECT_GE(tangled, 8);
}

TEST(UntangleSolver, ConstrainedVerticesStayWhereTheHookPutsThem) {
  // Every boundary vertex free but kept on its face: the hook zeroes the motion across it,
  // which is what a target surface's projection does for a flat target.
  UntangleProblem pb = tangledProblem(true);
  const UntangleProblem original = pb;
  UntangleConstraints constraints;
  for (std::uint32_t v = 0; v < pb.positions.size(); ++v) {
    const Vec3& p = original.positions[v];
    if ((p.array() == 0).any() || (p.array() == 4).any()) constraints.projected.push_back(v);
  }
  // A vertex on one face keeps its coordinate across that face; an edge's or corner's keeps
  // two or three: nothing leaves the box.
  int calls = 0;
  constraints.project = [&](kernel::VertexId v, const Vec3& proposed) {
    ++calls;
    Vec3 out = proposed;
    for (int k = 0; k < 3; ++k)
      if (original.positions[v][k] == 0 || original.positions[v][k] == 4) out[k] = original.positions[v][k];
    return out;
  };
  const UntangleResult r = untangle(pb, constraints);
  EXPECT_TRUE(r.untangled);
  EXPECT_GT(calls, 0);
  for (std::uint32_t v : constraints.projected)
    for (int k = 0; k < 3; ++k) {
      if (original.positions[v][k] == 0 || original.positions[v][k] == 4) {
        EXPECT_EQ(pb.positions[v][k], original.positions[v][k]) << v;
      }
    }
}

}  // namespace
}  // namespace hexforge::operators::untangle
