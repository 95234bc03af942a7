// The history panel's layout model (Qt-free): lanes and rows stay put under appends and
// equal a layout built from scratch; statuses match a brute-force reading of the
// History after undo/redo/checkout; collapsed runs and the visible-row index; hex
// counts summed from deltas equal the real states.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "hexforge/gui/history_layout.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "test_operators.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

const test::MoveVerticesOperator kMove;
const test::ExtrudeFacesOperator kExtrude;

EventId move(Document& doc) {
  return doc.apply(kMove, {{"dx", 0.01}, {"dy", 0.0}, {"dz", 0.0}}, Selection{{}, {}, {}, {0}}, {.timeMs = 1}).event;
}

// What each node should be, read from the History by definition.
NodeStatus expectedStatus(const History& h, EventId e) {
  if (h.isAncestor(e, h.head())) return NodeStatus::Applied;
  for (EventId x = h.redoTarget(h.head()); x != kNone; x = h.redoTarget(x))
    if (x == e) return NodeStatus::Undone;
  return NodeStatus::OtherBranch;
}

void expectStatuses(const HistoryLayout& layout, const History& h) {
  ASSERT_EQ(layout.size(), h.size());
  EXPECT_EQ(layout.head(), h.head());
  for (EventId e = 0; e < h.size(); ++e)
    EXPECT_EQ(int(layout.node(e).status), int(expectedStatus(h, e))) << "event " << e << " head " << h.head();
}

// No two segments of a lane overlap (a broken line's arrow ends take the half row below the
// parent and above the child), and every event but the root is reached either by one
// whole segment in its own lane or by an arrow end under its parent plus an arrow end into it.
void expectSoundLanes(const HistoryLayout& layout) {
  std::vector<int> whole(layout.size(), 0), out(layout.size(), 0), in(layout.size(), 0);
  for (int lane = 0; lane < layout.laneCount(); ++lane) {
    const auto& segs = layout.segments(lane);
    // Occupied half rows: [2*from, 2*to] for a whole line, [2r, 2r+1] / [2r-1, 2r] for arrow ends.
    auto span = [](const LaneSegment& g) {
      switch (g.kind) {
        case SegmentKind::Whole: return std::pair{2 * g.fromRow, 2 * g.toRow};
        case SegmentKind::JumpOut: return std::pair{2 * g.fromRow, 2 * g.fromRow + 1};
        case SegmentKind::JumpIn: break;
      }
      return std::pair{2 * g.toRow - 1, 2 * g.toRow};
    };
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const LaneSegment& g = segs[i];
      const HistoryNode& child = layout.node(g.child);
      if (i > 0) {
        EXPECT_GE(g.fromRow, segs[i - 1].fromRow) << "lane " << lane;  // row order
        EXPECT_GE(g.toRow, segs[i - 1].toRow) << "lane " << lane;
        EXPECT_GE(span(g).first, span(segs[i - 1]).second) << "lane " << lane << " segment " << i;
      }
      switch (g.kind) {
        case SegmentKind::Whole:
          EXPECT_LT(g.fromRow, g.toRow);
          EXPECT_EQ(g.fromRow, child.parent);
          EXPECT_EQ(g.toRow, g.child);
          EXPECT_EQ(child.lane, lane);
          EXPECT_EQ(child.jumpLane, -1);
          ++whole[g.child];
          break;
        case SegmentKind::JumpOut:
          EXPECT_EQ(g.fromRow, child.parent);
          EXPECT_EQ(child.jumpLane, lane);
          EXPECT_GE(g.child - child.parent, kMinJumpRows);
          ++out[g.child];
          break;
        case SegmentKind::JumpIn:
          EXPECT_EQ(g.toRow, g.child);
          EXPECT_EQ(child.lane, lane);
          ++in[g.child];
          break;
      }
    }
  }
  for (EventId e = 1; e < layout.size(); ++e) {
    if (layout.node(e).jumpLane < 0) EXPECT_EQ(whole[e] * 100 + out[e] * 10 + in[e], 100) << e;
    else EXPECT_EQ(whole[e] * 100 + out[e] * 10 + in[e], 11) << e;
  }
}

TEST(HistoryLayout, LanesAndRowsStayPutUnderAppendsAndEqualAFreshLayout) {
  Document doc = Document::withUnitCube();
  HistoryLayout layout;
  layout.sync(doc.history());
  for (int i = 0; i < 5; ++i) move(doc);  // 1..5 in lane 0
  layout.sync(doc.history());
  for (EventId e = 0; e <= 5; ++e) EXPECT_EQ(layout.node(e).lane, 0);
  doc.undo();
  doc.undo();  // head 3
  const EventId branch = move(doc);  // 6, a child of 3 beside 4
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(branch).parent, 3u);
  EXPECT_EQ(layout.node(branch).lane, 1);
  const EventId next = move(doc);  // continues its branch's lane
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(next).lane, 1);
  // The old leaf extended: nothing was drawn in lane 0 after it, so it continues there.
  doc.checkout(5);
  const EventId extended = move(doc);
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(extended).lane, 0);
  // A branch from the root (9 rows up) while lanes 0 and 1 run below it: no lane is free
  // all the way, so the line is broken — an arrow end under the root in lane 1 (free at row 0)
  // and the node in lane 1 (free from the row above it; lane 0's tip is right above).
  doc.checkout(0);
  const EventId fromRoot = move(doc);
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(fromRoot).jumpLane, 1);
  EXPECT_EQ(layout.node(fromRoot).lane, 1);
  EXPECT_EQ(layout.laneCount(), 2);
  // Branch 1 extended again: its lane has the root branch below its tip, and the line is
  // short (3 rows), so it is drawn whole in a new lane.
  doc.checkout(next);
  const EventId again = move(doc);
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(again).lane, 2);
  EXPECT_EQ(layout.node(again).jumpLane, -1);
  // A branch from 4 (7 rows up): lanes 0 and 1 are busy at row 4, lane 2 is free there
  // (for its arrow end); the node goes to the leftmost lane free above it: lane 0.
  doc.checkout(4);
  const EventId from4 = move(doc);
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(from4).jumpLane, 2);
  EXPECT_EQ(layout.node(from4).lane, 0);
  EXPECT_EQ(layout.laneCount(), 3);  // a whole line per branch would have needed 4

  std::vector<int> lanes;
  for (EventId e = 0; e < layout.size(); ++e) lanes.push_back(layout.node(e).lane);
  expectSoundLanes(layout);
  HistoryLayout fresh;
  fresh.sync(doc.history());
  for (EventId e = 0; e < layout.size(); ++e) EXPECT_EQ(fresh.node(e).lane, lanes[e]) << e;
  expectStatuses(layout, doc.history());
}

TEST(HistoryLayout, BranchingAgainAndAgainFromOldStatesReusesLanes) {
  // A main line of 30 states, then 40 times: check out an old state, edit twice.
  // Drawn whole, every such branch needs a lane of its own (each line runs from its old
  // row to the newest one, past all the others); broken lines keep the count small.
  Document doc = Document::withUnitCube();
  for (int i = 0; i < 30; ++i) move(doc);
  HistoryLayout layout;
  std::mt19937 random(7);
  std::vector<int> branchesFrom(30, 0);
  for (int i = 0; i < 40; ++i) {
    const EventId old = EventId(random() % 30);
    doc.checkout(old);
    move(doc);
    move(doc);
    layout.sync(doc.history());
    // The arrow ends under one state need a lane each (beside the main line's), and the newest
    // node one free lane: far fewer than the one lane per branch of whole lines.
    const int most = std::max(*std::max_element(branchesFrom.begin(), branchesFrom.end()), ++branchesFrom[old]);
    EXPECT_LE(layout.laneCount(), most + 2) << "after " << i + 1 << " branches";
  }
  EXPECT_LE(layout.laneCount(), 8);
  expectSoundLanes(layout);
  HistoryLayout fresh;
  fresh.sync(doc.history());
  for (EventId e = 0; e < layout.size(); ++e) {
    EXPECT_EQ(fresh.node(e).lane, layout.node(e).lane) << e;
    EXPECT_EQ(fresh.node(e).jumpLane, layout.node(e).jumpLane) << e;
  }
  // Trying variants at the tip (undo, edit, undo, edit): short lines, drawn whole.
  doc.checkout(layout.size() - 1);
  const EventId tip = doc.head();
  move(doc);
  for (int i = 0; i < 3; ++i) {
    doc.checkout(tip);
    move(doc);
  }
  layout.sync(doc.history());
  for (EventId e = tip + 1; e < layout.size(); ++e) EXPECT_EQ(layout.node(e).jumpLane, -1) << e;
  expectSoundLanes(layout);
}

TEST(HistoryLayout, StatusesFollowUndoRedoCheckoutAndNewBranches) {
  Document doc = Document::withUnitCube();
  HistoryLayout layout;
  for (int i = 0; i < 5; ++i) move(doc);
  doc.undo();
  doc.undo();
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(3).status, NodeStatus::Applied);
  EXPECT_EQ(layout.node(4).status, NodeStatus::Undone);
  EXPECT_EQ(layout.node(5).status, NodeStatus::Undone);
  EXPECT_EQ(layout.headPathLength(), 4u);
  move(doc);  // 6: a new branch; 4 and 5 are no longer what redo does
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(4).status, NodeStatus::OtherBranch);
  EXPECT_EQ(layout.node(6).status, NodeStatus::Applied);
  // Back to 3: redo goes to the last visited child (6).
  doc.undo();
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(6).status, NodeStatus::Undone);
  EXPECT_EQ(layout.node(4).status, NodeStatus::OtherBranch);
  EXPECT_EQ(HistoryLayout::redoLeaf(doc.history(), 3), 6u);
  doc.checkout(5);
  doc.checkout(3);
  layout.sync(doc.history());
  EXPECT_EQ(layout.node(4).status, NodeStatus::Undone);
  EXPECT_EQ(HistoryLayout::redoLeaf(doc.history(), 3), 5u);
  expectStatuses(layout, doc.history());

  // Random walks: after every step the incremental statuses equal the definition.
  std::mt19937 rng(7);
  for (int step = 0; step < 300; ++step) {
    const int what = int(rng() % 4);
    if (what == 0 && doc.canUndo()) doc.undo();
    else if (what == 1 && doc.canRedo()) doc.redo();
    else if (what == 2) doc.checkout(EventId(rng() % doc.history().size()));
    else move(doc);
    layout.sync(doc.history());
    expectStatuses(layout, doc.history());
    if (::testing::Test::HasFailure()) break;
  }
  expectSoundLanes(layout);
}

TEST(HistoryLayout, LinearRunsCollapseAndExpand) {
  Document doc = Document::withUnitCube();
  for (int i = 0; i < 10; ++i) move(doc);  // 0..10, head 10
  HistoryLayout layout;
  layout.sync(doc.history());
  EXPECT_EQ(layout.visibleRowCount(), 11u);
  EXPECT_EQ(layout.collapseRun(0), 9u);  // 1..9 hidden, the leaf (head) stays
  EXPECT_EQ(layout.visibleRowCount(), 2u);
  EXPECT_EQ(layout.eventAtDisplayRow(0), 0u);
  EXPECT_EQ(layout.eventAtDisplayRow(1), 10u);
  EXPECT_EQ(layout.eventAtDisplayRow(2), kNone);
  EXPECT_EQ(layout.displayRow(10), 1u);
  EXPECT_FALSE(layout.isVisible(5));
  // Head moving into the run opens it.
  doc.undo();
  layout.sync(doc.history());
  EXPECT_TRUE(layout.isVisible(9));
  EXPECT_EQ(layout.visibleRowCount(), 11u);
  // A kept (named) state and head end a run.
  EXPECT_EQ(layout.collapseRun(0, {5}), 4u);  // 1..4
  EXPECT_EQ(layout.collapseRun(5), 3u);       // 6..8, head 9 stays
  EXPECT_EQ(layout.visibleRowCount(), 4u);    // 0, 5, 9, 10
  EXPECT_EQ(layout.eventAtDisplayRow(2), 9u);
  // A new branch from a hidden node opens its run; the other stays collapsed.
  doc.checkout(2);
  move(doc);  // 11, child of 2
  layout.sync(doc.history());
  EXPECT_TRUE(layout.isVisible(1));
  EXPECT_TRUE(layout.isVisible(2));
  EXPECT_FALSE(layout.isVisible(7));
  EXPECT_EQ(layout.node(5).hiddenCount, 3u);
  layout.expandRun(5);
  EXPECT_EQ(layout.visibleRowCount(), layout.size());
  EXPECT_EQ(layout.collapseRun(5), 4u);  // 6..9 now: head moved to 11
  EXPECT_GT(layout.collapseLongRuns(1), 0u);
}

TEST(HistoryLayout, VisibleRowIndexMatchesBruteForce) {
  Document doc = Document::withUnitCube();
  std::mt19937 rng(11);
  for (int i = 0; i < 400; ++i) {
    if (rng() % 5 == 0) doc.checkout(EventId(rng() % doc.history().size()));
    move(doc);
  }
  HistoryLayout layout;
  layout.sync(doc.history());
  for (int round = 0; round < 60; ++round) {
    const EventId e = EventId(rng() % layout.size());
    if (rng() % 3 == 0) layout.expandRun(e);
    else layout.collapseRun(e);
    std::vector<EventId> visible;
    for (EventId x = 0; x < layout.size(); ++x)
      if (layout.isVisible(x)) visible.push_back(x);
    ASSERT_EQ(layout.visibleRowCount(), visible.size());
    for (std::size_t r = 0; r < visible.size(); ++r) {
      ASSERT_EQ(layout.eventAtDisplayRow(r), visible[r]) << r;
      ASSERT_EQ(layout.displayRow(visible[r]), r);
    }
  }
}

TEST(HistoryLayout, HexCountsFromTheDeltasEqualEachState) {
  Document doc(makeGrid(2, 1, 1), "grid", 0);
  const auto extrude = [&](HexId h, std::uint8_t f) {
    return doc.apply(kExtrude, {{"distance", 0.5}}, Selection{{}, {FaceRef{h, f}}, {}, {}}).event;
  };
  extrude(0, 0);
  extrude(1, 0);
  doc.undo();
  extrude(0, 1);
  extrude(0, 2);
  HistoryLayout layout;
  layout.sync(doc.history());
  for (EventId e = 0; e < doc.history().size(); ++e) {
    doc.checkout(e);
    EXPECT_EQ(layout.node(e).liveHexes, std::int64_t(doc.mesh().liveHexCount())) << e;
  }
}

}  // namespace
}  // namespace hexforge::gui
