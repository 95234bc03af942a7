// What runs on the worker is decided by the work (the operator's estimate, the deltas a
// head move replays, the size of a file), not by the mesh before it; every job on the
// worker shows a progress dialog titled by what it does (issue 11, GUI).

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>

#include <QApplication>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

class WorkerTest : public WindowFixture {
 protected:
  WorkerTest() : WindowFixture(QSize(1000, 700)) {}
  std::size_t hexes() const { return session->document().mesh().liveHexCount(); }
  void subdivide(int times) {
    settle();  // each call acts at once (nothing deferred behind the background reader)
    for (int i = 0; i < times; ++i) ASSERT_TRUE(session->applyById("core.subdivide2"));
  }
  QProgressDialog* dialog() const { return window->findChild<QProgressDialog*>("progress"); }
  // The job started by the last action ran on the worker: busy went true, then false.
  void expectRanOnTheWorker(QSignalSpy& busy) {
    ASSERT_TRUE(QTest::qWaitFor([&] { return busy.count() == 2; }, 60000));
    EXPECT_TRUE(busy.at(0).at(0).toBool());
    EXPECT_FALSE(busy.at(1).at(0).toBool());
    EXPECT_FALSE(session->busy());
  }
};

TEST_F(WorkerTest, ALocalEditOfABigMeshStaysOnTheGuiThread) {
  session->setAsyncThreshold(SIZE_MAX);
  session->setHover(std::nullopt);
  subdivide(4);  // 4096 hexes
  ASSERT_EQ(hexes(), 4096u);
  session->setAsyncThreshold(1000);  // the mesh is far beyond it; a local edit's work is not
  QSignalSpy busy(session.get(), &Session::busyChanged);
  hoverCentre();
  key(Qt::Key_H);
  EXPECT_EQ(hexes(), 4096u + 26);  // done when the key press returned
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(hexes(), 4096u);
  EXPECT_EQ(busy.count(), 0);
}

TEST_F(WorkerTest, ABigEditOfASmallMeshGoesToTheWorkerTitledByItsOperator) {
  session->setAsyncThreshold(SIZE_MAX);
  session->setHover(std::nullopt);
  subdivide(2);  // 64 hexes: below the threshold by mesh size
  session->setAsyncThreshold(1000);  // the next subdivision makes 512 hexes and 604 vertices
  QSignalSpy busy(session.get(), &Session::busyChanged);
  const Scene* before = &session->scene();
  ASSERT_TRUE(session->applyById("core.subdivide2"));
  ASSERT_NE(dialog(), nullptr);
  EXPECT_TRUE(dialog()->labelText().startsWith("Running Subdivide")) << dialog()->labelText().toStdString();
  EXPECT_NE(dialog()->findChild<QPushButton*>(), nullptr) << "an operator can be cancelled";
  expectRanOnTheWorker(busy);
  EXPECT_EQ(hexes(), 512u);
  // 448 new hexes of 512: the scene was rebuilt wholesale on the worker, not patched here.
  EXPECT_NE(&session->scene(), before);
  EXPECT_EQ(session->scene().surface().quadCount(), 6u * 8 * 8);
}

TEST_F(WorkerTest, BigUndoRedoAndCheckoutRunOnTheWorkerTitledByWhatTheyDo) {
  session->setAsyncThreshold(SIZE_MAX);
  session->setHover(std::nullopt);
  subdivide(3);
  session->setAsyncThreshold(1000);
  for (auto [keys, title] : {std::pair{QKeySequence(Qt::CTRL | Qt::Key_Z), "Undoing"},
                             std::pair{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), "Redoing"}}) {
    settle();  // no idle-time checkpoint in the way: the key acts at once
    QSignalSpy busy(session.get(), &Session::busyChanged);
    QTest::keySequence(viewport(), keys);
    ASSERT_NE(dialog(), nullptr) << title;
    EXPECT_TRUE(dialog()->labelText().startsWith(title)) << dialog()->labelText().toStdString();
    EXPECT_EQ(dialog()->findChild<QPushButton*>(), nullptr) << "a head move has no Cancel";
    expectRanOnTheWorker(busy);
  }
  EXPECT_EQ(hexes(), 512u);
  settle();
  QSignalSpy busy(session.get(), &Session::busyChanged);
  session->checkout(0);
  ASSERT_NE(dialog(), nullptr);
  EXPECT_TRUE(dialog()->labelText().startsWith("Checking out")) << dialog()->labelText().toStdString();
  expectRanOnTheWorker(busy);
  EXPECT_EQ(hexes(), 1u);
  EXPECT_EQ(session->scene().surface().quadCount(), 6u);
}

TEST_F(WorkerTest, BigFilesAreImportedSavedAndOpenedOnTheWorker) {
  session->setFileWorkThreshold(1);  // every file is "big"
  const auto model = std::filesystem::path(HEXFORGE_SOURCE_DIR) / "examples/models/Cogwheel1.mesh";
  {
    QSignalSpy busy(session.get(), &Session::busyChanged);
    session->importMesh(model);
    ASSERT_NE(dialog(), nullptr);
    EXPECT_EQ(dialog()->labelText(), "Importing Cogwheel1.mesh …");
    expectRanOnTheWorker(busy);
    EXPECT_EQ(hexes(), 688u);
    EXPECT_TRUE(session->unnamed());
  }
  const auto dir = std::filesystem::path(std::getenv("HEXFORGE_UNNAMED_DIR")).parent_path();
  const auto named = dir / "worker-saved.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(named.string() + suffix);
  const auto unnamed = session->project()->path();
  {
    QSignalSpy busy(session.get(), &Session::busyChanged);
    session->saveProjectAs(named);
    ASSERT_NE(dialog(), nullptr);
    EXPECT_EQ(dialog()->labelText(), "Saving as worker-saved.hexf …");
    expectRanOnTheWorker(busy);
    EXPECT_EQ(session->project()->path(), named);
    EXPECT_FALSE(std::filesystem::exists(unnamed));
  }
  session->newUnitCube();
  ASSERT_EQ(hexes(), 1u);
  {
    QSignalSpy busy(session.get(), &Session::busyChanged);
    session->openProject(named);
    ASSERT_NE(dialog(), nullptr);
    EXPECT_EQ(dialog()->labelText(), "Opening worker-saved.hexf …");
    expectRanOnTheWorker(busy);
    EXPECT_EQ(hexes(), 688u);
    EXPECT_FALSE(session->unnamed());
  }
}

TEST_F(WorkerTest, ShortcutsWorkAgainOnceTheProgressDialogCloses) {
  session->setAsyncThreshold(1);
  session->setHover(std::nullopt);
  settle();
  QSignalSpy busy(session.get(), &Session::busyChanged);
  ASSERT_TRUE(session->applyById("core.subdivide2"));
  ASSERT_NE(dialog(), nullptr);
  // As after its 300 ms: the modal dialog is on screen and has the focus.
  dialog()->show();
  ASSERT_TRUE(QTest::qWaitForWindowActive(dialog()));
  expectRanOnTheWorker(busy);
  // Without a window manager nothing gives the focus back; the window takes it.
  ASSERT_TRUE(QTest::qWaitFor([&] { return QApplication::activeWindow() == window.get(); }, 10000));
  session->setAsyncThreshold(SIZE_MAX);
  hoverCentre();
  key(Qt::Key_E);
  EXPECT_EQ(hexes(), 9u) << "E reached the window's shortcuts";
}

}  // namespace
}  // namespace hexforge::gui
