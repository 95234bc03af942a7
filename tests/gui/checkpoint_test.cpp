// The project's checkpoints are written when the GUI is idle, on the background reader,
// never inside a keystroke; a change asked for meanwhile waits for it without being
// refused; the session ends with Project::finish (issue 11, GUI).

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <future>

#include <QSignalSpy>
#include <QTest>

#include "hexforge/storage/project.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

class CheckpointTest : public WindowFixture {
 protected:
  CheckpointTest() : WindowFixture(QSize(1000, 700)) {}
  std::size_t hexes() const { return session->document().mesh().liveHexCount(); }
};

TEST_F(CheckpointTest, ADueCheckpointIsWrittenOnTheReaderOnceTheEventIsIn) {
  const auto path = session->project()->path();
  const std::size_t before = storage::Project::verify(path).checkpoints;
  QSignalSpy written(session.get(), &Session::checkpointWritten);
  session->setHover(std::nullopt);
  // Three global subdivisions: the deltas since the root outweigh the state, so a
  // checkpoint is due (docs/projects.md).
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(session->applyById("core.subdivide2"));
  ASSERT_EQ(hexes(), 512u);
  EXPECT_EQ(written.count(), 0) << "not inside the event's own call";
  const std::size_t jobs = session->reader().jobsRun();
  ASSERT_TRUE(QTest::qWaitFor([&] { return written.count() >= 1; }, 20000));
  EXPECT_EQ(written.last().at(0).value<kernel::EventId>(), session->document().head());
  EXPECT_GE(session->reader().jobsRun(), jobs);
  EXPECT_GT(storage::Project::verify(path).checkpoints, before);
}

TEST_F(CheckpointTest, AKeyPressedWhileTheReaderWritesIsDeferredNotRefused) {
  // A reader job standing for a long checkpoint write, held until the test lets it go.
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::promise<void> started;
  session->reader().post([released, &started]() -> BackgroundReader::Continuation {
    started.set_value();
    released.wait();
    return {};
  });
  started.get_future().wait();
  ASSERT_FALSE(session->reader().idle());
  hoverCentre();
  QSignalSpy messages(session.get(), &Session::message);
  // Pressed as a user does (not key(), which waits for the change to be done).
  QTest::keyClick(viewport(), Qt::Key_E);
  EXPECT_EQ(hexes(), 1u) << "the mesh is not changed while the reader reads it";
  EXPECT_EQ(session->deferredCount(), 1u);
  QTest::keyClick(viewport(), Qt::Key_Z, Qt::ControlModifier);  // nothing to undo yet
  EXPECT_EQ(session->deferredCount(), 1u) << "Ctrl+Z with nothing done is no change";
  for (const auto& m : messages) EXPECT_FALSE(m.at(1).toBool()) << m.at(0).toString().toStdString();
  release.set_value();
  ASSERT_TRUE(QTest::qWaitFor([&] { return hexes() == 2u; }, 10000));
  EXPECT_EQ(session->deferredCount(), 0u);
  EXPECT_EQ(session->document().history().event(session->document().head()).operatorId, "core.extrude");
}

TEST_F(CheckpointTest, FinishFoldsTheJournalIntoTheProjectFile) {
  hoverCentre();
  key(Qt::Key_E);
  ASSERT_EQ(hexes(), 2u);
  const auto path = session->project()->path();
  const std::string wal = path.string() + "-wal";
  ASSERT_TRUE(std::filesystem::exists(wal));
  EXPECT_EQ(session->finish(), "");
  EXPECT_EQ(std::filesystem::file_size(wal), 0u) << "every event is in the .hexf itself";
  // The project stays usable after finish().
  hoverCentre();
  key(Qt::Key_E);
  EXPECT_EQ(hexes(), 3u);
}

}  // namespace
}  // namespace hexforge::gui
