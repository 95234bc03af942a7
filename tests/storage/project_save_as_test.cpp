// Save As (Project::saveAs): the copy is the whole project in one consistent state, the
// source is only read, an existing target is replaced only when asked and only when it
// is safe to (never the open project, a file in use, another window's project, a folder
// or a file that is no project), a crashed session's WAL beside a replaced project is
// never replayed into the copy, and a writer killed at any moment leaves the target
// either as it was or the whole copy.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "project_support.hpp"
#include "test_operators.hpp"

namespace hexforge::storage::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A project with a few hundred events, branches, checkpoints and a bookmark, closed.
std::unique_ptr<kernel::Document> makeProject(const fs::path& path, unsigned seed, int steps) {
  auto doc = std::make_unique<kernel::Document>(makeGrid(3, 3, 3));
  auto project = Project::create(path, *doc, {.checkpointMaxEvents = 16});
  RandomEditor editor(seed);
  for (int i = 0; i < steps; ++i) {
    editor.step(*doc);
    if (i % 20 == 0) project->writeCheckpointIfDue();
  }
  project->setBookmark(doc->head(), "where it was");
  project->finish();
  return doc;
}

// The same history size, head and mesh: which of two different documents a file holds.
bool holds(const fs::path& path, const kernel::Document& doc) {
  auto opened = Project::openForReading(path);
  return opened.document->history().size() == doc.history().size() && opened.document->head() == doc.head() &&
         opened.document->mesh() == doc.mesh();
}

TEST(ProjectSaveAs, ReplacesAnExistingProjectOnlyWhenAsked) {
  ScratchDir dir;
  const auto source = dir / "a.hexf", target = dir / "b.hexf";
  makeProject(target, 5, 40);
  const std::string targetBytes = readText(target);
  makeProject(source, 7, 200);
  auto opened = Project::open(source);
  kernel::Document& doc = *opened.document;
  opened.project->finish();  // the file alone holds everything: its bytes can be compared
  const std::string sourceBytes = readText(source);

  EXPECT_THROW(opened.project->saveAs(target), ProjectError);
  EXPECT_EQ(readText(target), targetBytes);
  opened.project->saveAs(target, {.replaceExisting = true});
  EXPECT_EQ(readText(source), sourceBytes);  // only read
  EXPECT_TRUE(sideFiles(target).empty());
  {
    auto copy = Project::openForReading(target);
    expectSameDocument(doc, *copy.document);
    EXPECT_EQ(copy.project->bookmarks(), opened.project->bookmarks());
  }
  const auto report = Project::verify(target);
  EXPECT_TRUE(report.problems.empty()) << joined(report.problems);
  // The source keeps recording into its own file; the copy does not change.
  const std::string copyBytes = readText(target);
  RandomEditor editor(8);
  for (int i = 0; i < 10; ++i) editor.edit(doc);
  EXPECT_EQ(readText(target), copyBytes);
  opened.project.reset();
  auto reopened = Project::open(source);
  expectSameDocument(doc, *reopened.document);
}

TEST(ProjectSaveAs, ACrashedSessionsWalIsFoldedIntoTheReplacedFileNotReplayedIntoTheCopy) {
  ScratchDir dir;
  const auto source = dir / "a.hexf", target = dir / "b.hexf";
  auto doc = makeProject(source, 11, 60);
  makeProject(target, 12, 10);
  // A session on the target that dies without closing: its events are only in the WAL.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      auto crashed = Project::open(target);
      RandomEditor editor(13);
      for (int i = 0; i < 30; ++i) editor.edit(*crashed.document);
      ::_exit(0);  // no destructor: the WAL stays, unfolded
    } catch (...) {
      ::_exit(2);
    }
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_GT(fs::file_size(target.string() + "-wal"), 0u) << "the crash should leave frames in the WAL";

  auto opened = Project::openForReading(source);
  opened.project->saveAs(target, {.replaceExisting = true});
  EXPECT_FALSE(fs::exists(target.string() + "-wal"));
  EXPECT_EQ(integrityCheck(target), "ok");
  auto copy = Project::open(target);
  expectSameDocument(*doc, *copy.document);
}

TEST(ProjectSaveAs, RefusesToReplaceWhatIsNotSafeToReplace) {
  ScratchDir dir;
  const auto source = dir / "a.hexf";
  makeProject(source, 3, 30);
  auto opened = Project::open(source);
  auto refused = [&](const fs::path& target, const std::string& why) {
    SCOPED_TRACE(target.filename().string());
    const bool existed = fs::exists(target);
    const std::string before = existed && fs::is_regular_file(target) ? readText(target) : "";
    try {
      opened.project->saveAs(target, {.replaceExisting = true});
      ADD_FAILURE() << "replaced";
    } catch (const ProjectError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
    if (existed && fs::is_regular_file(target)) {
      EXPECT_EQ(readText(target), before);
    }
    EXPECT_FALSE(fs::exists(target.string() + ".part"));
  };
  refused(source, "the open project itself");
  // Another name for it.
  fs::create_symlink(source, dir / "link.hexf");
  refused(dir / "link.hexf", "the open project itself");
  // Another project this process has open.
  const auto second = dir / "second.hexf";
  makeProject(second, 4, 5);
  {
    auto open = Project::open(second);
    refused(second, "this program is using");
  }
  // Not a project: a user's other file with the extension, a folder.
  writeText(dir / "notes.hexf", "my notes, not a project\n");
  refused(dir / "notes.hexf", "not a Hexforge project");
  fs::create_directory(dir / "folder.hexf");
  refused(dir / "folder.hexf", "not a regular file");
  // A project another Hexforge is editing (holding its writer lock).
  int toChild[2], toParent[2];
  ASSERT_EQ(::pipe(toChild), 0);
  ASSERT_EQ(::pipe(toParent), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    char c = 0;
    try {
      auto editing = Project::open(second);
      [[maybe_unused]] auto n = ::write(toParent[1], "o", 1);
      n = ::read(toChild[0], &c, 1);  // until the parent is done
    } catch (...) {
      ::_exit(2);
    }
    ::_exit(0);
  }
  char ready = 0;
  ASSERT_EQ(::read(toParent[0], &ready, 1), 1);
  refused(second, "open for editing in another Hexforge");
  [[maybe_unused]] auto n = ::write(toChild[1], "x", 1);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  // Once it is closed there, it can be replaced.
  opened.project->saveAs(second, {.replaceExisting = true});
  auto copy = Project::openForReading(second);
  expectSameDocument(*opened.document, *copy.document);
  for (int fd : {toChild[0], toChild[1], toParent[0], toParent[1]}) ::close(fd);
}

TEST(ProjectSaveAs, KilledMidCopyLeavesTheOldFileOrTheWholeCopy) {
  ScratchDir dir;
  const auto source = dir / "a.hexf", target = dir / "b.hexf";
  auto doc = makeProject(source, 21, 300);
  auto old = makeProject(target, 22, 20);
  // How long one replacement takes here: the kills are spread over about that time.
  const auto t0 = Clock::now();
  {
    auto opened = Project::openForReading(source);
    opened.project->saveAs(target, {.replaceExisting = true});
  }
  const auto copyUs = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0).count();
  std::mt19937 rng(99);
  int stayedOld = 0, replaced = 0;
  const int trials = 24;
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    // The target as it was: the other project.
    for (const char* suffix : {"", "-wal", "-shm", ".part"}) fs::remove(target.string() + suffix);
    Project::create(target, *old).reset();
    int pipeFds[2];
    ASSERT_EQ(::pipe(pipeFds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(pipeFds[0]);
      try {
        auto opened = Project::openForReading(source);
        [[maybe_unused]] auto n = ::write(pipeFds[1], "s", 1);
        opened.project->saveAs(target, {.replaceExisting = true});
        for (;;) ::pause();  // done: wait for the kill
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(pipeFds[1]);
    char started = 0;
    ASSERT_EQ(::read(pipeFds[0], &started, 1), 1);
    ::close(pipeFds[0]);
    std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<long>(0, 2 * copyUs)(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child failed on its own";
    ASSERT_TRUE(fs::exists(target)) << "the target went missing";
    ASSERT_EQ(integrityCheck(target), "ok");
    if (holds(target, *old)) ++stayedOld;
    else if (holds(target, *doc)) ++replaced;
    else FAIL() << "the target holds neither the old project nor the copy";
    EXPECT_FALSE(fs::exists(target.string() + "-wal"));
  }
  EXPECT_EQ(stayedOld + replaced, trials);
  RecordProperty("stayed_old", stayedOld);
  RecordProperty("replaced", replaced);
  RecordProperty("copy_us", int(copyUs));
  // A stale .part of a killed copy is no obstacle to the next one.
  auto opened = Project::openForReading(source);
  opened.project->saveAs(target, {.replaceExisting = true});
  EXPECT_TRUE(sideFiles(target).empty());
  EXPECT_TRUE(holds(target, *doc));
}

}  // namespace
}  // namespace hexforge::storage::test
