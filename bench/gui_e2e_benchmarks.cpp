// End-to-end timings inside the real window (issue 11): a key event → the operator (or
// head move) → Scene, BVH, panels and history → the next frame finished (glFinish after
// paintGL), split by stage. Run under a display: `xvfb-run -a -s "-screen 0 1600x1200x24"
// build/bin/hexforge-gui-bench`. Each case prints `<name>` (key to finished frame) and
// `<name>.<stage>` lines: operator (incl. the project's SQLite commit), scene, bvh,
// notify (every slot of the change notification: hover re-pick, history panel, status
// and statistics docks), paint (paintGL + glFinish), compose (the window composing the
// viewport with the docks and swapping, until QOpenGLWidget::frameSwapped). Between
// them: the event loop's own passes (the key's delivery, the update request).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

#include <QApplication>
#include <QTimer>
#include <QTest>

#include "harness.hpp"
#include "hexforge/gui/main_window.hpp"
#include "hexforge/gui/operator_runner.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/gui/viewport.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/storage/mesh_files.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::gui;
using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// Runs the event loop until `done`, blocking between events (QTest::qWaitFor sleeps 10 ms
// between its checks, which would be measured).
template <class Done>
void runUntil(Done&& done, const char* what) {
  const auto deadline = Clock::now() + std::chrono::minutes(10);
  while (!done()) {
    if (Clock::now() > deadline) throw std::runtime_error(std::string("timed out waiting for ") + what);
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
  }
}

// A window on an imported n³ grid (the import itself runs on the worker).
struct Window {
  std::unique_ptr<Session> session;
  std::unique_ptr<MainWindow> window;
  std::filesystem::path meshFile;
  std::size_t swaps = 0;
  Clock::time_point lastSwap, busyEnded;

  explicit Window(int n) {
    meshFile = std::filesystem::temp_directory_path() /
               ("hexforge-gui-bench-" + std::to_string(n) + "-" + std::to_string(::getpid()) + ".mesh");
    storage::saveMesh(meshFile, kernel::Mesh::fromSoup(kernel::makeGrid(n, n, n)), {.overwrite = true});
    session = std::make_unique<Session>();
    // Refusals and errors say why a case failed.
    QObject::connect(session.get(), &Session::message, [](const QString& text, bool error) {
      if (error) std::fprintf(stderr, "hexforge-gui-bench: refused: %s\n", text.toUtf8().constData());
    });
    QObject::connect(session.get(), &Session::busyChanged, [this](bool busy) {
      if (!busy) busyEnded = Clock::now();
    });
    if (std::getenv("HEXFORGE_E2E_IMPORT_ON_WORKER")) session->setFileWorkThreshold(1);
    window = std::make_unique<MainWindow>(*session);
    window->resize(1280, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) throw std::runtime_error("the window was never exposed");
    window->activateWindow();
    viewport()->setFocus();
    if (!QTest::qWaitForWindowActive(window.get())) throw std::runtime_error("the window never became active");
    viewport()->setFinishFrames(true);
    // The frame is on screen when the window composed the viewport's image with the
    // docks and swapped (QOpenGLWidget::frameSwapped), not when paintGL returns.
    QObject::connect(viewport(), &QOpenGLWidget::frameSwapped, [this] {
      ++swaps;
      lastSwap = Clock::now();
    });
    session->importMesh(meshFile);
    runUntil([&] { return !session->busy(); }, "the import");
    // The import's progress dialog (modal) had the focus; the window takes it back.
    if (!QTest::qWaitForWindowActive(window.get())) throw std::runtime_error("the window is not active again");
    viewport()->setStandardView("iso");
    waitForFrame(Clock::now());
  }
  ~Window() {
    window.reset();
    session.reset();
    std::error_code ignored;
    std::filesystem::remove(meshFile, ignored);
  }
  Viewport* viewport() const { return window->viewport(); }
  QPoint centre() const { return QPoint(viewport()->width() / 2, viewport()->height() / 2); }
  void hoverCentre() {
    QTest::mouseMove(viewport(), centre() + QPoint(5, 3));
    QTest::mouseMove(viewport(), centre());
    QCoreApplication::processEvents();
    if (!session->hover()) throw std::runtime_error("nothing under the cursor at the centre of the view");
  }
  // Processes events until a frame started after `since` and after the worker's end (a
  // frame painted while the worker runs shows the old state) is on screen; returns when.
  Clock::time_point waitForFrame(Clock::time_point since) {
    viewport()->update();
    runUntil(
        [&] {
          if (session->busy()) return false;
          const auto start = viewport()->lastFrameStart();
          if (start < since || start < busyEnded) {
            viewport()->update();  // (a no-op when one is already requested)
            return false;
          }
          return lastSwap > start;
        },
        "a frame");
    return lastSwap;
  }
  // Until the background reader (idle checkpoint) and deferred changes are done: the
  // next key then acts at once (what a user pausing between keys sees).
  void settle() {
    runUntil([&] { return session->reader().idle() && session->deferredCount() == 0 && !session->busy(); },
             "the session to be idle");
  }
};

struct StageResults {
  std::string name;
  std::size_t size;
  Result total, op, scene, bvh, notify, paint, compose;
  StageResults(std::string n, std::size_t hexes)
      : name(std::move(n)), size(hexes), total{name, hexes, "ms", {}}, op{name + ".operator", hexes, "ms", {}},
        scene{name + ".scene", hexes, "ms", {}}, bvh{name + ".bvh", hexes, "ms", {}},
        notify{name + ".notify", hexes, "ms", {}}, paint{name + ".paint", hexes, "ms", {}},
        compose{name + ".compose", hexes, "ms", {}} {}
  void add(double totalMs, const Session::StageTimes& s, double paintMs, double composeMs) {
    total.samples.push_back(totalMs);
    op.samples.push_back(s.operatorMs);
    scene.samples.push_back(s.sceneMs);
    bvh.samples.push_back(s.bvhMs);
    notify.samples.push_back(s.notifyMs);
    paint.samples.push_back(paintMs);
    compose.samples.push_back(composeMs);
  }
  std::vector<Result> all() const { return {total, op, scene, bvh, notify, paint, compose}; }
};

// One timed step: the key (or action) at t0, until the next finished frame.
template <class Action>
void timeStep(Window& w, StageResults& out, Action&& action) {
  w.settle();
  const auto t0 = Clock::now();
  action();
  const auto tAction = Clock::now();
  const auto t1 = w.waitForFrame(t0);
  if (std::getenv("HEXFORGE_E2E_TRACE"))
    std::fprintf(stderr, "%s: action %.2f ms, paint starts %.2f ms, frame done %.2f ms\n", out.name.c_str(),
                 msBetween(t0, tAction), msBetween(t0, w.viewport()->lastFrameStart()), msBetween(t0, t1));
  const double paintMs = w.viewport()->lastFrameMs();
  const double composeMs = msBetween(w.viewport()->lastFrameStart(), t1) - paintMs;
  out.add(msBetween(t0, t1), w.session->lastStages(), paintMs, composeMs);
}

int gridEdge(const Context& ctx) { return ctx.quick ? 12 : 100; }

// H on the hovered hex of the 1M grid, then Ctrl+Z: each key until its frame is done.
Register localRefine("gui.e2e.local_refine", [](const Context& ctx) {
  Window w(gridEdge(ctx));
  const std::size_t hexes = w.session->document().mesh().liveHexCount();
  StageResults refine("gui.e2e.local_refine", hexes), undo("gui.e2e.undo", hexes), redo("gui.e2e.redo", hexes);
  const int runs = ctx.quick ? 2 : 9;
  w.hoverCentre();
  for (int i = 0; i < runs; ++i) {
    timeStep(w, refine, [&] { QTest::keyClick(w.viewport(), Qt::Key_H); });
    if (w.session->document().mesh().liveHexCount() != hexes + 26)
      throw std::runtime_error("H did not refine one hex: " + std::to_string(hexes) + " → " +
                               std::to_string(w.session->document().mesh().liveHexCount()) + " hexes, " +
                               (w.session->hover() ? "a face hovered" : "nothing hovered"));
    timeStep(w, undo, [&] { QTest::keyClick(w.viewport(), Qt::Key_Z, Qt::ControlModifier); });
    timeStep(w, redo, [&] { QTest::keyClick(w.viewport(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier); });
    timeStep(w, undo, [&] { QTest::keyClick(w.viewport(), Qt::Key_Z, Qt::ControlModifier); });
    if (w.session->document().mesh().liveHexCount() != hexes) throw std::runtime_error("undo did not restore the grid");
  }
  std::vector<Result> out = refine.all();
  for (auto* r : {&undo, &redo})
    for (auto& x : r->all()) out.push_back(x);
  return out;
});

// G on 100K selected vertices (a 47³ corner block of the 1M grid), then mouse moves: each
// move until the frame showing its preview is on screen (the preview's transaction, the
// scene following it, the paint). Esc at the end: nothing was recorded.
Register grabDrag("gui.e2e.grab_drag", [](const Context& ctx) {
  const int n = gridEdge(ctx), block = ctx.quick ? 6 : 47;
  Window w(n);
  const std::size_t hexes = w.session->document().mesh().liveHexCount();
  w.session->setSelection(kernel::Selection{.vertices = cornerBlockVertices(n, block)});
  Clock::time_point shown;
  QObject::connect(&w.session->runner(), &OperatorRunner::previewChanged, [&] { shown = Clock::now(); });
  w.hoverCentre();
  w.settle();
  QTest::keyClick(w.viewport(), Qt::Key_G);
  if (!w.viewport()->tool()) throw std::runtime_error("G started no tool");
  Result total{"gui.e2e.grab_drag", hexes, "ms", {}}, paint{"gui.e2e.grab_drag.paint", hexes, "ms", {}};
  const std::size_t events = w.session->document().history().size();
  for (int i = 0; i < (ctx.quick ? 3 : 21); ++i) {
    const auto t0 = Clock::now();
    QTest::mouseMove(w.viewport(), w.centre() + QPoint(8 + 4 * (i % 10), 2 * (i % 5)));
    runUntil([&] { return shown > t0; }, "the preview");
    const auto t1 = w.waitForFrame(shown);
    total.samples.push_back(msBetween(t0, t1));
    paint.samples.push_back(w.viewport()->lastFrameMs());
  }
  if (!w.session->document().previewing()) throw std::runtime_error("the drag shows no preview");
  QTest::keyClick(w.viewport(), Qt::Key_Escape);
  if (w.session->document().previewing() || w.session->document().history().size() != events)
    throw std::runtime_error("Esc did not cancel the drag");
  return std::vector<Result>{total, paint};
});

// Orbiting: one frame of the whole boundary after a camera move (no mesh change).
Register orbitFrame("gui.e2e.orbit_frame", [](const Context& ctx) {
  Window w(gridEdge(ctx));
  const std::size_t hexes = w.session->document().mesh().liveHexCount();
  Result paint{"gui.e2e.orbit_frame.paint", hexes, "ms", {}}, total{"gui.e2e.orbit_frame", hexes, "ms", {}};
  for (int i = 0; i < (ctx.quick ? 3 : 15); ++i) {
    w.viewport()->camera().orbit(6, 2);
    const auto t0 = Clock::now();
    const auto t1 = w.waitForFrame(t0);
    paint.samples.push_back(w.viewport()->lastFrameMs());
    total.samples.push_back(msBetween(t0, t1));
  }
  return std::vector<Result>{total, paint};
});

// Refine 3×3×3 of every hex of a 33³ grid (35,937 → 970,299 hexes: the issue's
// 36,477 → 984,879), from the panel's Apply with nothing selected; its undo and redo.
// On the worker; the window stays live; the time is until the frame of the result.
Register globalRefine("gui.e2e.global_refine", [](const Context& ctx) {
  Window w(ctx.quick ? 5 : 33);
  const std::size_t hexes = w.session->document().mesh().liveHexCount();
  const kernel::Operator* refine = w.session->registry().find("core.refine3");
  if (!refine) throw std::runtime_error("core.refine3 is not loaded (HEXFORGE_PLUGIN_PATH)");
  StageResults apply("gui.e2e.global_refine", hexes), undo("gui.e2e.global_undo", hexes),
      redo("gui.e2e.global_redo", hexes);
  // The window stays live meanwhile: the longest gap between two ticks of a 5 ms timer
  // on the GUI thread while the worker runs.
  Result stall{"gui.e2e.global_refine.max_event_gap", hexes, "ms", {}};
  QTimer ticker;
  ticker.setInterval(5);
  Clock::time_point lastTick = Clock::now();
  double maxGap = 0;
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    const auto now = Clock::now();
    if (w.session->busy()) maxGap = std::max(maxGap, msBetween(lastTick, now));
    lastTick = now;
  });
  ticker.start();
  w.session->setHover(std::nullopt);
  for (int i = 0; i < (ctx.quick ? 1 : 3); ++i) {
    w.session->clearSelection();
    w.session->setHover(std::nullopt);
    maxGap = 0;
    lastTick = Clock::now();
    timeStep(w, apply, [&] { w.session->apply(*refine, {}); });
    stall.samples.push_back(maxGap);
    if (w.session->document().mesh().liveHexCount() != hexes * 27) throw std::runtime_error("refine3 did not refine all");
    timeStep(w, undo, [&] { w.session->undo(); });
    timeStep(w, redo, [&] { w.session->redo(); });
    timeStep(w, undo, [&] { w.session->undo(); });
  }
  std::vector<Result> out = apply.all();
  out.push_back(stall);
  for (auto* r : {&undo, &redo})
    for (auto& x : r->all()) out.push_back(x);
  return out;
});

}  // namespace
}  // namespace hexforge::bench
