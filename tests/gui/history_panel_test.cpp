// The History panel in the real window, driven by keys and mouse clicks: branch, undo,
// edit (a new branch), click the old branch's leaf → the mesh is that state; bookmarks
// named through the panel's action survive closing and reopening the project; export
// of a state that is not head; the redo-branch action; the update cost of the widget
// after one event in a 10,000-event project.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QScrollBar>
#include <QElapsedTimer>
#include <QImage>
#include <QInputDialog>
#include <QMenu>
#include <QSignalBlocker>
#include <QTest>
#include <QTimer>
#include <QToolTip>
#include <QHelpEvent>

#include "hexforge/gui/history_panel.hpp"
#include "hexforge/gui/main_window.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/gui/viewport.hpp"
#include "test_operators.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

class HistoryPanelTest : public WindowFixture {
 protected:
  HistoryPanelTest() : WindowFixture(QSize(1200, 800)) {}
  HistoryPanel* panel() const { return window->historyPanel(); }
  void clickNode(EventId e) {
    const QRect r = panel()->nodeRect(e);
    ASSERT_FALSE(r.isEmpty()) << e;
    // Left of the label text: on the row, away from a run badge.
    QTest::mouseClick(panel()->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(r.left() + 40, r.center().y()));
    QCoreApplication::processEvents();
    settle();  // a checkout asked while the background reader runs is deferred until it ends
  }
  const Mesh& mesh() const { return session->document().mesh(); }
  EventId head() const { return session->document().head(); }
  static std::filesystem::path testDir() { return std::filesystem::path(std::getenv("HEXFORGE_UNNAMED_DIR")).parent_path(); }
  static std::string bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }

  // Three extrusions (1..3), undo twice (head 1), refine the hovered hex (4: a branch).
  Mesh buildTwoBranches() {
    for (int i = 0; i < 3; ++i) {
      viewport()->setStandardView("front");  // refits: the newest box is in the centre
      hoverCentre();
      key(Qt::Key_E);
    }
    EXPECT_EQ(mesh().liveHexCount(), 4u);
    EXPECT_EQ(head(), 3u);
    Mesh state3 = mesh();
    key(Qt::Key_Z, Qt::ControlModifier);
    key(Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(head(), 1u);
    hoverCentre();
    key(Qt::Key_H);
    EXPECT_EQ(head(), 4u);
    EXPECT_EQ(session->document().history().event(4).parent, 1u);
    EXPECT_EQ(mesh().liveHexCount(), 28u);
    return state3;
  }

};

TEST_F(HistoryPanelTest, ClickingTheOldBranchLeafChecksOutThatState) {
  const Mesh state3 = buildTwoBranches();
  const HistoryLayout& layout = panel()->layout();
  ASSERT_EQ(layout.size(), 5u);
  // Both branches drawn; the new one in its own lane; the old one no longer on the path.
  EXPECT_EQ(layout.node(3).lane, 0);
  EXPECT_EQ(layout.node(4).lane, 1);
  EXPECT_EQ(layout.node(4).status, NodeStatus::Applied);
  EXPECT_EQ(layout.node(2).status, NodeStatus::OtherBranch);
  EXPECT_EQ(layout.node(3).status, NodeStatus::OtherBranch);
  EXPECT_NE(mesh(), state3);

  clickNode(3);
  EXPECT_EQ(head(), 3u);
  EXPECT_TRUE(mesh() == state3);
  EXPECT_EQ(mesh().liveHexCount(), 4u);
  EXPECT_EQ(layout.node(3).status, NodeStatus::Applied);
  EXPECT_EQ(layout.node(4).status, NodeStatus::OtherBranch);
  // The scene followed: the status bar counts the checked-out state.
  window->refreshSummary();
  EXPECT_TRUE(window->statusText().startsWith("4 hexes")) << window->statusText().toStdString();

  // Hover text: hexes from the deltas for any node; quality only where it was head.
  EXPECT_TRUE(panel()->toolTipFor(4).contains("hexes: 28")) << panel()->toolTipFor(4).toStdString();
  EXPECT_TRUE(panel()->toolTipFor(3).contains("hanging vertices: 0"));
  EXPECT_TRUE(panel()->toolTipFor(3).contains("min scaled Jacobian: 1.000"));

  // A real tooltip event over node 4's row shows its counts.
  const QRect r4 = panel()->nodeRect(4);
  QHelpEvent help(QEvent::ToolTip, r4.center(), panel()->viewport()->mapToGlobal(r4.center()));
  QApplication::sendEvent(panel()->viewport(), &help);
  EXPECT_TRUE(QToolTip::isVisible());
  EXPECT_TRUE(QToolTip::text().contains("hexes: 28")) << QToolTip::text().toStdString();
  QToolTip::hideText();

  // Back to the new branch by its leaf, too.
  clickNode(4);
  EXPECT_EQ(head(), 4u);
  EXPECT_EQ(mesh().liveHexCount(), 28u);

  // Screenshots of the panel, light and dark: the applied path green, the other branch
  // grey, and after an undo the redo chain red.
  key(Qt::Key_Z, Qt::ControlModifier);  // head 1; 4 is what redo re-applies
  QCoreApplication::processEvents();
  auto count = [](const QImage& img, auto pred) {
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) n += pred(img.pixelColor(x, y));
    return n;
  };
  auto greenish = [](const QColor& c) { return c.green() > c.red() + 60 && c.green() > c.blue() + 40; };
  auto reddish = [](const QColor& c) { return c.red() > c.green() + 80 && c.red() > c.blue() + 60; };
  for (bool dark : {false, true}) {
    window->setDarkTheme(dark);
    QCoreApplication::processEvents();
    const QImage shot = panel()->grab().toImage();
    shot.save(dark ? "history_panel_dark.png" : "history_panel.png");
    EXPECT_GT(count(shot, greenish), 20) << dark;
    EXPECT_GT(count(shot, reddish), 20) << dark;
  }
  window->setDarkTheme(false);
  window->grab().save("history_window.png");
}

TEST_F(HistoryPanelTest, RedoAlongBranchAndExportOfAStateThatIsNotHead) {
  buildTwoBranches();
  clickNode(3);
  clickNode(0);
  EXPECT_EQ(head(), 0u);
  // Redo from 1 follows the last visited child of 1 (towards 3), down to its leaf.
  QMenu* menu = panel()->contextMenuFor(1);
  QAction* redo = menu->findChild<QAction*>("history:redo-branch");
  ASSERT_NE(redo, nullptr);
  redo->trigger();
  settle();
  EXPECT_EQ(head(), 3u);
  delete menu;

  // Export state 4 while head is 3: the bytes equal an export after checking it out.
  const auto dir = testDir();
  panel()->exportState(4, dir / "state4-panel.mesh");
  EXPECT_EQ(head(), 3u);  // not moved
  EXPECT_EQ(mesh().liveHexCount(), 4u);
  clickNode(4);
  ASSERT_EQ(head(), 4u);
  session->exportMesh(dir / "state4-head.mesh");
  const std::string a = bytes(dir / "state4-panel.mesh"), b = bytes(dir / "state4-head.mesh");
  EXPECT_GT(a.size(), 100u);
  EXPECT_EQ(a, b);
}

TEST_F(HistoryPanelTest, BookmarksNamedInThePanelSurviveReopen) {
  buildTwoBranches();
  // "Name this state…" through its dialog, as the user does.
  QMenu* menu = panel()->contextMenuFor(3);
  QAction* name = menu->findChild<QAction*>("history:name");
  ASSERT_NE(name, nullptr);
  bool filled = false;
  // Fills the dialog once it is up, however long it takes to appear (no fixed delay).
  QTimer poll;
  poll.setInterval(5);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget())) {
      poll.stop();
      dialog->setTextValue("three boxes");
      dialog->accept();
      filled = true;
    }
  });
  poll.start();
  name->trigger();
  delete menu;
  ASSERT_TRUE(filled);
  EXPECT_EQ(panel()->stateName(3).toStdString(), "three boxes");

  const auto path = testDir() / "bookmarks.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  session->saveProjectAs(path);  // reopens the copy: the name came along
  EXPECT_EQ(panel()->stateName(3).toStdString(), "three boxes");
  stop();
  start();  // a new window and session: nothing cached
  EXPECT_TRUE(panel()->stateName(3).isEmpty());
  window->openFile(QString::fromStdString(path.string()));
  ASSERT_EQ(head(), 4u);
  EXPECT_EQ(panel()->stateName(3).toStdString(), "three boxes");
  EXPECT_TRUE(panel()->toolTipFor(3).contains("three boxes"));
  // Removing the name sticks too.
  panel()->nameState(3, "");
  stop();
  start();
  window->openFile(QString::fromStdString(path.string()));
  EXPECT_TRUE(panel()->stateName(3).isEmpty());
}

TEST_F(HistoryPanelTest, LongRunsCollapseToABadgeThatAClickExpands) {
  const auto path = testDir() / "runs.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  {
    // 120 moves with a branch every 30 (from 5 events back), so there are runs and lanes.
    const test::MoveVerticesOperator move;
    Document doc = Document::withUnitCube();
    for (int i = 0; i < 120; ++i) {
      if (i % 30 == 29) doc.checkout(EventId(doc.history().size() - 6));
      doc.apply(move, {{"dx", 1e-3}, {"dy", 0.0}, {"dz", 0.0}}, Selection{{}, {}, {}, {6}});
    }
    storage::Project::create(path, doc);
  }
  window->openFile(QString::fromStdString(path.string()));
  ASSERT_EQ(panel()->layout().size(), 121u);
  EXPECT_GE(panel()->layout().laneCount(), 2);
  QMenu* menu = panel()->contextMenuFor(0);
  menu->findChild<QAction*>("history:collapse-all")->trigger();
  delete menu;
  const std::size_t shown = panel()->layout().visibleRowCount();
  EXPECT_LT(shown, 30u);
  EXPECT_TRUE(panel()->layout().isVisible(head()));
  panel()->grab().save("history_panel_collapsed.png");
  // The root's run: its badge sits right of the label; a click there expands, not checks out.
  ASSERT_GT(panel()->layout().node(0).hiddenCount, 0u);
  const EventId before = head();
  ASSERT_FALSE(panel()->nodeRect(0).isEmpty());  // scrolled into view
  const QRect badge = panel()->badgeRectOf(0);
  ASSERT_FALSE(badge.isEmpty());
  QTest::mouseClick(panel()->viewport(), Qt::LeftButton, Qt::NoModifier, badge.center());
  QCoreApplication::processEvents();
  const bool expanded = panel()->layout().node(0).hiddenCount == 0;
  EXPECT_TRUE(expanded);
  EXPECT_EQ(head(), before);
  EXPECT_GT(panel()->layout().visibleRowCount(), shown);
}

// Not a pass/fail timing (the machine is shared): prints the widget's cost of catching
// up with one event (layout sync + repaint of the visible rows) in a 10,000-event
// project, as a JSON line like hexforge-bench's; asserts only that it happened.
TEST_F(HistoryPanelTest, TooltipNamesTheEventOnce) {
  buildTwoBranches();
  const QString tip = panel()->toolTipFor(4);
  EXPECT_EQ(tip.count("#4"), 1) << tip.toStdString();
  EXPECT_TRUE(tip.startsWith("<b>#4 ")) << tip.toStdString();
}

TEST_F(HistoryPanelTest, LabelsAreElidedToTheRoomOfANarrowDock) {
  buildTwoBranches();
  auto* dock = window->findChild<QDockWidget*>("dock:history");
  ASSERT_NE(dock, nullptr);
  window->resizeDocks({dock}, {190}, Qt::Horizontal);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->viewport()->width() < 200; }, 5000));
  QFont bold = panel()->font();
  bold.setBold(true);
  for (EventId e = 0; e < panel()->layout().size(); ++e) {
    const auto [label, meta] = panel()->shownTexts(e);
    const QFontMetrics lm(panel()->layout().node(e).status == NodeStatus::Applied ? bold : panel()->font());
    const int right = 8 + panel()->layout().laneCount() * 14 + 6 + lm.horizontalAdvance(label) +
                      panel()->fontMetrics().horizontalAdvance(meta);
    EXPECT_LE(right, panel()->viewport()->width()) << e << " " << label.toStdString() << meta.toStdString();
  }
  // The long refine label does not fit whole: elided, never cut mid-glyph at the border.
  EXPECT_TRUE(panel()->shownTexts(4).first.endsWith(QChar(0x2026)) || panel()->shownTexts(4).second.isEmpty())
      << panel()->shownTexts(4).first.toStdString();
  // Wide again: the whole text.
  window->resizeDocks({dock}, {600}, Qt::Horizontal);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->viewport()->width() > 500; }, 5000));
  EXPECT_FALSE(panel()->shownTexts(4).first.contains(QChar(0x2026)));
  EXPECT_TRUE(panel()->shownTexts(4).second.contains("core.refine3"));
}

TEST_F(HistoryPanelTest, HeadRowIsInViewAfterOpeningAndWhenThePanelShrinks) {
  const auto path = testDir() / "sixty.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  {
    const test::MoveVerticesOperator move;
    Document doc = Document::withUnitCube();
    for (int i = 0; i < 80; ++i) doc.apply(move, {{"dx", 1e-3}, {"dy", 0.0}, {"dz", 0.0}}, Selection{{}, {}, {}, {6}});
    storage::Project::create(path, doc);
  }
  window->openFile(QString::fromStdString(path.string()));
  ASSERT_EQ(panel()->layout().head(), 80u);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->isRowInView(80); }, 5000));
  // The window (and the dock with it) gets smaller, as it does when the layout settles
  // after opening: head stays in view.
  window->resize(1200, 420);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->viewport()->height() < 200; }, 5000));
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->isRowInView(80); }, 5000));
  // Once the user scrolls away, the panel leaves the scrolling to them.
  panel()->verticalScrollBar()->setValue(0);
  window->resize(1200, 380);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->viewport()->height() < 170; }, 5000));
  EXPECT_EQ(panel()->verticalScrollBar()->value(), 0);
  EXPECT_FALSE(panel()->isRowInView(80));
}

TEST_F(HistoryPanelTest, BranchesFromOldStatesAreDrawnBrokenAndShareLanes) {
  const auto path = testDir() / "old-branches.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  {
    const test::MoveVerticesOperator move;
    const Parameters p{{"dx", 1e-3}, {"dy", 0.0}, {"dz", 0.0}};
    Document doc = Document::withUnitCube();
    for (int i = 0; i < 12; ++i) doc.apply(move, p, Selection{{}, {}, {}, {6}});
    for (EventId old : {3u, 5u, 2u, 7u}) {  // four branches from old states, one edit each
      doc.checkout(old);
      doc.apply(move, p, Selection{{}, {}, {}, {6}});
    }
    storage::Project::create(path, doc);
  }
  window->openFile(QString::fromStdString(path.string()));
  const HistoryLayout& layout = panel()->layout();
  ASSERT_EQ(layout.size(), 17u);
  // Whole lines would need a lane per branch (5); broken ones share.
  EXPECT_LE(layout.laneCount(), 3);
  for (EventId e = 13; e <= 16; ++e) {
    ASSERT_GE(layout.node(e).jumpLane, 0) << e;
    EXPECT_TRUE(panel()->shownTexts(e).first.startsWith(QString("↳#%1 #%2").arg(layout.node(e).parent).arg(e)))
        << panel()->shownTexts(e).first.toStdString();
  }
  EXPECT_TRUE(panel()->toolTipFor(16).contains("parent: #7"));
  // The picture, for people to look at: arrows under the old states and into the new rows.
  QCoreApplication::processEvents();
  panel()->grab().save("history_broken_lines.png");
}

TEST_F(HistoryPanelTest, WidgetUpdateAfterOneEventInA10000EventProject) {
  const auto path = testDir() / "ten-thousand.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  {
    const test::MoveVerticesOperator move;
    Document doc = Document::withUnitCube();
    for (int i = 0; i < 10000; ++i) doc.apply(move, {{"dx", 1e-4}, {"dy", 0.0}, {"dz", 0.0}}, Selection{{}, {}, {}, {6}});
    storage::Project::create(path, doc);
  }
  window->openFile(QString::fromStdString(path.string()));
  settle();  // the idle-time checkpoint of the opened project: the edits below act at once
  ASSERT_EQ(panel()->layout().size(), 10001u);
  // Never head in this session: its quality is unknown, its hex count is not.
  EXPECT_TRUE(panel()->toolTipFor(5000).contains("not measured"));
  EXPECT_TRUE(panel()->toolTipFor(5000).contains("hexes: 1"));
  std::vector<double> ms;
  QImage canvas(panel()->viewport()->size(), QImage::Format_ARGB32_Premultiplied);
  for (int i = 0; i < 21; ++i) {
    {
      // Quiet: neither the panel nor the window sees this change until refresh() below
      // (the Scene still follows: it is updated inside the document notification).
      const QSignalBlocker quiet(session.get());
      if (i > 0) session->undo();
      session->setSelection(Selection{{}, {FaceRef{0, 2}}, {}, {}});
      ASSERT_TRUE(session->applyById("core.extrude"));
    }
    QElapsedTimer t;
    t.start();
    panel()->refresh();                       // layout sync, scroll bars, head into view
    panel()->viewport()->render(&canvas);     // paints the rows in view
    ms.push_back(double(t.nsecsElapsed()) / 1e6);
  }
  EXPECT_EQ(panel()->layout().size(), 10001u + 21u);
  EXPECT_EQ(panel()->layout().head(), 10021u);
  std::sort(ms.begin(), ms.end());
  std::printf("{\"name\": \"gui.history_update_widget\", \"size\": 10001, \"unit\": \"ms\", \"median\": %.3f, \"min\": %.3f, \"max\": %.3f, \"runs\": 21}\n",
              ms[ms.size() / 2], ms.front(), ms.back());
}

}  // namespace
}  // namespace hexforge::gui
