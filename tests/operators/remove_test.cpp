// core.remove: hexes, or everything at selected vertices/edges; never the last hex;
// holes, cavities and several components are fine.

#include <gtest/gtest.h>

#include "operator_test_support.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Remove kRemove;

TEST(Remove, RemovesTheSelectedHexesWithOneDagNode) {
  Document doc(makeGrid(3, 1, 1));
  const auto result = applyChecked(doc, kRemove, {}, hexes({2, 0}));
  EXPECT_EQ(result.label, "Remove 2 hexes");
  EXPECT_EQ(doc.mesh().liveHexCount(), 1u);
  EXPECT_TRUE(doc.mesh().isLive(1));
  const auto ops = doc.dag().operationsOfEvent(result.event);
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_EQ(doc.dag().operation(ops[0]).inputs, (std::vector<HexId>{0, 2}));
  EXPECT_TRUE(doc.dag().operation(ops[0]).outputs.empty());
}

TEST(Remove, VerticesAndEdgesTakeEveryIncidentHex) {
  Document doc(makeGrid(2, 2, 2));
  const VertexId centre = vertexAt(doc.mesh(), Vec3(1, 1, 1));
  EXPECT_EQ(applyChecked(doc, kRemove, {}, vertices({vertexAt(doc.mesh(), Vec3(2, 2, 2))})).label, "Remove 1 hex");
  doc.undo();
  // The centre edge from (1,1,0) to (1,1,1) is in 4 hexes.
  Selection edge;
  edge.edges = {{vertexAt(doc.mesh(), Vec3(1, 1, 0)), centre}};
  EXPECT_EQ(applyChecked(doc, kRemove, {}, edge).label, "Remove 4 hexes");
  EXPECT_EQ(doc.mesh().liveHexCount(), 4u);
}

TEST(Remove, RefusesToRemoveEverything) {
  Document doc(makeGrid(2, 1, 1));
  expectRefusal(doc, [&] { doc.apply(kRemove, {}, hexes({0, 1})); },
                {"cannot remove all hexes; at least one must remain"});
  const VertexId middle = vertexAt(doc.mesh(), Vec3(1, 0, 0));  // in both hexes
  expectRefusal(doc, [&] { doc.apply(kRemove, {}, vertices({middle})); }, {"cannot remove all hexes"});
  expectRefusal(doc, [&] { doc.apply(kRemove, {}, {}); }, {"core.remove needs a selection"});
}

TEST(Remove, CentreOfAFlatGridLeavesARingOfGenusOne) {
  Document doc(makeGrid(3, 3, 1));
  applyChecked(doc, kRemove, {}, hexes({4}));
  const auto s = computeStatistics(doc.mesh());
  EXPECT_EQ(s.hexes, 8u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cavities, 0u);
  EXPECT_EQ(s.genus, 1);
}

TEST(Remove, CentreOfACubeGridLeavesACavity) {
  Document doc(makeGrid(3, 3, 3));
  applyChecked(doc, kRemove, {}, hexes({13}));
  const auto s = computeStatistics(doc.mesh());
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.cavities, 1u);
  EXPECT_EQ(s.boundaryComponents.size(), 2u);
}

TEST(Remove, MiddleOfARowLeavesTwoComponents) {
  Document doc(makeGrid(3, 1, 1));
  applyChecked(doc, kRemove, {}, hexes({1}));
  const auto s = computeStatistics(doc.mesh());
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.vertices, 16u);
}

TEST(Remove, UndoIsExactAndReplayIsIdentical) {
  Document doc(makeGrid(3, 3, 3));
  expectUndoAndReplayExact(doc, [&] { applyChecked(doc, kRemove, {}, hexes({13, 0, 26})); });
}

}  // namespace
}  // namespace hexforge::operators::test
