#include "hexforge/kernel/history.hpp"

#include <algorithm>
#include <string>

#include "hexforge/kernel/errors.hpp"

namespace hexforge::kernel {

EventId History::redoTarget(EventId e) const {
  const auto& kids = children_.at(e);
  if (kids.empty()) return kNone;
  return lastVisitedChild_[e] != kNone ? lastVisitedChild_[e] : kids.back();
}

std::vector<EventId> History::leaves() const {
  std::vector<EventId> out;
  for (EventId e = 0; e < events_.size(); ++e)
    if (children_[e].empty()) out.push_back(e);
  return out;
}

std::vector<EventId> History::pathFromRoot(EventId e) const {
  std::vector<EventId> path;
  for (EventId x = e; x != kNone; x = events_.at(x).parent) path.push_back(x);
  std::reverse(path.begin(), path.end());
  return path;
}

bool History::isAncestor(EventId ancestor, EventId e) const {
  if (depth_.at(ancestor) > depth_.at(e)) return false;
  while (depth_[e] > depth_[ancestor]) e = events_[e].parent;
  return e == ancestor;
}

Route History::routeTo(EventId target) const {
  if (!contains(target)) throw KernelError("no event " + std::to_string(target) + " in this history");
  Route route;
  EventId a = head_, b = target;
  std::vector<EventId> down;
  // Climb the deeper side first, then both together: the meeting point is the common
  // ancestor, and the cost is the length of the path.
  while (depth_[a] > depth_[b]) route.revert.push_back(a), a = events_[a].parent;
  while (depth_[b] > depth_[a]) down.push_back(b), b = events_[b].parent;
  while (a != b) {
    route.revert.push_back(a), a = events_[a].parent;
    down.push_back(b), b = events_[b].parent;
  }
  route.apply.assign(down.rbegin(), down.rend());
  return route;
}

EventId History::append(Event event) {
  const EventId id = EventId(events_.size());
  if (event.id != id) throw KernelError("event id " + std::to_string(event.id) + " out of order (expected " +
                                        std::to_string(id) + ")");
  if (id == 0 ? event.parent != kNone : event.parent >= id)
    throw KernelError("event " + std::to_string(id) + " has an invalid parent " + std::to_string(event.parent));
  const EventId parent = event.parent;
  events_.push_back(std::move(event));
  children_.emplace_back();
  lastVisitedChild_.push_back(kNone);
  depth_.push_back(parent == kNone ? 0 : depth_[parent] + 1);
  if (parent != kNone) children_[parent].push_back(id);
  return id;
}

void History::popNewest() {
  const EventId id = EventId(events_.size() - 1);
  if (id == head_ || !children_[id].empty()) throw KernelError("cannot drop event " + std::to_string(id));
  const EventId parent = events_[id].parent;
  if (parent != kNone) {
    children_[parent].pop_back();
    if (lastVisitedChild_[parent] == id) lastVisitedChild_[parent] = kNone;
  }
  events_.pop_back();
  children_.pop_back();
  lastVisitedChild_.pop_back();
  depth_.pop_back();
}

void History::setHead(EventId e) {
  if (!contains(e)) throw KernelError("no event " + std::to_string(e) + " in this history");
  if (head_ == kNone || !headPathRemembered_) {
    rememberVisit(e);
  } else {
    // Every ancestor of the old head already remembers the way to it, so only the part
    // of e's path below the common ancestor changes: the cost is that path (one step for
    // an apply or an undo), not the depth of the history.
    EventId a = head_, b = e;
    while (depth_[a] > depth_[b]) a = events_[a].parent;
    while (depth_[b] > depth_[a]) b = events_[b].parent;
    while (a != b) a = events_[a].parent, b = events_[b].parent;
    for (EventId x = e; x != a; x = events_[x].parent) lastVisitedChild_[events_[x].parent] = x;
  }
  head_ = e;
  headPathRemembered_ = true;
}

void History::rememberVisit(EventId child) {
  // May point ancestors of head elsewhere: the next setHead walks its whole path.
  headPathRemembered_ = false;
  // Every ancestor now redoes towards this state. No early exit: an ancestor further up
  // may point to another branch even where the nearer ones already point here.
  for (EventId x = child; events_.at(x).parent != kNone; x = events_[x].parent)
    lastVisitedChild_[events_[x].parent] = x;
}

}  // namespace hexforge::kernel
