#pragma once
// The history panel's Qt-free model: where each event of the tree is drawn (row, lane),
// what it is relative to head (applied / undone / other branch), which linear runs are
// collapsed, and the per-state counts shown on hover. It follows a kernel::History by
// sync(): a new event gets its row and lane without touching the others (no relayout),
// a head move costs the length of the route plus the new redo chain, like the move
// itself in the document.
//
// Rows are event ids (ids are dense, in creation order), so an append is a new last
// row and nothing above it moves. A lane is a column; an event continues its parent's
// lane when nothing has been drawn in that lane since the parent, otherwise it takes
// the leftmost lane that is free from the parent's row down (a new branch, or a branch
// extended after others grew). Each lane's vertical segments are kept in row order, so
// painting a window of rows looks up only what crosses it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexforge/kernel/history.hpp"

namespace hexforge::gui {

enum class NodeStatus : std::uint8_t {
  Applied,      // on the root→head path (head included)
  Undone,       // below head along the redo choices: what redo would re-apply
  OtherBranch,  // anything else
};

struct HistoryNode {
  kernel::EventId id = kernel::kNone;
  kernel::EventId parent = kernel::kNone;
  std::size_t depth = 0;
  int lane = 0;
  int jumpLane = -1;  // >= 0: the line from the parent is broken; the arrow end under it is in this lane
  std::string label, operatorId;
  std::int64_t timeMs = 0;
  std::int64_t liveHexes = 0;  // of the state after this event, summed from the deltas
  std::vector<kernel::EventId> children;
  NodeStatus status = NodeStatus::OtherBranch;
  // Known only for states that were head when they were measured (see rememberQuality).
  std::optional<std::size_t> hangingVertices;
  std::optional<double> minScaledJacobian;
  kernel::EventId hiddenBy = kernel::kNone;  // the run start that hides this node
  std::size_t hiddenCount = 0;               // > 0: this node starts a collapsed run
};

// A branch from a state far above whose whole line would need a new lane (every lane is
// busy somewhere between the two rows) is drawn broken, as gitk does with long lines: a
// arrow end under the parent (JumpOut, in a lane free at the parent's row) and an arrow end into the
// child (JumpIn, in a lane free from the row above the child). The rows between stay free
// for other branches, so branching again and again from old states reuses lanes instead
// of adding one each time.
enum class SegmentKind : std::uint8_t { Whole, JumpOut, JumpIn };
inline constexpr std::size_t kMinJumpRows = 6;  // shorter lines (trying variants at the tip) are drawn whole

// One vertical piece of the tree in a lane: from the parent's row down to the child's
// (Whole), or one of a broken line's arrow ends (fromRow == toRow == the parent's row for
// JumpOut, the child's for JumpIn).
struct LaneSegment {
  std::size_t fromRow = 0, toRow = 0;
  kernel::EventId child = kernel::kNone;
  SegmentKind kind = SegmentKind::Whole;
};

class HistoryLayout {
 public:
  // Brings the model up to date with `history`: appends the events it does not have yet
  // (O(new events + their deltas' sizes)) and moves head. Returns true when something
  // changed. A different history (fewer events than the model) needs reset().
  bool sync(const kernel::History& history);
  void reset();

  std::size_t size() const { return nodes_.size(); }
  const HistoryNode& node(kernel::EventId e) const { return nodes_.at(e); }
  kernel::EventId head() const { return head_; }
  int laneCount() const { return int(lanes_.size()); }
  const std::vector<LaneSegment>& segments(int lane) const { return lanes_.at(std::size_t(lane)); }
  // Segments of `lane` that overlap rows [firstRow, lastRow], in row order (binary search).
  std::pair<std::size_t, std::size_t> segmentsCrossing(int lane, std::size_t firstRow, std::size_t lastRow) const;
  std::size_t headPathLength() const { return headPath_; }
  const std::vector<kernel::EventId>& redoChain() const { return redoChain_; }

  // ---- visible rows (collapsed runs hide their interior) ----
  std::size_t visibleRowCount() const { return visibleCount_; }
  bool isVisible(kernel::EventId e) const { return nodes_.at(e).hiddenBy == kernel::kNone; }
  // Position among the visible rows of `e`, or (hidden) of the next visible row below it.
  std::size_t displayRow(kernel::EventId e) const { return prefix(e); }
  kernel::EventId eventAtDisplayRow(std::size_t row) const;  // kNone past the end

  // Hides the linear run below `start`: the chain of only children, each with one child
  // itself, stopping before head and before a named state, so the run's end stays
  // visible. Returns how many were hidden (0: nothing to collapse).
  std::size_t collapseRun(kernel::EventId start, const std::vector<kernel::EventId>& keep = {});
  void expandRun(kernel::EventId start);
  // Collapses every run of at least `minLength` hidden nodes (O(events)).
  std::size_t collapseLongRuns(std::size_t minLength, const std::vector<kernel::EventId>& keep = {});

  // The leaf reached from `e` by following the redo choices (History::redoTarget).
  static kernel::EventId redoLeaf(const kernel::History& history, kernel::EventId e);

  // Counts measured on the head state, cached for its event.
  void rememberQuality(kernel::EventId e, std::size_t hanging, double minSj);

 private:
  void append(const kernel::Event& event);
  // Whether lane `l` has nothing drawn just below row `row` (an arrow end may go there).
  bool freeBelow(std::size_t l, std::size_t row) const;
  // The lane for a node at `row` reached by an arrow end from above: free from the row above,
  // preferring lanes whose last node already has children (no tip there to extend).
  int laneForJumpIn(std::size_t row) const;
  int addLane(std::size_t end);
  void moveHead(kernel::EventId to);
  bool refreshRedoChain(const kernel::History& history);
  void setVisible(kernel::EventId e, bool visible);
  std::size_t prefix(std::size_t row) const;  // visible rows before `row`

  std::vector<HistoryNode> nodes_;
  std::vector<std::vector<LaneSegment>> lanes_;
  std::vector<std::size_t> laneEnd_;  // last row drawn in each lane (a JumpOut arrow end counts to the row below)
  std::vector<kernel::EventId> laneTip_;  // last node placed in each lane (kNone: an arrow end was last)
  std::vector<int> fenwick_;          // visible flags, 1-based Fenwick tree over rows
  std::size_t visibleCount_ = 0;
  std::vector<kernel::EventId> redoChain_;
  std::size_t headPath_ = 0;
  kernel::EventId head_ = kernel::kNone;
};

}  // namespace hexforge::gui
