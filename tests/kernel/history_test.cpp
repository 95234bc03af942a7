// History::setHead updates only the path below the common ancestor with the old head.
// The redo memory must still equal the plain rule: visiting a state makes every one of
// its ancestors redo towards it (checked against that rule written out naively).

#include <gtest/gtest.h>

#include <random>

#include "hexforge/kernel/history.hpp"

using namespace hexforge::kernel;

TEST(History, RedoMemoryFollowsTheMostRecentVisit) {
  std::mt19937 rng(7);
  History h;
  std::vector<EventId> parentOf, memory, newestChild;
  auto walk = [&](EventId e) {
    for (EventId x = e; parentOf[x] != kNone; x = parentOf[x]) memory[parentOf[x]] = x;
  };
  auto addEvent = [&](EventId parent) {
    Event e;
    e.id = EventId(h.size());
    e.parent = parent;
    parentOf.push_back(parent);
    memory.push_back(kNone);
    newestChild.push_back(kNone);
    if (parent != kNone) newestChild[parent] = e.id;
    return h.append(std::move(e));
  };
  auto visit = [&](EventId e) {
    h.setHead(e);
    walk(e);
  };
  visit(addEvent(kNone));
  for (int step = 0; step < 4000; ++step) {
    const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
    if (kind <= 1) visit(addEvent(h.head()));                                 // an edit
    else if (kind == 2 && parentOf[h.head()] != kNone) visit(parentOf[h.head()]);  // an undo
    else if (kind == 3) visit(EventId(std::uniform_int_distribution<std::size_t>(0, h.size() - 1)(rng)));  // checkout
    else {
      const EventId v = EventId(std::uniform_int_distribution<std::size_t>(0, h.size() - 1)(rng));
      h.rememberVisit(v);  // as reopening a project does
      walk(v);
    }
    if (step % 40 != 0) continue;
    for (EventId e = 0; e < h.size(); ++e) {
      const EventId expected = memory[e] != kNone ? memory[e] : newestChild[e];
      ASSERT_EQ(h.redoTarget(e), expected) << "event " << e << " after step " << step;
    }
  }
  EXPECT_GT(h.leaves().size(), 100u);
}
