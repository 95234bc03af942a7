#pragma once
// The event tree. Events are never discarded: undo moves head to the parent, an edit
// after an undo starts a new branch beside the old one. Event ids are dense, in creation
// order over the whole tree; event 0 is the root, whose delta creates the initial mesh.

#include <cstdint>
#include <string>
#include <vector>

#include "hexforge/kernel/dag.hpp"
#include "hexforge/kernel/delta.hpp"
#include "hexforge/kernel/parameters.hpp"

namespace hexforge::kernel {

struct Event {
  EventId id = kNone;
  EventId parent = kNone;      // kNone for the root
  std::string operatorId;      // "core.refine3"; "root" for event 0
  std::string label;           // "Refine 12 hexes 3×3×3"
  Parameters parameters;
  Selection selection;
  std::string plugin;          // "core@0.1.0" — who made the delta
  std::int64_t timeMs = 0;     // wall clock, metadata only (never part of the state)
  bool invertsElements = false;
  Delta delta;
};

// A route between two states: revert these events (head upwards), then apply those
// (downwards to the target). Its cost is the length of the path, never a rebuild.
struct Route {
  std::vector<EventId> revert;
  std::vector<EventId> apply;
};

class History {
 public:
  bool empty() const { return events_.empty(); }
  std::size_t size() const { return events_.size(); }
  EventId head() const { return head_; }
  const Event& event(EventId e) const { return events_.at(e); }
  bool contains(EventId e) const { return e < events_.size(); }

  const std::vector<EventId>& children(EventId e) const { return children_.at(e); }
  // The child redo goes to: the one last visited, else the newest.
  EventId redoTarget(EventId e) const;
  std::size_t depth(EventId e) const { return depth_.at(e); }
  std::vector<EventId> leaves() const;
  // Root → e, inclusive.
  std::vector<EventId> pathFromRoot(EventId e) const;
  Route routeTo(EventId target) const;
  bool isAncestor(EventId ancestor, EventId e) const;

  // Appends an event (its id must be size(), its parent an existing event or kNone for
  // the first). Does not move head.
  EventId append(Event event);
  // Removes the newest event again (a vetoed append). It must be a leaf and not head.
  void popNewest();
  // Moves head; remembers the visit so redo follows the branch the user came from.
  void setHead(EventId e);
  // Restores the remembered redo choice (used when reopening a project).
  void rememberVisit(EventId child);

 private:
  std::vector<Event> events_;
  std::vector<std::vector<EventId>> children_;
  std::vector<EventId> lastVisitedChild_;
  std::vector<std::size_t> depth_;
  EventId head_ = kNone;
  // True while every ancestor of head remembers the child towards head.
  bool headPathRemembered_ = false;
};

}  // namespace hexforge::kernel
