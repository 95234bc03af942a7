// core.refine3: 27 children per selected hex, new vertices shared between selected
// neighbours and with earlier refinements, hanging vertices next to coarse neighbours.

#include <gtest/gtest.h>

#include "operator_test_support.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Refine3 kRefine3;

TEST(Refine3, OneHexOfAGridLeavesFortyEightHangingVertices) {
  Document doc(makeGrid(3, 3, 3));
  const auto result = applyChecked(doc, kRefine3, {}, hexes({13}));  // the centre hex
  EXPECT_EQ(result.label, "Refine 1 hex 3×3×3");
  EXPECT_EQ(doc.mesh().liveHexCount(), 26u + 27);
  EXPECT_EQ(doc.mesh().liveVertexCount(), 64u + 56);  // a 4×4×4 lattice minus the 8 old corners
  // On its 6 faces the 4×4 lattices have 16 - 4 corners = 12 points each; the 24 edge
  // points are on two faces each: 6 × 12 - 24 = 48 distinct hanging vertices.
  EXPECT_EQ(computeStatistics(doc.mesh()).hangingVertices, 48u);
}

TEST(Refine3, SelectedNeighboursShareTheirFaceLattice) {
  Document doc(makeGrid(2, 1, 1));
  const auto result = applyChecked(doc, kRefine3, {}, hexes({1, 0, 1}));
  EXPECT_EQ(result.label, "Refine 2 hexes 3×3×3");
  EXPECT_EQ(doc.mesh().liveHexCount(), 54u);
  EXPECT_EQ(doc.mesh().liveVertexCount(), 7u * 4 * 4);  // the 6×3×3 grid's vertices
  EXPECT_EQ(computeStatistics(doc.mesh()).hangingVertices, 0u);
}

TEST(Refine3, NothingSelectedRefinesEverything) {
  Document doc(shearedGrid(2, 2, 1));
  const double before = meshVolume(doc.mesh());
  const auto result = applyChecked(doc, kRefine3, {}, {});
  EXPECT_EQ(result.label, "Refine 4 hexes 3×3×3");
  EXPECT_EQ(doc.mesh().liveHexCount(), 4u * 27);
  EXPECT_EQ(doc.mesh().liveVertexCount(), 7u * 7 * 4);
  EXPECT_NEAR(meshVolume(doc.mesh()), before, 1e-12 * before);
  EXPECT_EQ(computeStatistics(doc.mesh()).hangingVertices, 0u);
}

TEST(Refine3, RefiningTheNeighbourLaterReusesTheHangingVertices) {
  Document doc(shearedGrid(2, 1, 1));
  applyChecked(doc, kRefine3, {}, hexes({0}));
  EXPECT_EQ(computeStatistics(doc.mesh()).hangingVertices, 12u);
  applyChecked(doc, kRefine3, {}, hexes({1}));
  // Conforming again: the same vertex count as refining both at once.
  EXPECT_EQ(doc.mesh().liveVertexCount(), 7u * 4 * 4);
  const auto stats = computeStatistics(doc.mesh());
  EXPECT_EQ(stats.hangingVertices, 0u);
  EXPECT_EQ(stats.boundaryFaces, 2u * (6 * 3 + 6 * 3 + 3 * 3));
}

TEST(Refine3, DiagonalNeighbourRefinedEarlierSharesTheEdgePoints) {
  // Hexes 0 and 3 of a 2×2×1 grid touch only along the vertical centre edge.
  Document doc(makeGrid(2, 2, 1));
  applyChecked(doc, kRefine3, {}, hexes({0}));
  const std::size_t afterFirst = doc.mesh().liveVertexCount();
  applyChecked(doc, kRefine3, {}, hexes({3}));
  EXPECT_EQ(doc.mesh().liveVertexCount(), afterFirst + 56 - 2);  // the centre edge's 2 points are reused
}

TEST(Refine3, PreservesVolumeAndRecordsOneNodePerHex) {
  Document doc(shearedGrid(3, 2, 2));
  const double before = meshVolume(doc.mesh());
  const auto result = applyChecked(doc, kRefine3, {}, hexes({2, 5, 7}));
  EXPECT_NEAR(meshVolume(doc.mesh()), before, 1e-12 * before);
  const auto ops = doc.dag().operationsOfEvent(result.event);
  ASSERT_EQ(ops.size(), 3u);
  const HexId parents[] = {2, 5, 7};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(doc.dag().operation(ops[i]).kind, "core.refine3");
    EXPECT_EQ(doc.dag().operation(ops[i]).inputs, std::vector<HexId>{parents[i]});
    EXPECT_EQ(doc.dag().operation(ops[i]).outputs.size(), 27u);
  }
}

TEST(Refine3, UndoIsExactAndReplayIsIdentical) {
  Document doc(shearedGrid(3, 3, 1));
  expectUndoAndReplayExact(doc, [&] { applyChecked(doc, kRefine3, {}, hexes({4, 1})); });
  expectUndoAndReplayExact(doc, [&] { applyChecked(doc, kRefine3, {}, hexes({0, 8})); });
}

}  // namespace
}  // namespace hexforge::operators::test
