#include "hexforge/gui/history_layout.hpp"

#include <algorithm>

namespace hexforge::gui {

using namespace hexforge::kernel;

void HistoryLayout::reset() { *this = HistoryLayout(); }

bool HistoryLayout::sync(const History& history) {
  if (history.size() < nodes_.size()) reset();  // another document
  const bool grew = history.size() > nodes_.size();
  for (EventId e = EventId(nodes_.size()); e < history.size(); ++e) append(history.event(e));
  const bool moved = history.head() != head_;
  if (moved) moveHead(history.head());
  // Redo choices can change with head back where it was (checkout away and back between
  // two syncs), so the redo chain is re-read every time: O(its length).
  return refreshRedoChain(history) || grew || moved;
}

bool HistoryLayout::refreshRedoChain(const History& history) {
  std::vector<EventId> chain;
  if (head_ != kNone)
    for (EventId e = history.redoTarget(head_); e != kNone && e < nodes_.size(); e = history.redoTarget(e))
      chain.push_back(e);
  if (chain == redoChain_) return false;
  for (EventId e : redoChain_)
    if (nodes_[e].status == NodeStatus::Undone) nodes_[e].status = NodeStatus::OtherBranch;
  for (EventId e : chain) nodes_[e].status = NodeStatus::Undone;
  redoChain_ = std::move(chain);
  return true;
}

void HistoryLayout::append(const Event& event) {
  const EventId e = event.id;
  const std::size_t row = e;
  HistoryNode n;
  n.id = e;
  n.parent = event.parent;
  n.label = event.label;
  n.operatorId = event.operatorId;
  n.timeMs = event.timeMs;
  std::int64_t born = 0;
  for (std::uint8_t live : event.delta.bornLive) born += live != 0;
  n.liveHexes = born - std::int64_t(event.delta.killedHexes.size());
  if (event.parent == kNone || event.parent >= nodes_.size()) {
    n.lane = 0;
    if (lanes_.empty()) addLane(row);
    laneTip_[0] = e;
  } else {
    HistoryNode& p = nodes_[event.parent];
    // A node gaining a child inside (or at the start of) a collapsed run breaks the run.
    if (p.hiddenBy != kNone) expandRun(p.hiddenBy);
    if (p.hiddenCount > 0 && !p.children.empty()) expandRun(p.id);
    n.depth = p.depth + 1;
    n.liveHexes += p.liveHexes;
    const std::size_t from = event.parent;
    int lane = p.lane;
    if (laneEnd_[std::size_t(lane)] != from) {
      // The parent's lane is taken below it: the leftmost lane free from its row on.
      lane = -1;
      for (std::size_t l = 0; l < laneEnd_.size() && lane < 0; ++l)
        if (laneEnd_[l] < from) lane = int(l);
    }
    if (lane < 0 && row - from >= kMinJumpRows) {
      // No lane is free all the way: a broken line, its arrow ends wherever there is room.
      int out = -1;
      for (std::size_t l = 0; l < lanes_.size() && out < 0; ++l)
        if (freeBelow(l, from)) out = int(l);
      if (out < 0) out = addLane(from + 1);
      auto& outSegs = lanes_[std::size_t(out)];
      const auto at = std::upper_bound(outSegs.begin(), outSegs.end(), from,
                                       [](std::size_t r, const LaneSegment& g) { return r < g.fromRow; });
      outSegs.insert(at, {from, from, e, SegmentKind::JumpOut});
      if (laneEnd_[std::size_t(out)] <= from) {
        laneEnd_[std::size_t(out)] = from + 1;  // the arrow end hangs below the parent's row
        laneTip_[std::size_t(out)] = kNone;
      }
      int in = laneForJumpIn(row);
      if (in < 0) in = addLane(row);
      n.lane = in;
      n.jumpLane = out;
      lanes_[std::size_t(in)].push_back({row, row, e, SegmentKind::JumpIn});
    } else {
      if (lane < 0) lane = addLane(0);
      n.lane = lane;
      lanes_[std::size_t(lane)].push_back({from, row, e});
    }
    laneEnd_[std::size_t(n.lane)] = row;
    laneTip_[std::size_t(n.lane)] = e;
    p.children.push_back(e);
  }
  nodes_.push_back(std::move(n));
  // Fenwick append: node i covers (i - lowbit(i), i]; its value is 1 plus the rows it
  // covers before i, read from the tree as it is.
  const std::size_t i = nodes_.size();
  const std::size_t low = i & (~i + 1);
  fenwick_.push_back(1 + int(prefix(i - 1) - prefix(i - low)));
  ++visibleCount_;
}

int HistoryLayout::addLane(std::size_t end) {
  lanes_.emplace_back();
  laneEnd_.push_back(end);
  laneTip_.push_back(kNone);
  return int(lanes_.size() - 1);
}

bool HistoryLayout::freeBelow(std::size_t l, std::size_t row) const {
  // Segments are in row order and do not overlap: only those around `row` can cover it.
  const auto& segs = lanes_[l];
  auto it = std::lower_bound(segs.begin(), segs.end(), row, [](const LaneSegment& g, std::size_t r) { return g.toRow < r; });
  for (; it != segs.end() && it->fromRow <= row; ++it) {
    if (it->kind == SegmentKind::Whole && it->toRow > row) return false;  // a line passes (or leaves) here
    if (it->kind == SegmentKind::JumpOut) return false;                    // another arrow end under this row
  }
  return true;
}

int HistoryLayout::laneForJumpIn(std::size_t row) const {
  int any = -1;
  for (std::size_t l = 0; l < lanes_.size(); ++l) {
    if (laneEnd_[l] + 1 >= row) continue;  // something right above: the arrow end would touch it
    const EventId tip = laneTip_[l];
    if (tip == kNone || !nodes_[tip].children.empty()) return int(l);  // nothing to extend there
    if (any < 0) any = int(l);
  }
  return any;
}

std::size_t HistoryLayout::prefix(std::size_t row) const {
  std::size_t sum = 0;
  for (std::size_t i = std::min(row, fenwick_.size()); i > 0; i -= i & (~i + 1)) sum += std::size_t(fenwick_[i - 1]);
  return sum;
}

void HistoryLayout::setVisible(EventId e, bool visible) {
  const int delta = visible ? 1 : -1;
  for (std::size_t i = std::size_t(e) + 1; i <= fenwick_.size(); i += i & (~i + 1)) fenwick_[i - 1] += delta;
  visibleCount_ += visible ? 1 : std::size_t(-1);
}

EventId HistoryLayout::eventAtDisplayRow(std::size_t row) const {
  if (row >= visibleCount_) return kNone;
  // Smallest index whose prefix count exceeds `row` (binary lifting over the tree).
  std::size_t pos = 0, remaining = row + 1, step = 1;
  while (step * 2 <= fenwick_.size()) step *= 2;
  for (; step > 0; step /= 2) {
    if (pos + step <= fenwick_.size() && std::size_t(fenwick_[pos + step - 1]) < remaining) {
      pos += step;
      remaining -= std::size_t(fenwick_[pos - 1]);
    }
  }
  return EventId(pos);  // 1-based pos + 1 → 0-based pos
}

std::pair<std::size_t, std::size_t> HistoryLayout::segmentsCrossing(int lane, std::size_t firstRow,
                                                                    std::size_t lastRow) const {
  const auto& segs = lanes_.at(std::size_t(lane));
  // Within a lane both ends grow with the index (a segment starts where the last ended or later).
  auto b = std::lower_bound(segs.begin(), segs.end(), firstRow,
                            [](const LaneSegment& s, std::size_t r) { return s.toRow < r; });
  auto e = std::upper_bound(b, segs.end(), lastRow, [](std::size_t r, const LaneSegment& s) { return r < s.fromRow; });
  return {std::size_t(b - segs.begin()), std::size_t(e - segs.begin())};
}

void HistoryLayout::moveHead(EventId to) {
  // Only the route between the two heads changes status: climb the deeper side first.
  EventId a = head_, b = to;
  auto depth = [&](EventId e) { return e == kNone ? std::size_t(0) : nodes_[e].depth + 1; };
  while (depth(a) > depth(b)) {
    nodes_[a].status = NodeStatus::OtherBranch;
    a = nodes_[a].parent;
  }
  while (depth(b) > depth(a)) {
    nodes_[b].status = NodeStatus::Applied;
    b = nodes_[b].parent;
  }
  while (a != b) {
    nodes_[a].status = NodeStatus::OtherBranch;
    nodes_[b].status = NodeStatus::Applied;
    a = nodes_[a].parent;
    b = nodes_[b].parent;
  }
  head_ = to;
  headPath_ = depth(to);
  if (to == kNone) return;
  if (nodes_[to].hiddenBy != kNone) expandRun(nodes_[to].hiddenBy);
}

std::size_t HistoryLayout::collapseRun(EventId start, const std::vector<EventId>& keep) {
  if (start >= nodes_.size() || nodes_[start].hiddenCount > 0 || nodes_[start].hiddenBy != kNone) return 0;
  if (nodes_[start].children.size() != 1) return 0;
  std::vector<EventId> run;
  for (EventId x = nodes_[start].children[0];; x = nodes_[x].children[0]) {
    const HistoryNode& n = nodes_[x];
    if (n.children.size() != 1 || x == head_ || n.hiddenCount > 0 || n.hiddenBy != kNone ||
        std::find(keep.begin(), keep.end(), x) != keep.end())
      break;
    run.push_back(x);
  }
  for (EventId x : run) {
    nodes_[x].hiddenBy = start;
    setVisible(x, false);
  }
  nodes_[start].hiddenCount = run.size();
  return run.size();
}

void HistoryLayout::expandRun(EventId start) {
  if (start >= nodes_.size() || nodes_[start].hiddenCount == 0) return;
  for (EventId x = nodes_[start].children.front(); nodes_[x].hiddenBy == start; x = nodes_[x].children.front()) {
    nodes_[x].hiddenBy = kNone;
    setVisible(x, true);
  }
  nodes_[start].hiddenCount = 0;
}

std::size_t HistoryLayout::collapseLongRuns(std::size_t minLength, const std::vector<EventId>& keep) {
  std::size_t hidden = 0;
  for (EventId e = 0; e < nodes_.size(); ++e) {
    const HistoryNode& n = nodes_[e];
    if (n.hiddenBy != kNone || n.hiddenCount > 0 || n.children.size() != 1) continue;
    // Only from the start of a run: the parent must not itself be a run member.
    if (n.parent != kNone && nodes_[n.parent].children.size() == 1 && nodes_[n.parent].hiddenBy == kNone &&
        nodes_[n.parent].hiddenCount == 0 && n.parent != head_)
      continue;
    const std::size_t count = collapseRun(e, keep);
    if (count > 0 && count < minLength) expandRun(e);
    else hidden += count;
  }
  return hidden;
}

EventId HistoryLayout::redoLeaf(const History& history, EventId e) {
  for (EventId next = history.redoTarget(e); next != kNone; next = history.redoTarget(e)) e = next;
  return e;
}

void HistoryLayout::rememberQuality(EventId e, std::size_t hanging, double minSj) {
  if (e >= nodes_.size()) return;
  nodes_[e].hangingVertices = hanging;
  nodes_[e].minScaledJacobian = minSj;
}

}  // namespace hexforge::gui
