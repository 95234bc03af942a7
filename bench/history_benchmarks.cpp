// The history panel's layout model (Qt-free) in a project of 10,000 events: catching
// up with one more event (what the panel does on each change notification), and with
// an undo; for scale, laying the whole tree out from scratch (what opening costs).
// The widget's repaint needs a display: tests/gui/history_panel_test.cpp prints it.

#include "harness.hpp"
#include "hexforge/gui/history_layout.hpp"
#include "hexforge/kernel/document.hpp"
#include "test_operators.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::kernel;

const test::MoveVerticesOperator kMove;

EventId move(Document& doc) {
  return doc.apply(kMove, {{"dx", 1e-4}, {"dy", 0.0}, {"dz", 0.0}}, Selection{{}, {}, {}, {6}}, {.timeMs = 0}).event;
}

Register historyUpdate("gui.history_update", [](const Context& ctx) {
  const int events = ctx.quick ? 500 : 10000;
  Document doc = Document::withUnitCube();
  for (int i = 0; i < events; ++i) {
    // Some branches, as a real session has: every 50th edit starts one 3 events back.
    if (i % 50 == 49) doc.checkout(EventId(doc.history().size() - 4));
    move(doc);
  }
  gui::HistoryLayout layout;
  layout.sync(doc.history());
  const int runs = ctx.quick ? 5 : 201;
  Result append{"gui.history_update", doc.history().size(), "ms", {}};
  Result undo{"gui.history_update_undo", doc.history().size(), "ms", {}};
  for (int i = 0; i < runs; ++i) {
    move(doc);
    append.samples.push_back(timeRuns(1, nullptr, [&] { layout.sync(doc.history()); }).front());
    doc.undo();
    undo.samples.push_back(timeRuns(1, nullptr, [&] { layout.sync(doc.history()); }).front());
  }
  Result build{"gui.history_layout_build", doc.history().size(), "ms", {}};
  build.samples = timeRuns(ctx.quick ? 2 : 11, nullptr, [&] {
    gui::HistoryLayout fresh;
    fresh.sync(doc.history());
  });
  return std::vector<Result>{append, undo, build};
});

}  // namespace
}  // namespace hexforge::bench
