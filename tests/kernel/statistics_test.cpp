// Statistics on meshes whose answers are known analytically. The paper's models are
// checked in tests/storage (they need the MEDIT reader).

#include <gtest/gtest.h>

#include <cmath>

#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/invariants.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "mesh_edits.hpp"

using namespace hexforge::kernel;

namespace {
Mesh gridWithout(int nx, int ny, int nz, std::vector<HexId> removed) {
  Mesh mesh = Mesh::fromSoup(makeGrid(nx, ny, nz));
  Transaction tx(mesh);
  for (HexId h : removed) tx.removeHex(h);
  tx.commit();
  return mesh;
}
}  // namespace

class CubeGrid : public ::testing::TestWithParam<int> {};

TEST_P(CubeGrid, IsAGenusZeroBallWithoutSingularitiesInside) {
  const int n = GetParam();
  const auto s = computeStatistics(Mesh::fromSoup(makeGrid(n, n, n, 0.5)));
  EXPECT_EQ(s.vertices, std::size_t((n + 1) * (n + 1) * (n + 1)));
  EXPECT_EQ(s.hexes, std::size_t(n * n * n));
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cavities, 0u);
  EXPECT_EQ(s.genus, 0);
  EXPECT_EQ(s.eulerCharacteristic, 1);
  EXPECT_EQ(s.blocks, 1u);
  EXPECT_EQ(s.singularVertices, 8u);            // the cube's corners
  EXPECT_EQ(s.singularEdges, std::size_t(12 * n));  // its crease edges, valence 1
  EXPECT_EQ(s.singularBoundaryEdges, s.singularEdges);
  const std::vector<int> expected = n == 1 ? std::vector<int>{1} : std::vector<int>{1, 2, 4};
  EXPECT_EQ(s.edgeValences, expected);
  EXPECT_EQ(s.boundaryFaces, std::size_t(6 * n * n));
  EXPECT_DOUBLE_EQ(s.sjMin, 1.0);
  EXPECT_DOUBLE_EQ(s.sjMax, 1.0);
  EXPECT_DOUBLE_EQ(s.sjAvg, 1.0);
  EXPECT_EQ(s.hangingVertices, 0u);
  EXPECT_EQ(s.invertedHexes, 0u);
  ASSERT_EQ(s.boundaryComponents.size(), 1u);
  EXPECT_EQ(s.boundaryComponents[0].genus, 0);
}
INSTANTIATE_TEST_SUITE_P(Sizes, CubeGrid, ::testing::Values(1, 2, 3, 5, 8));

TEST(Statistics, RingIsGenusOne) {
  const auto s = computeStatistics(gridWithout(3, 3, 1, {4}));
  EXPECT_EQ(s.hexes, 8u);
  EXPECT_EQ(s.vertices, 32u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cavities, 0u);
  EXPECT_EQ(s.genus, 1);
  ASSERT_EQ(s.boundaryComponents.size(), 1u);
  EXPECT_EQ(s.boundaryComponents[0].genus, 1);
  // The four concave crease edges of the hole have valence 3.
  EXPECT_EQ(s.edgeValences, (std::vector<int>{1, 2, 3}));
}

TEST(Statistics, GridWithRemovedColumnIsGenusOne) {
  // 3x3x3 without the vertical column through the centre (hexes 4, 13, 22).
  const auto s = computeStatistics(gridWithout(3, 3, 3, {4, 13, 22}));
  EXPECT_EQ(s.hexes, 24u);
  EXPECT_EQ(s.genus, 1);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cavities, 0u);
}

TEST(Statistics, RemovedCentreIsACavity) {
  const auto s = computeStatistics(gridWithout(3, 3, 3, {13}));
  EXPECT_EQ(s.hexes, 26u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cavities, 1u);
  EXPECT_EQ(s.eulerCharacteristic, 2);
  EXPECT_EQ(s.genus, -1);
  ASSERT_EQ(s.boundaryComponents.size(), 2u);
  EXPECT_EQ(s.boundaryComponents[0].genus, 0);
  EXPECT_EQ(s.boundaryComponents[1].genus, 0);
  EXPECT_EQ(s.boundaryComponents[1].faces, 6u);  // the cavity's walls
}

TEST(Statistics, RemovedMiddleGivesTwoComponents) {
  const auto s = computeStatistics(gridWithout(3, 1, 1, {1}));
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.cavities, 0u);
  EXPECT_EQ(s.vertices, 16u);
  EXPECT_EQ(s.genus, -1);
  EXPECT_EQ(s.blocks, 2u);
}

TEST(Statistics, InteriorSingularEdgeSplitsBlocks) {
  // An L of three hexes: the concave crease has valence 3; the sheets grown from it
  // separate the three hexes.
  const auto s = computeStatistics(gridWithout(2, 2, 1, {3}));
  EXPECT_EQ(s.blocks, 3u);
  EXPECT_EQ(s.edgeValences, (std::vector<int>{1, 2, 3}));
}

TEST(Statistics, LocalRefinementLeavesHangingVertices) {
  // The middle of three hexes refined 3x3x3: 12 hanging vertices on each of its two
  // interfaces (8 on the interface edges, 4 inside the face).
  Mesh mesh = Mesh::fromSoup(makeGrid(3, 1, 1));
  {
    Transaction tx(mesh);
    hexforge::test::refine3Raw(tx, 1);
    tx.commit();
  }
  EXPECT_TRUE(checkInvariants(mesh).empty());
  auto s = computeStatistics(mesh);
  EXPECT_EQ(s.hexes, 2u + 27u);
  EXPECT_EQ(s.hangingVertices, 24u);
  EXPECT_NEAR(s.sjMin, 1.0, 1e-12);

  // A corner hex of a 2x2x1 block: two interfaces meet at the shared vertical edge,
  // whose two interior points count once.
  Mesh corner = Mesh::fromSoup(makeGrid(2, 2, 1));
  {
    Transaction tx(corner);
    hexforge::test::refine3Raw(tx, 0);
    tx.commit();
  }
  EXPECT_EQ(computeStatistics(corner).hangingVertices, 22u);
}

TEST(Statistics, HangingVerticesOnCurvedFaces) {
  // Same as above on a smoothly bent grid: the test must follow the bilinear face, not
  // a flat approximation of it.
  auto soup = makeGrid(3, 1, 1);
  for (auto& p : soup.points) p.z() += 0.1 * p.x() * p.x() + 0.05 * p.y() * p.x();
  Mesh mesh = Mesh::fromSoup(soup);
  Transaction tx(mesh);
  hexforge::test::refine3Raw(tx, 1);
  tx.commit();
  EXPECT_EQ(computeStatistics(mesh).hangingVertices, 24u);
}

TEST(Statistics, InvertedHexesAreCounted) {
  auto soup = makeGrid(2, 1, 1);
  soup.points[soup.hexes[1][6]] += Vec3(-2, -2, -2);
  const auto s = computeStatistics(Mesh::fromSoup(soup));
  EXPECT_EQ(s.invertedHexes, 1u);
  EXPECT_LT(s.sjMin, 0);
}

namespace {

TEST(Statistics, CoordinatesNearOverflowMakeDegenerateHexesNotNonsense) {
  HexSoup soup = makeGrid(2, 1, 1);
  for (Vec3& p : soup.points) p *= 1e308;  // differences overflow: no finite Jacobian
  const auto s = computeStatistics(Mesh::fromSoup(soup, BuildPolicy::Lenient));
  EXPECT_EQ(s.degenerateHexes, 2u);
  EXPECT_TRUE(std::isnan(s.sjMin));
  EXPECT_EQ(s.hangingVertices, 0u);
}

}  // namespace

TEST(Statistics, QualitySummaryIsComputeStatisticsOwnFigures) {
  // A refined, bent grid with one hex squashed: hanging vertices, a spread of scaled
  // Jacobians and an inverted hex; each figure checked against a plain per-hex scan.
  auto soup = makeGrid(3, 2, 1);
  for (auto& p : soup.points) p.z() += 0.1 * p.x() * p.x();
  soup.points[soup.hexes[5][6]] += Vec3(-1.8, -1.8, -1.8);
  Mesh mesh = Mesh::fromSoup(soup);
  {
    Transaction tx(mesh);
    hexforge::test::refine3Raw(tx, 1);
    tx.commit();
  }
  const QualitySummary q = computeQualitySummary(mesh);
  const MeshStatistics s = computeStatistics(mesh);
  double minSj = 1;
  std::size_t boundary = 0;
  for (HexId h = 0; h < mesh.hexCount(); ++h) {
    if (!mesh.isLive(h)) continue;
    minSj = std::min(minSj, scaledJacobian(mesh, h));
    for (int f = 0; f < 6; ++f) boundary += mesh.isBoundaryFace({h, std::uint8_t(f)});
  }
  EXPECT_EQ(q.hexes, mesh.liveHexCount());
  EXPECT_EQ(q.sjMin, minSj);
  EXPECT_EQ(q.boundaryFaces, boundary);
  EXPECT_EQ(q.hangingVertices, findHangingVertices(mesh));
  EXPECT_GT(q.hangingVertices.size(), 0u);
  EXPECT_EQ(q.invertedHexes, 1u);
  EXPECT_EQ(s.sjMin, q.sjMin);
  EXPECT_EQ(s.sjMax, q.sjMax);
  EXPECT_EQ(s.sjAvg, q.sjAvg);
  EXPECT_EQ(s.boundaryFaces, q.boundaryFaces);
  EXPECT_EQ(s.invertedHexes, q.invertedHexes);
  EXPECT_EQ(s.degenerateHexes, q.degenerateHexes);
  EXPECT_EQ(s.hangingVertices, q.hangingVertices.size());
}
