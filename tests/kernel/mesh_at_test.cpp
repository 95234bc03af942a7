// Document::meshAt: the mesh of any state of a branching history, bit for bit the mesh a
// checkout gives (state and adjacency), without moving head or disturbing a preview;
// both of its ways (from head, from the root) are taken and agree.

#include <gtest/gtest.h>

#include <random>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/grid.hpp"
#include "test_operators.hpp"

using namespace hexforge::kernel;
using namespace hexforge::test;

namespace {

const MoveVerticesOperator kMove;
const ExtrudeFacesOperator kExtrude;
const RemoveHexesOperator kRemove;

// Same state (operator==: ids, coordinate bits, liveness) and the same adjacency: every
// face's neighbour and every vertex's corner list in the same order, which is what
// operators iterate (an exported file or a replayed journal depends on it).
void expectSameMesh(const Mesh& expected, const Mesh& actual) {
  ASSERT_TRUE(expected == actual) << "states differ";
  ASSERT_EQ(expected.stateHash(), actual.stateHash());
  ASSERT_EQ(expected.liveHexCount(), actual.liveHexCount());
  ASSERT_EQ(expected.liveVertexCount(), actual.liveVertexCount());
  for (HexId h = 0; h < expected.hexCount(); ++h) {
    if (!expected.isLive(h)) continue;
    for (int f = 0; f < 6; ++f) {
      const FaceRef a = expected.neighbor({h, std::uint8_t(f)}), b = actual.neighbor({h, std::uint8_t(f)});
      ASSERT_EQ(a.valid(), b.valid()) << "hex " << h << " face " << f;
      if (a.valid()) {
        ASSERT_TRUE(a.hex == b.hex && a.face == b.face) << "hex " << h << " face " << f;
      }
    }
  }
  for (VertexId v = 0; v < expected.vertexCount(); ++v) {
    ASSERT_EQ(expected.isVertexLive(v), actual.isVertexLive(v)) << "vertex " << v;
    if (!expected.isVertexLive(v)) continue;
    std::vector<std::pair<HexId, int>> x, y;
    expected.forEachCorner(v, [&](HexId h, int c) { x.emplace_back(h, c); });
    actual.forEachCorner(v, [&](HexId h, int c) { y.emplace_back(h, c); });
    ASSERT_EQ(x, y) << "vertex " << v;
  }
}

std::vector<HexId> liveHexes(const Mesh& m) {
  std::vector<HexId> out;
  for (HexId h = 0; h < m.hexCount(); ++h)
    if (m.isLive(h)) out.push_back(h);
  return out;
}

template <class T>
T pick(std::mt19937& rng, const std::vector<T>& items) {
  return items[std::uniform_int_distribution<std::size_t>(0, items.size() - 1)(rng)];
}

// A random session: edits (some of them big — every boundary face at once — so that
// early states are cheaper to build from the root), undos and checkouts, which make
// branches. Refused edits change nothing and are part of it.
void randomSession(Document& doc, std::mt19937& rng, int steps) {
  for (int i = 0; i < steps; ++i) {
    const Mesh& m = doc.mesh();
    try {
      switch (std::uniform_int_distribution<int>(0, 9)(rng)) {
        case 0:
        case 1: {
          Selection s;
          s.faces = {pick(rng, m.boundaryFaces())};
          doc.apply(kExtrude, {{"distance", 0.5}}, s);
          break;
        }
        case 2: {
          Selection s;
          s.faces = m.boundaryFaces();  // a big delta
          doc.apply(kExtrude, {{"distance", 0.25}}, s);
          break;
        }
        case 3: {
          Selection s;
          s.hexes = {pick(rng, liveHexes(m))};
          doc.apply(kRemove, {}, s);
          break;
        }
        case 4: {
          Selection s;
          s.vertices = {m.vertices(pick(rng, liveHexes(m)))[std::uniform_int_distribution<int>(0, 7)(rng)]};
          doc.apply(kMove, {{"dx", 0.05}, {"dz", -0.02}}, s);
          break;
        }
        case 5:
        case 6:
          if (doc.canUndo()) doc.undo();
          break;
        case 7:
          doc.checkout(EventId(std::uniform_int_distribution<std::size_t>(0, doc.history().size() - 1)(rng)));
          break;
        default:
          if (doc.canRedo()) doc.redo();
      }
    } catch (const KernelError&) {
    }
  }
}

TEST(MeshAt, EqualsCheckoutOnBranchingHistories) {
  int fromHead = 0, fromRoot = 0;
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    Document doc(makeGrid(2, 2, 1));
    randomSession(doc, rng, 60);
    ASSERT_GT(doc.history().leaves().size(), 2u) << "the history should branch";
    const EventId head = doc.head();
    const std::uint64_t headHash = doc.mesh().stateHash();
    // Every event, read with head fixed…
    std::vector<Mesh> states;
    for (EventId e = 0; e < doc.history().size(); ++e) {
      const auto plan = doc.planMeshAt(e);
      (plan.source == Document::MeshAtPlan::Source::FromRoot ? fromRoot : fromHead)++;
      states.push_back(doc.meshAt(e));
    }
    EXPECT_EQ(doc.head(), head);
    EXPECT_EQ(doc.mesh().stateHash(), headHash);
    // …equals the mesh after checking it out, in an order that walks the tree both ways.
    std::vector<EventId> order(doc.history().size());
    for (EventId e = 0; e < order.size(); ++e) order[e] = e;
    std::shuffle(order.begin(), order.end(), rng);
    for (EventId e : order) {
      SCOPED_TRACE("event " + std::to_string(e));
      doc.checkout(e);
      expectSameMesh(doc.mesh(), states[e]);
      // And from the new head, both ways again for a few other states.
      const EventId other = pick(rng, order);
      expectSameMesh(states[other], doc.meshAt(other));
    }
  }
  EXPECT_GT(fromHead, 0);
  EXPECT_GT(fromRoot, 0);
}

TEST(MeshAt, ChoosesTheCheaperWay) {
  Document doc(makeGrid(2, 2, 2));
  Selection all;
  all.faces = doc.mesh().boundaryFaces();
  ASSERT_NE(doc.apply(kExtrude, {{"distance", 0.5}}, all).event, kNone);  // event 1: 24 hexes
  Selection one;
  one.vertices = {0};
  ASSERT_NE(doc.apply(kMove, {{"dx", -0.1}}, one).event, kNone);  // event 2: one move
  // The root (8 hexes) is cheaper to build than to reach by reverting 24 new hexes…
  EXPECT_EQ(doc.planMeshAt(0).source, Document::MeshAtPlan::Source::FromRoot);
  // …event 1 is one move away from head.
  EXPECT_EQ(doc.planMeshAt(1).source, Document::MeshAtPlan::Source::FromHead);
  EXPECT_EQ(doc.planMeshAt(1).deltaElements, 1u);
  EXPECT_EQ(doc.planMeshAt(2).deltaElements, 0u);  // head itself: a copy
  Document fresh(makeGrid(2, 2, 2));
  expectSameMesh(fresh.mesh(), doc.meshAt(0));
}

TEST(MeshAt, LeavesAPreviewAloneAndShowsTheStateWithoutIt) {
  Document doc(makeGrid(2, 1, 1));
  Selection s;
  s.faces = {doc.mesh().boundaryFaces().front()};
  ASSERT_NE(doc.apply(kExtrude, {{"distance", 0.5}}, s).event, kNone);
  const Mesh atHead = doc.mesh();
  Selection v;
  v.vertices = {1};
  doc.preview(kMove, {{"dx", 0.1}}, v);
  ASSERT_TRUE(doc.previewing());
  const Mesh previewed = doc.mesh();
  ASSERT_FALSE(previewed == atHead);
  expectSameMesh(atHead, doc.meshAt(doc.head()));  // the event's state, not the preview's
  Document fresh(makeGrid(2, 1, 1));
  expectSameMesh(fresh.mesh(), doc.meshAt(0));
  EXPECT_TRUE(doc.previewing());
  EXPECT_TRUE(doc.mesh() == previewed);
  doc.cancelPreview();
  EXPECT_TRUE(doc.mesh() == atHead);
}

TEST(MeshAt, UnknownEventIsRefused) {
  Document doc(makeGrid(1, 1, 1));
  const std::uint64_t hash = doc.mesh().stateHash();
  EXPECT_THROW(doc.meshAt(7), KernelError);
  EXPECT_THROW(doc.meshAt(kNone), KernelError);
  EXPECT_EQ(doc.mesh().stateHash(), hash);
  EXPECT_EQ(doc.head(), 0u);
}

}  // namespace
