// What the window offers after a restart: the recent sessions (named and unnamed, with
// counts and thumbnails, opened by one click), and no empty unit-cube files left behind
// by sessions that did nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include <QDir>
#include <QListWidget>
#include <QStandardPaths>
#include <QSettings>
#include <QTest>

#include "hexforge/gui/recent_sessions.hpp"
#include "hexforge/gui/start_dialog.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/storage/project.hpp"
#include "test_operators.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

namespace fs = std::filesystem;
using namespace hexforge::kernel;

class StartViewTest : public WindowFixture {
 protected:
  StartViewTest() : WindowFixture(QSize(1000, 700)) {}
  static fs::path testDir() { return fs::path(std::getenv("HEXFORGE_UNNAMED_DIR")).parent_path(); }
  static void removeProject(const fs::path& p) {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  }
  // Every project file in the unnamed folder, and the recent list, emptied: each test
  // starts from nothing (they share one folder per test program run).
  void SetUp() override {
    std::error_code ignored;
    fs::remove_all(Session::unnamedFolder(), ignored);
    QSettings("hexforge", "hexforge").remove("recent");
    WindowFixture::SetUp();
  }
  std::size_t unnamedFiles() const {
    std::size_t n = 0;
    for (const auto& entry : fs::directory_iterator(Session::unnamedFolder()))
      n += entry.path().extension() == ".hexf";
    return n;
  }
  void extrudeCentre() {
    viewport()->setStandardView("front");
    hoverCentre();
    ASSERT_TRUE(session->hover());
    key(Qt::Key_E);
  }
};

TEST_F(StartViewTest, UntouchedUnnamedCubesLeaveNoFileBehind) {
  const fs::path first = session->project()->path();
  ASSERT_TRUE(fs::exists(first));
  EXPECT_TRUE(session->untouched());
  session->newUnitCube();  // nothing was done with the first cube
  EXPECT_FALSE(fs::exists(first));
  const fs::path edited = session->project()->path();
  extrudeCentre();
  ASSERT_EQ(session->document().mesh().liveHexCount(), 2u);
  EXPECT_FALSE(session->untouched());
  // Undone, it still is work (a redo away): kept.
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(session->untouched());
  session->newUnitCube();
  EXPECT_TRUE(fs::exists(edited));
  const fs::path last = session->project()->path();
  stop();  // closing the window and the session: the last, untouched cube goes too
  EXPECT_FALSE(fs::exists(last));
  EXPECT_FALSE(fs::exists(last.string() + "-wal"));
  EXPECT_TRUE(fs::exists(edited));
  start();
  EXPECT_EQ(unnamedFiles(), 2u);  // the edited one and this session's fresh cube
}

TEST_F(StartViewTest, RecentSessionsShowCountsAndThumbnailsAndOpenWithOneClick) {
  // A named project (saved as, so it is in File → Open recent), left for a new cube.
  extrudeCentre();
  const fs::path named = testDir() / "start-named.hexf";
  removeProject(named);
  session->saveProjectAs(named);
  window->openFile(QString::fromStdString(named.string()));  // puts it first in Open recent
  window->action("file:new")->trigger();  // leaving it records its head: 2 hexes
  // An unnamed session with two extrusions, ended by closing the window.
  extrudeCentre();
  extrudeCentre();
  ASSERT_EQ(session->document().mesh().liveHexCount(), 3u);
  const fs::path unnamed = session->project()->path();
  window->close();
  stop();
  // A session that crashed: no summary recorded, so the dialog reads it itself.
  const fs::path crashed = Session::unnamedFolder() / "unnamed-99-1.hexf";
  {
    const test::MoveVerticesOperator move;
    Document doc = Document::withUnitCube();
    for (int i = 0; i < 3; ++i) doc.apply(move, {{"dx", 0.1}, {"dy", 0.0}, {"dz", 0.0}}, Selection{{}, {}, {}, {6}});
    storage::Project::create(crashed, doc);
  }
  // Another window's fresh, untouched cube is not offered.
  {
    Document cube(makeGrid(1, 1, 1), "Unit cube");
    storage::Project::create(Session::unnamedFolder() / "unnamed-98-2.hexf", cube);
  }

  start();
  window->showRecentSessions(true);
  auto* dialog = window->findChild<StartDialog*>("start");
  ASSERT_NE(dialog, nullptr);
  const auto& sessions = dialog->sessions();
  ASSERT_EQ(sessions.size(), 3u);
  for (std::size_t i = 1; i < sessions.size(); ++i) EXPECT_GE(sessions[i - 1].modified, sessions[i].modified);
  auto find = [&](const fs::path& p) {
    auto it = std::find_if(sessions.begin(), sessions.end(), [&](const RecentSession& s) { return fs::equivalent(s.path, p); });
    return it == sessions.end() ? -1 : int(it - sessions.begin());
  };
  const int namedRow = find(named), unnamedRow = find(unnamed), crashedRow = find(crashed);
  ASSERT_GE(namedRow, 0);
  ASSERT_GE(unnamedRow, 0);
  ASSERT_GE(crashedRow, 0);
  // Recorded when the window left them: known at once.
  EXPECT_EQ(sessions[std::size_t(namedRow)].name, "start-named.hexf");
  EXPECT_EQ(sessions[std::size_t(namedRow)].hexes, 2);
  EXPECT_EQ(sessions[std::size_t(namedRow)].events, 2u);
  EXPECT_EQ(sessions[std::size_t(unnamedRow)].name, "Unnamed project");
  EXPECT_EQ(sessions[std::size_t(unnamedRow)].hexes, 3);
  EXPECT_EQ(sessions[std::size_t(unnamedRow)].events, 3u);
  for (int row : {namedRow, unnamedRow}) {
    const QImage& t = sessions[std::size_t(row)].thumbnail;
    ASSERT_FALSE(t.isNull()) << row;
    EXPECT_LE(t.width(), kThumbnailWidth);
    EXPECT_LE(t.height(), kThumbnailHeight);
    t.save(QString("start_thumbnail_%1.png").arg(row));
    // The mesh is in the picture: a good share of pixels differ from the background corner.
    int differ = 0;
    for (int y = 0; y < t.height(); ++y)
      for (int x = 0; x < t.width(); ++x) differ += t.pixelColor(x, y) != t.pixelColor(0, 0);
    EXPECT_GT(differ, t.width() * t.height() / 10) << row;
    EXPECT_LT(differ, t.width() * t.height() * 95 / 100) << row;
  }
  EXPECT_TRUE(dialog->list()->item(unnamedRow)->text().contains("3 hexes")) << dialog->list()->item(unnamedRow)->text().toStdString();
  // The crashed one is completed from its file after the dialog is shown.
  EXPECT_FALSE(sessions[std::size_t(crashedRow)].hexes);
  ASSERT_TRUE(QTest::qWaitFor([&] { return dialog->sessions()[std::size_t(crashedRow)].hexes.has_value(); }, 20000));
  EXPECT_EQ(dialog->sessions()[std::size_t(crashedRow)].hexes, 1);
  EXPECT_FALSE(dialog->sessions()[std::size_t(crashedRow)].thumbnail.isNull());
  EXPECT_TRUE(dialog->list()->item(crashedRow)->text().contains("1 hexes"));

  // One click on the named session opens it; the fresh cube it replaces leaves no file.
  const fs::path fresh = session->project()->path();
  QListWidget* list = dialog->list();
  const QRect r = list->visualItemRect(list->item(namedRow));
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, r.center());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !session->unnamed(); }, 5000));
  EXPECT_TRUE(fs::equivalent(session->project()->path(), named));
  EXPECT_EQ(session->document().mesh().liveHexCount(), 2u);
  EXPECT_FALSE(fs::exists(fresh));
  ASSERT_TRUE(QTest::qWaitFor([&] { return window->findChild<StartDialog*>("start") == nullptr; }, 5000));
  removeProject(named);
}

TEST_F(StartViewTest, EnterOpensTheCurrentSession) {
  extrudeCentre();
  const fs::path previous = session->project()->path();
  session->newUnitCube();  // the edited cube stays, as an unnamed session
  window->showRecentSessions(true);
  auto* dialog = window->findChild<StartDialog*>("start");
  ASSERT_NE(dialog, nullptr);
  ASSERT_EQ(dialog->sessions().size(), 1u);
  dialog->list()->setCurrentRow(0);
  QTest::keyClick(dialog->list(), Qt::Key_Return);
  ASSERT_TRUE(QTest::qWaitFor([&] { return fs::equivalent(session->project()->path(), previous); }, 5000));
  EXPECT_EQ(session->document().mesh().liveHexCount(), 2u);
}

TEST_F(StartViewTest, SummariesOfProjectsThatAreGoneAreForgotten) {
  const fs::path a = testDir() / "summary-a.hexf", b = testDir() / "summary-b.hexf";
  for (const auto& p : {a, b}) {
    removeProject(p);
    Document cube(makeGrid(1, 1, 1), "Unit cube");
    storage::Project::create(p, cube);
  }
  const History history = Document(makeGrid(1, 1, 1), "Unit cube").history();
  QImage picture(40, 30, QImage::Format_RGB32);
  picture.fill(Qt::red);
  recordSessionSummary(a, history, 1, picture);
  const QString cache = QStandardPaths::writableLocation(QStandardPaths::GenericCacheLocation) + "/hexforge/sessions";
  const auto pngs = [&] { return QDir(cache).entryList({"*.png"}).size(); };
  const qsizetype before = pngs();
  ASSERT_GE(before, 1);
  removeProject(a);
  recordSessionSummary(b, history, 1, picture);  // a's summary and picture go, b's come
  EXPECT_EQ(pngs(), before);
  const QSettings ini(cache + "/sessions.ini", QSettings::IniFormat);
  for (const QString& group : ini.childGroups())
    EXPECT_NE(ini.value(group + "/path").toString(), QString::fromStdString(a.string()));
  removeProject(b);
}

TEST_F(StartViewTest, NothingToOfferShowsNoDialogAtStart) {
  window->showRecentSessions(true);
  EXPECT_EQ(window->findChild<StartDialog*>("start"), nullptr);
}

}  // namespace
}  // namespace hexforge::gui
