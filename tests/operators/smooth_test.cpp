// core.smooth: a jiggled grid relaxes back to the grid; a box keeps its faces, edges and
// corners; the scaled Jacobian floor holds at every step; non-conforming interfaces stay
// put; refusals say why.

#include <gtest/gtest.h>

#include <random>

#include <tbb/global_control.h>

#include "geometry/geometry_operators.hpp"
#include "hexforge/kernel/interfaces.hpp"
#include "hexforge/kernel/quality.hpp"
#include "operator_test_support.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Smooth kSmooth;

// A 4×4×4 grid with every vertex jiggled by up to `amount`, boundary vertices only within
// their face/edge (so the box stays a box), corners not at all.
HexSoup jiggledGrid(double amount, unsigned seed) {
  HexSoup soup = makeGrid(4, 4, 4);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-amount, amount);
  for (Vec3& p : soup.points)
    for (int k = 0; k < 3; ++k)
      if (p[k] > 0 && p[k] < 4) p[k] += d(rng);
  return soup;
}

double minSj(const Mesh& m) { return computeStatistics(m).sjMin; }

TEST(Smooth, AJiggledGridRelaxesTowardsTheGridAndStaysABox) {
  Document doc(jiggledGrid(0.3, 7), "grid", 0);
  const double before = minSj(doc.mesh());
  const auto r = applyChecked(doc, kSmooth, {{"iterations", std::int64_t(200)}, {"weight", 1.0}}, {});
  EXPECT_NE(r.label.find("Smooth "), std::string::npos) << r.label;
  const Mesh& m = doc.mesh();
  double worst = 0;
  for (VertexId v = 0; v < m.vertexCount(); ++v) {
    const Vec3 p = m.position(v);
    // On the box: a coordinate at 0 or 4 stayed exactly there.
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[k] >= 0 && p[k] <= 4) << v;
    Vec3 nearest = p.array().round().matrix();
    worst = std::max(worst, (p - nearest).norm());
  }
  EXPECT_LT(worst, 1e-3);  // the regular grid is the fixed point of Laplacian smoothing
  EXPECT_GT(minSj(m), before);
  EXPECT_NEAR(minSj(m), 1.0, 1e-3);
  EXPECT_NEAR(meshVolume(m), 64.0, 1e-9);  // boundary vertices only slid within the box's faces
}

TEST(Smooth, NeverTakesAHexBelowTheFloorAndUndoIsExact) {
  Document doc(jiggledGrid(0.3, 7), "grid", 0);
  ASSERT_LT(minSj(doc.mesh()), 0.6);  // so the 0.6 floor binds
  const Mesh original = doc.mesh();
  const double before = minSj(original);
  for (double floor : {0.0, 0.3, 0.6}) {
    applyChecked(doc, kSmooth, {{"iterations", std::int64_t(5)}, {"min-quality", floor}}, {});
    EXPECT_GE(minSj(doc.mesh()), std::min(floor, before) - 1e-15) << floor;
    doc.undo();
    EXPECT_TRUE(doc.mesh() == original);
  }
}

TEST(Smooth, OnlyTheSelectedVerticesMoveAndOnlyTheirPart) {
  Document doc(jiggledGrid(0.3, 11), "grid", 0);
  applyChecked(doc, kSmooth, {}, hexes({21}));  // an interior hex of the 4×4×4 grid
  const Event& e = doc.history().event(doc.head());
  const auto& corners = doc.mesh().vertices(21);
  ASSERT_FALSE(e.delta.moves.empty());
  for (const auto& mv : e.delta.moves) EXPECT_NE(std::find(corners.begin(), corners.end(), mv.vertex), corners.end());
  doc.undo();
  applyChecked(doc, kSmooth, {{"part", std::string("surface")}}, {});
  for (const auto& mv : doc.history().event(doc.head()).delta.moves) {
    const Vec3 p = doc.mesh().position(mv.vertex);
    EXPECT_TRUE((p.array() == 0).any() || (p.array() == 4).any()) << mv.vertex << " is not on the surface";
  }
}

TEST(Smooth, LeavesANonConformingInterfaceWhereItIs) {
  Document doc(jiggledGrid(0.3, 5), "grid", 0);
  applyChecked(doc, Refine3(), {}, hexes({21}));  // an interior hex: 6 interfaces of 12 hanging points, 24 shared
  const auto hanging = findHangingVertices(doc.mesh());
  ASSERT_EQ(hanging.size(), 6u * 12 - 24);
  applyChecked(doc, kSmooth, {{"iterations", std::int64_t(20)}}, {});
  EXPECT_EQ(findHangingVertices(doc.mesh()), hanging);
  EXPECT_TRUE(findCoincidentVertices(doc.mesh()).empty());
  for (const auto& mv : doc.history().event(doc.head()).delta.moves)
    EXPECT_FALSE(std::binary_search(hanging.begin(), hanging.end(), mv.vertex)) << mv.vertex;
}

TEST(Smooth, ACubeHasNothingToSmooth) {
  Document doc = Document::withUnitCube();
  try {
    doc.apply(kSmooth, {}, {}, kChecked);
    ADD_FAILURE() << "smoothed a cube";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("none of the 8 vertices may move"), std::string::npos) << e.what();
  }
  EXPECT_EQ(doc.history().size(), 1u);
  // A regular grid is already smooth: every step is too short to take.
  Document grid(makeGrid(3, 3, 3), "grid", 0);
  EXPECT_THROW(grid.apply(kSmooth, {}, {}, kChecked), KernelError);
}

// Passes are Gauss–Seidel by colour, each colour's vertices in parallel: the result must
// be the same bits with one thread as with two (and the same label).
TEST(Smooth, TheResultDoesNotDependOnTheNumberOfThreads) {
  HexSoup soup = makeGrid(14, 14, 14);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.2, 0.2);
  for (Vec3& p : soup.points)
    for (int k = 0; k < 3; ++k)
      if (p[k] > 0 && p[k] < 14) p[k] += d(rng);
  auto smoothWith = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    Document doc(soup, "grid", 0);
    const auto r = doc.apply(kSmooth, {{"iterations", std::int64_t(4)}}, {}, kChecked);
    return std::make_pair(doc.mesh(), r.label);
  };
  const auto one = smoothWith(1);
  const auto two = smoothWith(2);
  EXPECT_EQ(one.second, two.second);
  EXPECT_TRUE(one.first == two.first);
  EXPECT_FALSE(one.first == Mesh::fromSoup(soup));  // it did smooth
}

}  // namespace
}  // namespace hexforge::operators::test
