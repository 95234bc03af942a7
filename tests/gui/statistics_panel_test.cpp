// The Statistics dock never shows figures of another state: out of date → a Compute
// button, computed on the background reader; genus undefined (with the reason) while
// vertices hang (issue 11, GUI).

#include <gtest/gtest.h>

#include <filesystem>
#include <future>

#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "hexforge/gui/statistics_panel.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

class StatisticsPanelTest : public WindowFixture {
 protected:
  StatisticsPanelTest() : WindowFixture(QSize(1000, 700)) {}
  StatisticsPanel* panel() const { return window->statisticsPanel(); }
  QString text() const { return panel()->text(); }
};

TEST_F(StatisticsPanelTest, SmallMeshesStayCurrentComputedOnTheReader) {
  ASSERT_TRUE(QTest::qWaitFor([&] { return text().contains("hexes 1\n"); }, 10000));
  const std::size_t jobs = session->reader().jobsRun();
  hoverCentre();
  key(Qt::Key_H);
  ASSERT_TRUE(QTest::qWaitFor([&] { return text().contains("hexes 27\n"); }, 10000));
  EXPECT_GT(session->reader().jobsRun(), jobs) << "computed on the background reader";
  EXPECT_TRUE(text().contains("genus 0")) << text().toStdString();
}

TEST_F(StatisticsPanelTest, BigMeshesSayOutOfDateInsteadOfShowingStaleFigures) {
  panel()->setAutoLimit(10);  // "big" from 11 hexes on
  ASSERT_TRUE(QTest::qWaitFor([&] { return text().contains("hexes 1\n"); }, 10000));
  hoverCentre();
  key(Qt::Key_H);  // 27 hexes: not recomputed by itself
  EXPECT_TRUE(text().startsWith("Out of date — Compute")) << text().toStdString();
  EXPECT_FALSE(text().contains("hexes")) << "no figures of the old state: " << text().toStdString();
  ASSERT_TRUE(panel()->computeButton()->isEnabled());
  QSignalSpy changed(session.get(), &Session::statisticsChanged);
  QTest::mouseClick(panel()->computeButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return text().contains("hexes 27\n"); }, 10000));
  EXPECT_GE(changed.count(), 2);  // started, then computed
  EXPECT_FALSE(panel()->computeButton()->isEnabled());
  // Another edit: out of date again (53 hexes, not computed) ...
  hoverCentre();
  key(Qt::Key_H);
  EXPECT_TRUE(text().startsWith("Out of date")) << text().toStdString();
  EXPECT_FALSE(text().contains("hexes 27"));
  // ... and undo comes back to the state whose figures were computed: states never
  // change, so those are current again.
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(text().contains("hexes 27\n")) << text().toStdString();
  // Another project (here: the same state reopened under a new name) starts out of date.
  const auto dir = std::filesystem::path(std::getenv("HEXFORGE_UNNAMED_DIR")).parent_path();
  const auto named = dir / "statistics.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(named.string() + suffix);
  session->saveProjectAs(named);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !session->busy(); }, 10000));
  EXPECT_TRUE(text().startsWith("Out of date")) << text().toStdString();
}

TEST_F(StatisticsPanelTest, GenusIsUndefinedWithTheReasonWhileVerticesHang) {
  hoverCentre();
  key(Qt::Key_H);
  hoverCentre();
  key(Qt::Key_H);  // the front-centre child refined: hanging vertices around it
  ASSERT_TRUE(QTest::qWaitFor([&] { return text().contains("hexes 53\n"); }, 10000));
  EXPECT_TRUE(text().contains("genus undefined (")) << text().toStdString();
  EXPECT_TRUE(text().contains("hanging")) << text().toStdString();
  key(Qt::Key_Q);  // conforming again: a genus again
  ASSERT_TRUE(QTest::qWaitFor([&] { return text().contains("genus 0\n"); }, 10000));
}

TEST_F(StatisticsPanelTest, TheStatusBarQualityScanRunsOnTheReader) {
  hoverCentre();
  key(Qt::Key_H);
  // The reader held by a job: the scan after the change waits behind it, the GUI does not.
  std::promise<void> release, started;
  std::shared_future<void> released = release.get_future().share();
  session->reader().post([released, &started]() -> BackgroundReader::Continuation {
    started.set_value();
    released.wait();
    return {};
  });
  started.get_future().wait();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window->statusText().contains("… hanging vertices"); }, 10000))
      << window->statusText().toStdString();
  EXPECT_TRUE(window->statusText().startsWith("27 hexes · 54 boundary faces")) << window->statusText().toStdString();
  release.set_value();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return window->statusText() == "27 hexes · 54 boundary faces · 0 hanging vertices · min SJ 1.000"; }, 10000))
      << window->statusText().toStdString();
}

}  // namespace
}  // namespace hexforge::gui
