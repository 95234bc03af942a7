// Journal round trip with the real operators: random edit/undo/checkout histories
// (fixed seeds), printed as a journal and run again, give the identical state: the same
// element ids, the same coordinate bits, the same DAG. With every branch printed, the
// replay also has the same event tree.

#include <gtest/gtest.h>

#include <random>

#include "hexforge/kernel/journal.hpp"
#include "hexforge/kernel/journal_replay.hpp"
#include "hexforge/kernel/registry.hpp"
#include "operator_test_support.hpp"
#include "core/core_operators.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Registry& coreRegistry() { return hexforge::operators::coreRegistry("test"); }

const Operator& op(const char* id) { return *coreRegistry().find(id); }

HexId randomLiveHex(const Mesh& m, std::mt19937& rng) {
  std::vector<HexId> live;
  for (HexId h = 0; h < m.hexCount(); ++h)
    if (m.isLive(h)) live.push_back(h);
  return live[std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(rng)];
}

FaceRef randomBoundaryFace(const Mesh& m, std::mt19937& rng) {
  const auto all = m.boundaryFaces();
  return all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)];
}

// A history with branches: operators with awkward distances, undos, and checkouts of
// random events, the way a user edits.
Document randomHistory(unsigned seed) {
  std::mt19937 rng(seed);
  Document doc = Document::withUnitCube();
  std::uniform_real_distribution<double> distance(0.05, 2.0);
  for (int step = 0; step < 40; ++step) {
    const Mesh& m = doc.mesh();
    const int pick = std::uniform_int_distribution<int>(0, 14)(rng);
    try {
      if (pick == 0 && m.liveHexCount() < 100) {
        doc.apply(op("subdivide2"), {}, {});
      } else if (pick == 1 && m.liveHexCount() < 300) {
        doc.apply(op("refine3"), {}, hexes({randomLiveHex(m, rng)}));
      } else if (pick == 2) {
        doc.apply(op("face-refine"), {}, faces({randomBoundaryFace(m, rng)}));
      } else if (pick <= 6) {
        doc.apply(op("extrude"), {{"distance", distance(rng)}}, faces({randomBoundaryFace(m, rng)}));
      } else if (pick == 7 && m.liveHexCount() > 1) {
        doc.apply(op("remove"), {}, hexes({randomLiveHex(m, rng)}));
      } else if (pick <= 9 && doc.canUndo()) {
        doc.undo();
      } else if (pick == 10) {
        doc.checkout(EventId(std::uniform_int_distribution<std::size_t>(0, doc.history().size() - 1)(rng)));
      } else if (pick == 11) {
        doc.apply(op("make-conforming"), {}, {});  // refuses when nothing hangs
      } else if (pick == 14 && m.liveHexCount() < 300) {
        const HexId h = randomLiveHex(m, rng);
        const auto& e = hex::kEdgeCorners[std::uniform_int_distribution<int>(0, 11)(rng)];
        std::uniform_real_distribution<double> ratio(0.1, 0.9);
        doc.apply(op("loop-cut"), {{"ratio", ratio(rng)}},
                  Selection{.edges = {{m.vertices(h)[e[0]], m.vertices(h)[e[1]]}}});
      } else if (pick >= 12) {
        // Vectors with awkward components must replay to the same bits.
        std::uniform_real_distribution<double> small(-0.2, 0.2);
        const Vec3 v(small(rng), small(rng), small(rng));
        const Parameters params = pick == 12 ? Parameters{{"by", v}}
                                             : Parameters{{"mode", std::string("rotate")}, {"angle", 100 * small(rng)},
                                                          {"axis", Vec3(v + Vec3(0, 0, 1))}};
        doc.apply(op("transform"), params, hexes({randomLiveHex(m, rng)}));
      }
    } catch (const KernelError&) {
      // Refused (e.g. an extrusion into existing hexes): the document is unchanged.
    }
  }
  return doc;
}

JournalRun replay(const std::string& journal) { return runJournal(parseJournal(journal, coreRegistry()), coreRegistry()); }

class JournalRoundTrip : public ::testing::TestWithParam<unsigned> {};

TEST_P(JournalRoundTrip, HeadPathReplaysToTheIdenticalState) {
  const Document doc = randomHistory(GetParam());
  const std::string journal = formatJournal(doc.history(), coreRegistry());
  const JournalRun run = replay(journal);
  EXPECT_TRUE(run.document->mesh() == doc.mesh()) << journal;
  EXPECT_EQ(run.document->mesh().stateHash(), doc.mesh().stateHash());
  const auto path = doc.history().pathFromRoot(doc.head());
  // The same DAG, its nodes tagged with the events of the path (renumbered 0..n-1).
  const Dag& a = doc.dag();
  const Dag& b = run.document->dag();
  ASSERT_EQ(b.operationCount(), a.operationCount());
  for (OperationId o = 0; o < a.operationCount(); ++o) {
    EXPECT_EQ(b.operation(o), a.operation(o));
    EXPECT_EQ(path.at(b.eventOf(o)), a.eventOf(o));
  }
  ASSERT_EQ(b.elementCount(), a.elementCount());
  for (HexId h = 0; h < a.elementCount(); ++h) EXPECT_EQ(b.producerOf(h), a.producerOf(h));
  ASSERT_EQ(run.document->history().size(), path.size());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Event& a = doc.history().event(path[i]);
    const Event& b = run.document->history().event(EventId(i));
    EXPECT_EQ(a.operatorId, b.operatorId);
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(toJson(a.parameters), toJson(b.parameters));
    EXPECT_EQ(a.selection, b.selection);
  }
  // Printing the replay gives the same text: the journal is a fixed point.
  EXPECT_EQ(formatJournal(run.document->history(), coreRegistry()), journal);
}

TEST_P(JournalRoundTrip, AllBranchesReplayTheWholeTree) {
  const Document doc = randomHistory(GetParam());
  const std::string journal = formatJournal(doc.history(), coreRegistry(), {.allBranches = true});
  const JournalRun run = replay(journal);
  const History& a = doc.history();
  const History& b = run.document->history();
  ASSERT_EQ(b.size(), a.size());
  EXPECT_EQ(b.head(), a.head());
  for (EventId e = 0; e < a.size(); ++e) {
    EXPECT_EQ(b.event(e).parent, a.event(e).parent);
    EXPECT_EQ(b.event(e).operatorId, a.event(e).operatorId);
    EXPECT_EQ(b.event(e).delta, a.event(e).delta) << "event " << e;
  }
  EXPECT_TRUE(run.document->mesh() == doc.mesh());
  EXPECT_TRUE(run.document->dag() == doc.dag());
}

INSTANTIATE_TEST_SUITE_P(Seeds, JournalRoundTrip, ::testing::Range(1u, 13u));

TEST(JournalRoundTrip, HistoriesHaveBranches) {
  // The property above is only worth something if the histories branch and move head.
  std::size_t branched = 0;
  for (unsigned seed = 1; seed < 13; ++seed) {
    const Document doc = randomHistory(seed);
    const auto leaves = doc.history().leaves();
    branched += leaves.size() > 1 && doc.history().pathFromRoot(doc.head()).size() < doc.history().size();
  }
  EXPECT_GE(branched, 8u);
}

}  // namespace
}  // namespace hexforge::operators::test
