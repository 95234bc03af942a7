// core.extrude: one face, convex and concave edges, a concave corner, a flat patch, and
// the refusals (interior face, disconnected faces, a sharp fold inside a patch, an
// inverted result) that leave the document untouched.

#include <gtest/gtest.h>

#include <cmath>

#include "hexforge/kernel/dag.hpp"
#include "operator_test_support.hpp"
#include "test_operators.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Extrude kExtrude;
const Remove kRemove;
const Refine3 kRefine3;
const hexforge::test::MoveVerticesOperator kMove;

// The hexes sharing a face with h.
std::size_t faceNeighbours(const Mesh& m, HexId h) {
  std::size_t n = 0;
  for (std::uint8_t f = 0; f < 6; ++f) n += !m.isBoundaryFace({h, f});
  return n;
}

TEST(Extrude, OneFaceAlongItsNormalAtItsEdgeLength) {
  Document doc(shearedGrid(1, 1, 1));
  const auto result = applyChecked(doc, kExtrude, {}, faces({{0, 1}}));
  EXPECT_EQ(result.label, "Extrude 1 face");
  const Mesh& m = doc.mesh();
  ASSERT_EQ(m.liveHexCount(), 2u);
  EXPECT_EQ(m.liveVertexCount(), 12u);
  EXPECT_EQ(faceNeighbours(m, 1), 1u);
  // The new corners sit one average edge length out along the face normal.
  const auto q = m.faceVertices({0, 1});
  Vec3 normal = Vec3::Zero();
  double edge = 0;
  for (int k = 0; k < 4; ++k) {
    normal += m.position(q[k]).cross(m.position(q[(k + 1) % 4]));
    edge += (m.position(q[k]) - m.position(q[(k + 1) % 4])).norm() / 4;
  }
  normal.normalize();
  for (int k = 0; k < 4; ++k) EXPECT_NEAR((m.position(m.vertices(1)[k + 4]) - m.position(q[k]) - edge * normal).norm(), 0, 1e-12);
  const auto op = doc.dag().operation(doc.dag().producerOf(1));
  EXPECT_EQ(op.kind, "core.extrude");
  EXPECT_EQ(op.inputs, std::vector<HexId>{0});
}

TEST(Extrude, DistanceParameterSetsTheThickness) {
  Document doc = Document::withUnitCube();
  applyChecked(doc, kExtrude, {{"distance", 0.25}}, faces({{0, 3}}));
  EXPECT_NEAR(hexVolume(doc.mesh().cornerPositions(1)), 0.25, 1e-15);
  expectRefusal(doc, [&] { doc.apply(kExtrude, {{"distance", -1.0}}, faces({{1, 1}})); }, {"distance", "minimum"});
}

TEST(Extrude, TwoFacesAtAConvexEdgeGiveTwoSeparateHexes) {
  Document doc = Document::withUnitCube();
  const auto result = applyChecked(doc, kExtrude, {}, faces({{0, 1}, {0, 3}}));
  EXPECT_EQ(result.label, "Extrude 2 faces");
  EXPECT_EQ(doc.mesh().liveHexCount(), 3u);
  EXPECT_EQ(doc.mesh().liveVertexCount(), 16u);
  EXPECT_EQ(faceNeighbours(doc.mesh(), 1), 1u);
  EXPECT_EQ(faceNeighbours(doc.mesh(), 2), 1u);
}

TEST(Extrude, TwoFacesAtAConcaveEdgeGiveOneFillingHex) {
  Document doc(makeGrid(2, 2, 1));
  applyChecked(doc, kRemove, {}, hexes({3}));
  const Selection notch = faces({boundaryFaceAt(doc.mesh(), {1.5, 1, 0.5}, {0, 1, 0}),
                                 boundaryFaceAt(doc.mesh(), {1, 1.5, 0.5}, {1, 0, 0})});
  const auto result = applyChecked(doc, kExtrude, {}, notch);
  EXPECT_EQ(result.label, "Extrude 2 faces");
  const Mesh& m = doc.mesh();
  EXPECT_EQ(m.liveHexCount(), 4u);
  EXPECT_EQ(m.liveVertexCount(), 18u);
  EXPECT_TRUE(liveVertexAt(m, {2, 2, 0}, 0.0) && liveVertexAt(m, {2, 2, 1}, 0.0));  // the missing corners, exactly
  const HexId fill = HexId(m.hexCount() - 1);
  EXPECT_EQ(faceNeighbours(m, fill), 2u);
  EXPECT_EQ(doc.dag().operation(doc.dag().producerOf(fill)).inputs, (std::vector<HexId>{1, 2}));
  const auto s = computeStatistics(m);
  EXPECT_EQ(s.boundaryFaces, 16u);
  EXPECT_EQ(s.singularEdges, computeStatistics(Mesh::fromSoup(makeGrid(2, 2, 1))).singularEdges);
}

TEST(Extrude, ThreeFacesAtAConcaveCornerGiveOneFillingHex) {
  Document doc(makeGrid(2, 2, 2));
  applyChecked(doc, kRemove, {}, hexes({7}));
  const Selection notch = faces({boundaryFaceAt(doc.mesh(), {1, 1.5, 1.5}, {1, 0, 0}),
                                 boundaryFaceAt(doc.mesh(), {1.5, 1, 1.5}, {0, 1, 0}),
                                 boundaryFaceAt(doc.mesh(), {1.5, 1.5, 1}, {0, 0, 1})});
  const auto result = applyChecked(doc, kExtrude, {}, notch);
  EXPECT_EQ(result.label, "Extrude 3 faces");
  const Mesh& m = doc.mesh();
  EXPECT_EQ(m.liveHexCount(), 8u);
  EXPECT_EQ(m.liveVertexCount(), 27u);
  EXPECT_TRUE(liveVertexAt(m, {2, 2, 2}, 0.0));
  EXPECT_EQ(faceNeighbours(m, HexId(m.hexCount() - 1)), 3u);
  EXPECT_EQ(computeStatistics(m).boundaryFaces, 24u);
}

TEST(Extrude, AFlatPatchGivesOneLayerSharingItsNewVertices) {
  Document doc(makeGrid(3, 3, 1));
  std::vector<FaceRef> top;
  for (HexId h = 0; h < 9; ++h) top.push_back({h, 1});
  const auto result = applyChecked(doc, kExtrude, {}, faces(top));
  EXPECT_EQ(result.label, "Extrude 9 faces");
  const Mesh& m = doc.mesh();
  EXPECT_EQ(m.liveHexCount(), 18u);
  EXPECT_EQ(m.liveVertexCount(), 32u + 16);
  for (VertexId v = 32; v < m.vertexCount(); ++v) EXPECT_DOUBLE_EQ(m.position(v).z(), 2.0);
  EXPECT_EQ(computeStatistics(m).hangingVertices, 0u);
  EXPECT_EQ(computeStatistics(m).boundaryFaces, 2u * (9 + 6 + 6));
}

TEST(Extrude, AFoldedPatchKeepsItsThickness) {
  // Two top faces bent by 20 degrees along their common edge: still a near-flat patch.
  const double angle = 10.0 * 3.14159265358979323846 / 180.0, dz = -std::tan(angle);
  Document doc(makeGrid(2, 1, 1));
  applyChecked(doc, kMove, {{"dz", dz}}, vertices({vertexAt(doc.mesh(), {1, 0, 1}), vertexAt(doc.mesh(), {1, 1, 1})}));
  applyChecked(doc, kExtrude, {{"distance", 0.5}}, faces({{0, 1}, {1, 1}}));
  const Mesh& m = doc.mesh();
  EXPECT_EQ(m.liveVertexCount(), 18u);
  // On the fold the new vertex is straight above, 0.5 from both face planes; at the far
  // sides each moves along its own face's normal.
  EXPECT_TRUE(liveVertexAt(m, {1, 0, 1 + dz + 0.5 / std::cos(angle)}, 1e-12));
  EXPECT_TRUE(liveVertexAt(m, {0.5 * std::sin(angle), 0, 1 + 0.5 * std::cos(angle)}, 1e-12));
  EXPECT_TRUE(liveVertexAt(m, {2 - 0.5 * std::sin(angle), 1, 1 + 0.5 * std::cos(angle)}, 1e-12));
}

TEST(Extrude, SnapsOntoTheFarSideOfAHole) {
  Document doc(makeGrid(3, 3, 1));
  applyChecked(doc, kRemove, {}, hexes({4}));
  const std::size_t vertices = doc.mesh().liveVertexCount();
  applyChecked(doc, kExtrude, {{"distance", 1.0}}, faces({boundaryFaceAt(doc.mesh(), {1, 1.5, 0.5}, {1, 0, 0})}));
  const auto s = computeStatistics(doc.mesh());
  EXPECT_EQ(doc.mesh().liveVertexCount(), vertices);
  EXPECT_EQ(s.genus, 0);
  EXPECT_EQ(s.boundaryFaces, 2u * (9 + 3 + 3));
  EXPECT_EQ(faceNeighbours(doc.mesh(), HexId(doc.mesh().hexCount() - 1)), 4u);
}

TEST(Extrude, RefusesInteriorFaces) {
  Document doc(makeGrid(2, 1, 1));
  expectRefusal(doc, [&] { doc.apply(kExtrude, {}, faces({{0, 3}})); }, {"face 0:3", "interior"});
  // The operator's own check, for callers that skip the document's validation.
  Mesh mesh = Mesh::fromSoup(makeGrid(2, 1, 1));
  Transaction tx(mesh);
  const Dag dag;
  const Progress progress;
  const DocumentState state;
  const Parameters params = completeParameters(kExtrude.declaration(), {});
  const Selection selection = faces({{0, 3}});
  try {
    kExtrude.run({params, selection, dag, progress, state}, tx);
    ADD_FAILURE() << "expected a refusal";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("face 0:3 is interior: only boundary faces can be extruded"), std::string::npos)
        << e.what();
  }
}

TEST(Extrude, RefusesBothSidesOfARefinementInterface) {
  // After refining hex 0 of a row, its neighbour's face towards it and the small faces
  // on that face have no neighbours, but each covers the other.
  Document doc(makeGrid(2, 1, 1));
  applyChecked(doc, kRefine3, {}, hexes({0}));
  expectRefusal(doc, [&] { doc.apply(kExtrude, {}, faces({{1, 5}})); }, {"face 1:5 is interior", "hanging"});
  for (const Vec3& centre : {Vec3(1, 0.5, 0.5), Vec3(1, 1.0 / 6, 1.0 / 6), Vec3(1, 0.5, 5.0 / 6)}) {
    const FaceRef small = boundaryFaceAt(doc.mesh(), centre, {1, 0, 0});
    expectRefusal(doc, [&] { doc.apply(kExtrude, {}, faces({small})); }, {"is interior", "hanging"});
  }
  // The outer faces next to the refined hex, coarse and fine, are the surface.
  applyChecked(doc, kExtrude, {}, faces({{1, 1}}));
  applyChecked(doc, kExtrude, {}, faces({boundaryFaceAt(doc.mesh(), {5.0 / 6, 0.5, 1}, {0, 0, 1})}));
}

TEST(Extrude, RefusesFacesThatAreNotEdgeConnected) {
  Document doc = Document::withUnitCube();
  expectRefusal(doc, [&] { doc.apply(kExtrude, {}, faces({{0, 1}, {0, 0}})); },
                {"faces 0:1 and 0:0 are not edge-connected", "extrude each edge-connected group"});
}

TEST(Extrude, RefusesASharpFoldInsideAPatch) {
  Document doc(makeGrid(3, 1, 1));
  expectRefusal(doc, [&] { doc.apply(kExtrude, {}, faces({{0, 1}, {1, 1}, {2, 1}, {2, 3}})); },
                {"faces 2:1 and 2:3 meet at a convex edge inside a selection of 4 faces", "one at a time"});
}

TEST(Extrude, RefusesToCreateAnInvertedHex) {
  // A concave fold of 22 degrees is still a "flat" patch, but a layer ten times thicker
  // than the faces are wide would fold over itself.
  Document doc(makeGrid(2, 1, 1));
  applyChecked(doc, kMove, {{"dz", -0.2}}, vertices({vertexAt(doc.mesh(), {1, 0, 1}), vertexAt(doc.mesh(), {1, 1, 1})}));
  expectRefusal(doc, [&] { doc.apply(kExtrude, {{"distance", 10.0}}, faces({{0, 1}, {1, 1}})); },
                {"would be inverted", "smaller distance"});
}

TEST(Extrude, UndoIsExactAndReplayIsIdentical) {
  Document doc(shearedGrid(3, 2, 1));
  std::vector<FaceRef> top;
  for (HexId h = 0; h < 6; ++h) top.push_back({h, 1});
  expectUndoAndReplayExact(doc, [&] { applyChecked(doc, kExtrude, {}, faces(top)); });
}

}  // namespace
}  // namespace hexforge::operators::test
