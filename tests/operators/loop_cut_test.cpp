// core.loop-cut: the sheet an edge crosses, split at a ratio measured from the edge's
// first vertex; exact counts, positions, conformity, undo; refusals.

#include <gtest/gtest.h>

#include <random>
#include <set>

#include <filesystem>

#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "hexforge/storage/mesh_files.hpp"

#include "operator_test_support.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

const LoopCut kLoopCut;

VertexId vertexAt(const Mesh& m, const Vec3& p) {
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    if (m.position(v) == p) return v;
  ADD_FAILURE() << "no vertex at " << p.transpose();
  return 0;
}

Selection edge(VertexId a, VertexId b) { return Selection{.edges = {{a, b}}}; }

TEST(LoopCut, SplitsTheWholeSheetOfAGridAtTheRatioFromTheFirstVertex) {
  Document doc(makeGrid(3, 3, 3), "grid", 0);
  const Mesh before = doc.mesh();
  const Mesh& m = doc.mesh();
  // The edge from x = 2 to x = 1 on the bottom: its sheet is the 9 hexes with x in [1, 2].
  const VertexId a = vertexAt(m, {2, 0, 0}), b = vertexAt(m, {1, 0, 0});
  const auto r = applyChecked(doc, kLoopCut, {{"ratio", 0.25}}, edge(a, b));
  EXPECT_EQ(r.label, "Loop cut: 9 hexes split at 0.25");
  EXPECT_EQ(m.liveHexCount(), 27u - 9 + 18);
  EXPECT_EQ(m.vertexCount(), 64u + 16);
  for (VertexId v = 64; v < m.vertexCount(); ++v) EXPECT_EQ(m.position(v).x(), 1.75) << v;  // 2 + 0.25 × (1 − 2)
  const auto s = computeStatistics(m);
  EXPECT_EQ(s.hangingVertices, 0u);
  EXPECT_EQ(s.genus, 0);
  EXPECT_NEAR(s.sjMin, 1.0, 1e-12);
  EXPECT_NEAR(meshVolume(m), 27.0, 1e-12);
  doc.undo();
  EXPECT_TRUE(doc.mesh() == before);
}

TEST(LoopCut, EveryAxisOfARotatedHexSplitsIntoPositiveChildren) {
  // One hex, each of its 12 edges: 3 directions × 4 edges, both children positive.
  for (int e = 0; e < 12; ++e) {
    Document doc(shearedGrid(1, 1, 1), "hex", 0);
    const double volume = meshVolume(doc.mesh());
    const auto& c = hex::kEdgeCorners[e];
    const auto& v = doc.mesh().vertices(0);
    applyChecked(doc, kLoopCut, {{"ratio", 0.3}}, edge(v[c[0]], v[c[1]]));
    EXPECT_EQ(doc.mesh().liveHexCount(), 2u) << e;
    EXPECT_NEAR(meshVolume(doc.mesh()), volume, 1e-12) << e;
  }
}

TEST(LoopCut, ARingsSheetGoesAllTheWayRound) {
  // A 3×3×1 ring (the centre removed): a radial edge's sheet is a sheet across the ring's
  // one side; an edge along the ring's circumference goes round the hole and back.
  Document doc(makeGrid(3, 3, 1), "grid", 0);
  doc.apply(Remove(), {}, hexes({4}), kChecked);
  const Mesh& m = doc.mesh();
  applyChecked(doc, kLoopCut, {}, edge(vertexAt(m, {0, 0, 0}), vertexAt(m, {0, 0, 1})));  // vertical: every hex
  EXPECT_EQ(m.liveHexCount(), 16u);
  EXPECT_EQ(computeStatistics(m).genus, 1);
  EXPECT_EQ(computeStatistics(m).hangingVertices, 0u);
}

TEST(LoopCut, RefusalsSayWhyAndChangeNothing) {
  Document doc = Document::withUnitCube();
  applyChecked(doc, Subdivide2(), {}, {});
  applyChecked(doc, Refine3(), {}, hexes({1}));
  const Mesh before = doc.mesh();
  auto why = [&](const Selection& s) -> std::string {
    try {
      doc.apply(kLoopCut, {}, s, kChecked);
    } catch (const KernelError& e) {
      EXPECT_TRUE(doc.mesh() == before);
      return e.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
  };
  const Mesh& m = doc.mesh();
  // The far octant: its x-sheet holds the coarse neighbour of the refined octant at the origin.
  const VertexId o = vertexAt(m, {1, 1, 1}), x = vertexAt(m, {0.5, 1, 1}), y = vertexAt(m, {1, 0.5, 1});
  std::string w = why(Selection{.edges = {{o, x}, {o, y}}});
  EXPECT_NE(w.find("select one edge"), std::string::npos) << w;
  w = why(edge(o, x));
  EXPECT_NE(w.find("run make-conforming first"), std::string::npos) << w;
}


// On the paper's models (the val prisms, the CAD parts, the torus): every edge of a few
// hexes spread over the model, cut. Each cut splits its whole sheet, so the live hexes
// grow by exactly the sheet's size (the estimate's, from a walk alone), nothing hangs
// anywhere, and the invariants hold on the whole mesh.
TEST(LoopCut, OnThePaperModelsDoublesExactlyTheSheetAndLeavesNothingHanging) {
  for (const char* file : {"val3.mesh", "val5.mesh", "val11.mesh", "CAD2.mesh", "SGP.mesh", "Torus.mesh"}) {
    SCOPED_TRACE(file);
    const auto loaded = storage::loadMesh(std::filesystem::path(HEXFORGE_MODELS_DIR) / file);
    Document doc(storage::compactSoup(loaded.mesh), file, 0);
    const Mesh& m = doc.mesh();
    ASSERT_TRUE(findHangingVertices(m).empty());
    std::size_t cuts = 0;
    for (HexId h : {HexId(0), HexId(m.hexCount() / 2), HexId(m.hexCount() - 1)})
      for (const auto& e : hex::kEdgeCorners) {
        const auto& v = m.vertices(h);
        const Selection s{.edges = {{v[e[0]], v[e[1]]}}};
        const std::size_t before = m.liveHexCount();
        const auto estimate = doc.estimate(kLoopCut, {}, s);
        ASSERT_TRUE(estimate);
        const std::size_t sheet = estimate->newHexes / 2;
        applyChecked(doc, kLoopCut, {{"ratio", 0.25}}, s);
        EXPECT_EQ(m.liveHexCount(), before + sheet);
        EXPECT_TRUE(findHangingVertices(m).empty());
        doc.undo();
        ++cuts;
      }
    EXPECT_EQ(cuts, 36u);
    EXPECT_TRUE(doc.mesh() == Document(storage::compactSoup(loaded.mesh), file, 0).mesh());
  }
}

// The loop cut's (and pad's) interface check scans only the quads near what it touches:
// that scan must report every pair whose vertex or quad corner lies in its box, and only
// pairs the whole-mesh scan reports.
TEST(HangingVerticesInARegion, FindEveryPairTouchingTheBoxAndNoOther) {
  Document doc = Document::withUnitCube();
  applyChecked(doc, Subdivide2(), {}, {});
  applyChecked(doc, Subdivide2(), {}, {});
  std::vector<HexId> live;
  for (HexId h = 0; h < doc.mesh().hexCount(); ++h)
    if (doc.mesh().isLive(h)) live.push_back(h);
  ASSERT_EQ(live.size(), 64u);
  applyChecked(doc, Refine3(), {}, hexes({live[5], live[40]}));
  const Mesh& mesh = doc.mesh();
  const auto all = findHangingVertexFaces(mesh);
  ASSERT_FALSE(all.empty());
  auto key = [](const HangingVertex& h) { return std::pair(h.vertex, packFace(h.face.hex, h.face.face)); };
  std::set<std::pair<VertexId, std::uint64_t>> whole;
  for (const auto& h : all) whole.insert(key(h));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> at(-0.1, 1.1), size(0, 0.4);
  std::size_t nonEmpty = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 lo(at(rng), at(rng), at(rng));
    const Vec3 hi = lo + Vec3(size(rng), size(rng), size(rng));
    auto inBox = [&](VertexId v) {
      const Vec3& p = mesh.position(v);
      return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
    };
    std::set<std::pair<VertexId, std::uint64_t>> near;
    for (const auto& h : findHangingVertexFaces(mesh, lo, hi)) {
      EXPECT_TRUE(whole.count(key(h))) << "a pair the whole-mesh scan does not report";
      near.insert(key(h));
    }
    nonEmpty += !near.empty();
    for (const auto& h : all) {
      const auto q = mesh.faceVertices(h.face);
      if (inBox(h.vertex) || std::any_of(q.begin(), q.end(), inBox)) {
        EXPECT_TRUE(near.count(key(h))) << "vertex " << h.vertex << " on face " << h.face.hex << ":" << int(h.face.face)
                                        << " touches the box but was not found";
      }
    }
  }
  EXPECT_GT(nonEmpty, 10u);  // the boxes did meet the interfaces
}

}  // namespace
}  // namespace hexforge::operators::test
