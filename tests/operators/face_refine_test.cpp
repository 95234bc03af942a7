// core.face-refine: one hex into six, the selected face into five quads; interior faces
// leave four hanging vertices on the neighbour unless both sides are refined.

#include <gtest/gtest.h>

#include "operator_test_support.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::operators::test {
namespace {

const FaceRefine kFaceRefine;

TEST(FaceRefine, EveryFaceOfTheCubeBecomesFiveQuads) {
  for (std::uint8_t f = 0; f < 6; ++f) {
    Document doc = Document::withUnitCube();
    const auto result = applyChecked(doc, kFaceRefine, {}, faces({{0, f}}));
    EXPECT_EQ(result.label, "Face-refine 1 face");
    const Mesh& m = doc.mesh();
    EXPECT_EQ(m.liveHexCount(), 6u);
    EXPECT_EQ(m.liveVertexCount(), 16u);  // 8 corners + 4 on the face + 4 inside
    const auto stats = computeStatistics(m);
    EXPECT_EQ(stats.boundaryFaces, 5u + 5u);  // the split face, and the five others whole
    EXPECT_EQ(stats.hangingVertices, 0u);
    EXPECT_NEAR(meshVolume(m), 1.0, 1e-12);
    // The new face vertices lie on the selected face, a third of the way in from its sides.
    const int axis = f < 2 ? 2 : (f == 2 || f == 4 ? 1 : 0);
    const double level = (f == 1 || f == 3 || f == 4) ? 1.0 : 0.0;
    int onFace = 0, atThirdDepth = 0;
    for (VertexId v = 8; v < m.vertexCount(); ++v) {
      const double x = m.position(v)[axis];
      onFace += std::abs(x - level) < 1e-12;
      atThirdDepth += std::abs(std::abs(x - level) - 1.0 / 3) < 1e-12;
    }
    EXPECT_EQ(onFace, 4);
    EXPECT_EQ(atThirdDepth, 4);
  }
}

TEST(FaceRefine, InteriorFaceLeavesFourHangingVerticesOnTheNeighbour) {
  Document doc(shearedGrid(2, 1, 1));
  const double before = meshVolume(doc.mesh());
  applyChecked(doc, kFaceRefine, {}, faces({{0, 3}}));  // hex 0's face towards hex 1
  EXPECT_EQ(doc.mesh().liveHexCount(), 7u);
  EXPECT_EQ(computeStatistics(doc.mesh()).hangingVertices, 4u);
  EXPECT_NEAR(meshVolume(doc.mesh()), before, 1e-12 * before);
}

TEST(FaceRefine, BothSidesOfAFaceShareItsNewVertices) {
  Document doc(makeGrid(2, 1, 1));
  const auto result = applyChecked(doc, kFaceRefine, {}, faces({{1, 5}, {0, 3}}));
  EXPECT_EQ(result.label, "Face-refine 2 faces");
  EXPECT_EQ(doc.mesh().liveHexCount(), 12u);
  EXPECT_EQ(doc.mesh().liveVertexCount(), 12u + 4 + 2 * 4);
  EXPECT_EQ(computeStatistics(doc.mesh()).hangingVertices, 0u);
}

TEST(FaceRefine, RecordsOneNodePerHexAndReplaysExactly) {
  Document doc(shearedGrid(2, 2, 1));
  const auto result = applyChecked(doc, kFaceRefine, {}, faces({{3, 1}, {0, 4}}));
  const auto ops = doc.dag().operationsOfEvent(result.event);
  ASSERT_EQ(ops.size(), 2u);
  EXPECT_EQ(doc.dag().operation(ops[0]).inputs, std::vector<HexId>{0});
  EXPECT_EQ(doc.dag().operation(ops[1]).inputs, std::vector<HexId>{3});
  EXPECT_EQ(doc.dag().operation(ops[1]).outputs.size(), 6u);
  doc.undo();
  expectUndoAndReplayExact(doc, [&] { applyChecked(doc, kFaceRefine, {}, faces({{3, 1}, {0, 4}})); });
}

TEST(FaceRefine, RefusesTwoFacesOfOneHex) {
  Document doc = Document::withUnitCube();
  expectRefusal(doc, [&] { doc.apply(kFaceRefine, {}, faces({{0, 1}, {0, 2}})); },
                {"faces 0:1 and 0:2 belong to the same hex", "one face"});
  expectRefusal(doc, [&] { doc.apply(kFaceRefine, {}, faces({{0, 1}, {0, 1}})); }, {"face 0:1 is selected twice"});
}

TEST(FaceRefine, NeedsAFace) {
  Document doc = Document::withUnitCube();
  expectRefusal(doc, [&] { doc.apply(kFaceRefine, {}, {}); }, {"core.face-refine needs a selection"});
}

}  // namespace
}  // namespace hexforge::operators::test
