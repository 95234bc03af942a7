// core.untangle: a free move that inverts hexes, then untangle — every scaled Jacobian
// positive again, the boundary where it was bit for bit; undo and redo exact; the same
// state gives the same bits; a hex no free vertex can mend, and a budget too small, are
// refused naming the hexes with nothing changed; a region keeps its outside; the journal
// replays bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include <tbb/global_control.h>

#include "common/interface_vertices.hpp"
#include "core/core_operators.hpp"
#include "geometry/geometry_operators.hpp"
#include "hexforge/kernel/journal.hpp"
#include "hexforge/kernel/journal_replay.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/spatial/triangle_bvh.hpp"
#include "hexforge/storage/blobs.hpp"
#include "operator_test_support.hpp"
#include "project/project_operators.hpp"
#include "target_shapes.hpp"
#include "refine/refine_operators.hpp"
#include "targets/target_operators.hpp"
#include "untangle/untangle_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Untangle kUntangle;
const Transform kTransform;

constexpr int kN = 10;

VertexId gridVertex(int i, int j, int k) { return gridVertexId(kN, kN, i, j, k); }

std::vector<HexId> invertedHexes(const Mesh& m, double floor = 0) {
  std::vector<HexId> out;
  for (HexId h = 0; h < m.hexCount(); ++h)
    if (m.isLive(h) && !(scaledJacobian(m, h) > floor)) out.push_back(h);
  return out;
}

bool onGridBoundary(const Vec3& p, int n) {
  for (int k = 0; k < 3; ++k)
    if (p[k] == 0 || p[k] == n) return true;
  return false;
}

// A 10×10×10 grid where a free move (core.transform, allow-inverted=true) pushed four
// interior vertices past their neighbours: the hexes around each are inverted.
Document tangledGrid() {
  Document doc(makeGrid(kN, kN, kN), "grid", 0);
  const Parameters freeMove{{"by", Vec3(1.3, 0.4, -0.2)}, {"allow-inverted", true}};
  // (Not applyChecked: its whole-mesh check would refuse the inverted hexes they leave.)
  doc.apply(kTransform, freeMove,
            vertices({gridVertex(3, 3, 3), gridVertex(6, 6, 6), gridVertex(2, 7, 4), gridVertex(7, 2, 5)}));
  doc.apply(kTransform, {{"by", Vec3(0, -1.6, 0.9)}, {"allow-inverted", true}}, vertices({gridVertex(5, 4, 7)}));
  return doc;
}

TEST(Untangle, AFreeMoveThatInvertsHexesIsUntangledWithTheBoundaryKept) {
  Document doc = tangledGrid();
  const Mesh before = doc.mesh();
  ASSERT_GE(invertedHexes(before).size(), 10u);
  const auto r = applyChecked(doc, kUntangle, {}, {});
  EXPECT_NE(r.event, kNone);
  EXPECT_NE(r.label.find("Untangle "), std::string::npos) << r.label;
  const Mesh& m = doc.mesh();
  EXPECT_TRUE(invertedHexes(m).empty());
  for (HexId h = 0; h < m.hexCount(); ++h) EXPECT_GT(scaledJacobian(m, h), 0) << h;
  // boundary=fixed: every boundary vertex has the same bits; only interior ones moved.
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    if (onGridBoundary(before.position(v), kN)) {
      EXPECT_EQ(m.position(v).x(), before.position(v).x()) << v;
      EXPECT_EQ(m.position(v).y(), before.position(v).y()) << v;
      EXPECT_EQ(m.position(v).z(), before.position(v).z()) << v;
    }
  const Event& e = doc.history().event(doc.head());
  EXPECT_FALSE(e.invertsElements);
  ASSERT_FALSE(e.delta.moves.empty());
  for (const auto& mv : e.delta.moves) EXPECT_FALSE(onGridBoundary(mv.from, kN)) << mv.vertex;
}

// The unit cube as a 4×4×4 grid with a ball of radius 0.42 inside it as its target.
Document ballInACube() {
  Document doc(makeGrid(4, 4, 4, 0.25), "grid", 0);
  doc.apply(TargetAdd(), {{"file", std::string("ball.obj")}}, {},
            {.files = {{"file", storage::triangleSurfaceBlob(hexforge::test::icosphere(0.42, 3, Vec3(0.5, 0.5, 0.5)))}}});
  return doc;
}

TEST(Untangle, AFreeProjectionThatInvertsHexesIsUntangled) {
  // core.project free=true pulls the cube's corners in past their neighbours: the eight
  // corner hexes fold, and their corners' frames lie on the surface alone, so with the
  // boundary fixed nothing can mend them (refused before solving, naming them); with
  // boundary=free every hex is positive again, and undo and redo are exact.
  Document doc = ballInACube();
  doc.apply(Project(), {{"free", true}}, {});
  ASSERT_TRUE(doc.history().event(doc.head()).invertsElements);
  ASSERT_EQ(invertedHexes(doc.mesh()), (std::vector<HexId>{0, 3, 12, 15, 48, 51, 60, 63}));
  expectRefusal(doc, [&] { doc.apply(kUntangle, {}, {}); },
                {"8 hexes are inverted where no vertex may move: 0, 3, 12, 15, 48, 51, 60, 63", "pass boundary=free",
                 "nothing was changed"});
  const Mesh projected = doc.mesh();
  applyChecked(doc, kUntangle, {{"boundary", std::string("free")}}, {});
  const Mesh& m = doc.mesh();
  for (HexId h = 0; h < m.hexCount(); ++h) EXPECT_GT(scaledJacobian(m, h), 0) << h;
  EXPECT_FALSE(doc.history().event(doc.head()).invertsElements);
  const Mesh untangled = m;
  doc.undo();
  EXPECT_TRUE(doc.mesh() == projected);
  doc.redo();
  EXPECT_TRUE(doc.mesh() == untangled);
}

TEST(Untangle, BoundaryTargetUnfoldsTheSurfaceOnTheTarget) {
  // The case: after the free projection, untangle with the boundary vertices
  // constrained to the target — they slide on the ball until every hex is positive.
  Document doc = ballInACube();
  doc.apply(Project(), {{"free", true}}, {});
  ASSERT_FALSE(invertedHexes(doc.mesh()).empty());
  const Mesh projected = doc.mesh();
  applyChecked(doc, kUntangle, {{"boundary", std::string("target")}}, {});
  const Mesh& m = doc.mesh();
  for (HexId h = 0; h < m.hexCount(); ++h) EXPECT_GT(scaledJacobian(m, h), 0) << h;
  const TriangleSurface ball = hexforge::test::icosphere(0.42, 3, Vec3(0.5, 0.5, 0.5));
  const spatial::TriangleBvh bvh(ball.points, ball.triangles);
  std::size_t onTarget = 0;
  for (const FaceRef& f : m.boundaryFaces())
    for (VertexId v : m.faceVertices(f)) {
      EXPECT_LE(bvh.closestPoint(m.position(v)).distance, 1e-12) << v;
      ++onTarget;
    }
  EXPECT_GT(onTarget, 0u);
  // Exact undo, and the same bits again from the same state.
  const Mesh untangled = m;
  doc.undo();
  EXPECT_TRUE(doc.mesh() == projected);
  applyChecked(doc, kUntangle, {{"boundary", std::string("target")}}, {});
  EXPECT_TRUE(doc.mesh() == untangled);
}

TEST(Untangle, OnlyVerticesNearTheTangleMove) {
  // One vertex pushed past its neighbour: the first attempt, with the free vertices within
  // two rings of the inverted hexes, mends it; the rest of the mesh keeps its bits.
  Document doc(makeGrid(kN, kN, kN), "grid", 0);
  doc.apply(kTransform, {{"by", Vec3(1.4, 0.2, 0.1)}, {"allow-inverted", true}}, vertices({gridVertex(3, 4, 5)}));
  ASSERT_FALSE(invertedHexes(doc.mesh()).empty());
  applyChecked(doc, kUntangle, {}, {});
  EXPECT_TRUE(invertedHexes(doc.mesh()).empty());
  const auto& moves = doc.history().event(doc.head()).delta.moves;
  EXPECT_FALSE(moves.empty());
  for (const auto& mv : moves) {
    const int i = int(mv.vertex % (kN + 1)), j = int(mv.vertex / (kN + 1) % (kN + 1)),
              k = int(mv.vertex / ((kN + 1) * (kN + 1)));
    // The inverted hexes are those at the pushed vertex: their vertices within 1 of it (in
    // lattice steps), two rings more: 3.
    EXPECT_LE(std::max({std::abs(i - 3), std::abs(j - 4), std::abs(k - 5)}), 3) << mv.vertex;
  }
}

TEST(Untangle, UndoIsExactAndRedoAndApplyingAgainGiveTheSameBits) {
  Document doc = tangledGrid();
  const Mesh before = doc.mesh();
  applyChecked(doc, kUntangle, {}, {});
  const Mesh after = doc.mesh();
  const EventId event = doc.head();
  doc.undo();
  EXPECT_TRUE(doc.mesh() == before);
  EXPECT_EQ(doc.mesh().stateHash(), before.stateHash());
  doc.redo();
  EXPECT_TRUE(doc.mesh() == after);
  doc.undo();
  // Applying again from the same state: a new event, the same bits.
  applyChecked(doc, kUntangle, {}, {});
  EXPECT_NE(doc.head(), event);
  EXPECT_TRUE(doc.mesh() == after);
  EXPECT_EQ(doc.history().event(doc.head()).delta, doc.history().event(event).delta);
}

TEST(Untangle, TwoDocumentsInTheSameStateGetTheSameBits) {
  Document a = tangledGrid(), b = tangledGrid();
  applyChecked(a, kUntangle, {{"sj-floor", 0.1}}, {});
  applyChecked(b, kUntangle, {{"sj-floor", 0.1}}, {});
  EXPECT_TRUE(a.mesh() == b.mesh());
  EXPECT_EQ(a.mesh().stateHash(), b.mesh().stateHash());
}

TEST(Untangle, OneThreadOrTwoGiveTheSameBits) {
  std::optional<Mesh> one;
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    Document doc = tangledGrid();
    applyChecked(doc, kUntangle, {{"boundary", std::string("free")}}, {});
    if (!one) one = doc.mesh();
    else EXPECT_TRUE(doc.mesh() == *one);
  }
}

TEST(Untangle, SjFloorIsReached) {
  Document doc = tangledGrid();
  applyChecked(doc, kUntangle, {{"sj-floor", 0.3}}, {});
  EXPECT_TRUE(invertedHexes(doc.mesh(), 0.3).empty());
}

TEST(Untangle, AHexInvertedByItsBoundaryVerticesAloneIsRefusedNamingIt) {
  // A 4×4×1 slab has no interior vertex: pushing a top vertex below the bottom inverts the
  // four hexes around it, and boundary=fixed leaves nothing to move.
  Document doc(makeGrid(4, 4, 1), "slab", 0);
  doc.apply(kTransform, {{"by", Vec3(0, 0, -1.5)}, {"allow-inverted", true}}, vertices({gridVertexId(4, 4, 2, 2, 1)}));
  const auto bad = invertedHexes(doc.mesh());
  ASSERT_EQ(bad, (std::vector<HexId>{5, 6, 9, 10}));
  expectRefusal(doc, [&] { doc.apply(kUntangle, {}, {}); },
                {"core.untangle: 4 hexes are inverted where no vertex may move: 5, 6, 9, 10 (a corner and its three "
                 "edge neighbours, or all eight vertices, are on the boundary, which boundary=fixed keeps); pass "
                 "boundary=free or target; nothing was changed"});
  // With the boundary free the slab can be mended.
  applyChecked(doc, kUntangle, {{"boundary", std::string("free")}}, {});
  EXPECT_TRUE(invertedHexes(doc.mesh()).empty());
}

TEST(Untangle, ABudgetTooSmallIsRefusedNamingTheHexesLeft) {
  Document doc = tangledGrid();
  expectRefusal(doc, [&] { doc.apply(kUntangle, {{"iterations", std::int64_t(1)}}, {}); },
                {"core.untangle: could not untangle within 1 iteration; 20 hexes stay inverted: 223, 233, ",
                 " and 10 more (least",
                 "raise iterations",
                 "nothing was changed"});
}

TEST(Untangle, AnImpossibleShapeIsRefused) {
  // 2×2×2: the only free vertex is the centre; the top face's centre pushed below the
  // bottom face's leaves it no place where all eight hexes are positive.
  Document doc(makeGrid(2, 2, 2), "cube", 0);
  doc.apply(kTransform, {{"by", Vec3(0, 0, -2.5)}, {"allow-inverted", true}}, vertices({gridVertexId(2, 2, 1, 1, 2)}));
  expectRefusal(doc, [&] { doc.apply(kUntangle, {}, {}); }, {"core.untangle: could not untangle", "stay inverted"});
}

TEST(Untangle, NonConformingInterfacesStayPutEvenWithTheBoundaryFree) {
  // A corner hex of a 4×4×4 grid refined 3×3×3: its neighbours' faces towards it have
  // vertices hanging on them. A tangle right beside it is mended with boundary=free without
  // moving any vertex of that interface (it would open a crack).
  Document doc(makeGrid(4, 4, 4), "grid", 0);
  applyChecked(doc, Refine3(), {}, hexes({0}));
  const std::vector<VertexId> pinned = interfaceVertices(doc.mesh());
  ASSERT_FALSE(pinned.empty());
  doc.apply(kTransform, {{"by", Vec3(-1.3, 0.2, 0.1)}, {"allow-inverted", true}},
            vertices({vertexAt(doc.mesh(), Vec3(2, 2, 2))}));
  ASSERT_FALSE(invertedHexes(doc.mesh()).empty());
  applyChecked(doc, kUntangle, {{"boundary", std::string("free")}}, {});
  EXPECT_TRUE(invertedHexes(doc.mesh()).empty());
  for (const auto& mv : doc.history().event(doc.head()).delta.moves)
    EXPECT_FALSE(std::binary_search(pinned.begin(), pinned.end(), mv.vertex)) << mv.vertex;
  EXPECT_EQ(interfaceVertices(doc.mesh()), pinned);
}

TEST(Untangle, APartCutOffFromTheTangleEndsTheAttempts) {
  // The impossible 2×2×2 beside a separate 3×3×3 block: the rings never reach the block's
  // free vertices, so the attempts end when they stop growing instead of going on.
  HexSoup soup = makeGrid(2, 2, 2);
  const HexSoup block = makeGrid(3, 3, 3);
  const VertexId offset = VertexId(soup.points.size());
  for (const Vec3& p : block.points) soup.points.push_back(p + Vec3(10, 0, 0));
  for (HexVertices h : block.hexes) {
    for (VertexId& v : h) v += offset;
    soup.hexes.push_back(h);
  }
  Document doc(std::move(soup), "two parts", 0);
  doc.apply(kTransform, {{"by", Vec3(0, 0, -2.5)}, {"allow-inverted", true}}, vertices({gridVertexId(2, 2, 1, 1, 2)}));
  expectRefusal(doc, [&] { doc.apply(kUntangle, {}, {}); }, {"could not untangle", "stay inverted"});
}

TEST(Untangle, NothingToUntangleIsRefusedWithoutAnEvent) {
  Document doc(makeGrid(3, 3, 3), "grid", 0);
  expectRefusal(doc, [&] { doc.apply(kUntangle, {}, {}); }, {"nothing to untangle"});
}

TEST(Untangle, ASelectedRegionUntanglesInsideAndKeepsItsOutside) {
  Document doc = tangledGrid();
  // The 4×4×4 block of hexes (2..5)³ around vertex (3,3,3), the only tangle inside it.
  Selection region;
  for (int k = 1; k < 6; ++k)
    for (int j = 1; j < 6; ++j)
      for (int i = 1; i < 6; ++i) region.hexes.push_back(HexId(i + kN * (j + kN * k)));
  const Mesh before = doc.mesh();
  std::vector<HexId> badInside;
  for (HexId h : invertedHexes(before))
    if (std::find(region.hexes.begin(), region.hexes.end(), h) != region.hexes.end()) badInside.push_back(h);
  ASSERT_FALSE(badInside.empty());
  // The hexes outside stay inverted, so no whole-mesh check here: the kernel's own check of
  // the hexes around the moves is what the commit passed.
  doc.apply(kUntangle, {}, region);
  for (HexId h : region.hexes) EXPECT_GT(scaledJacobian(doc.mesh(), h), 0) << h;
  // Only vertices strictly inside the block moved (lattice 1..6 → inside 2..5).
  for (const auto& mv : doc.history().event(doc.head()).delta.moves) {
    const VertexId v = mv.vertex;
    const int i = int(v % (kN + 1)), j = int(v / (kN + 1) % (kN + 1)), k = int(v / ((kN + 1) * (kN + 1)));
    EXPECT_TRUE(i >= 2 && i <= 5 && j >= 2 && j <= 5 && k >= 2 && k <= 5) << v;
  }
}

TEST(Untangle, TheJournalReplaysBitForBit) {
  const Registry& registry = hexforge::operators::coreRegistry("test");
  Document doc = Document::withUnitCube();
  for (int i = 0; i < 3; ++i) doc.apply(*registry.find("subdivide2"), {}, {});  // 8×8×8 in the unit cube
  const VertexId v = vertexAt(doc.mesh(), Vec3(0.375, 0.5, 0.625));
  const VertexId w = vertexAt(doc.mesh(), Vec3(0.625, 0.25, 0.5));
  doc.apply(*registry.find("transform"), {{"by", Vec3(0.2, 0.05, -0.03)}, {"allow-inverted", true}}, vertices({v}));
  doc.apply(*registry.find("transform"), {{"by", Vec3(-0.1, 0.21, 0.07)}, {"allow-inverted", true}}, vertices({w}));
  ASSERT_FALSE(invertedHexes(doc.mesh()).empty());
  doc.apply(*registry.find("untangle"), {{"sj-floor", 0.05}}, {});
  ASSERT_TRUE(invertedHexes(doc.mesh(), 0.05).empty());
  const std::string journal = formatJournal(doc.history(), registry);
  EXPECT_NE(journal.find("untangle sj-floor=0.05"), std::string::npos) << journal;
  const JournalRun run = runJournal(parseJournal(journal, registry), registry);
  EXPECT_TRUE(run.document->mesh() == doc.mesh()) << journal;
  EXPECT_EQ(run.document->mesh().stateHash(), doc.mesh().stateHash());
  EXPECT_EQ(run.document->history().event(run.document->head()).delta, doc.history().event(doc.head()).delta);
}

}  // namespace
}  // namespace hexforge::operators::test
