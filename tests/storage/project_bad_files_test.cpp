// Damaged, foreign and hostile project files: each gives a ProjectError naming the
// problem, never a crash, and the file is left byte for byte as it was.

#include <gtest/gtest.h>

#include <random>

#include "hexforge/storage/blob_codec.hpp"
#include "project_support.hpp"
#include "test_operators.hpp"

namespace hexforge::storage::test {
namespace {

using kernel::Document;

// A sound project with a few pages of events: root, then a chain of edits.
void makeProject(const std::filesystem::path& path, int events = 40, std::size_t interval = 16) {
  Document doc(makeGrid(3, 3, 3));
  auto project = Project::create(path, doc, {.checkpointMaxEvents = interval});
  RandomEditor editor(17);
  while (int(doc.history().size()) < events) {
    editor.edit(doc);
    project->writeCheckpointIfDue();  // as the CLI does after each command
  }
}

// Opens `path`, expecting a ProjectError whose message contains `expected`; checks the
// file is unchanged and SQLite left nothing beside it.
void expectRefused(const std::filesystem::path& path, const std::string& expected) {
  const std::string before = readText(path);
  try {
    Project::open(path);
    ADD_FAILURE() << "opened " << path;
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path.string());
  }
  EXPECT_EQ(readText(path), before) << "the file was modified";
  EXPECT_TRUE(sideFiles(path).empty()) << sideFiles(path).front();
  // verify reports the same kind of problem, and does not modify the file either.
  const auto report = Project::verify(path);
  EXPECT_FALSE(report.problems.empty());
  EXPECT_EQ(readText(path), before) << "verify modified the file";
  EXPECT_TRUE(sideFiles(path).empty());
}

TEST(ProjectBadFiles, MissingFile) {
  ScratchDir dir;
  try {
    Project::open(dir / "none.hexf");
    FAIL();
  } catch (const ProjectError& e) {
    EXPECT_EQ(e.problem(), "no such project file");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "none.hexf"));
}

TEST(ProjectBadFiles, EmptyFile) {
  ScratchDir dir;
  writeText(dir / "empty.hexf", "");
  expectRefused(dir / "empty.hexf", "empty file, not a Hexforge project");
}

TEST(ProjectBadFiles, RandomBytes) {
  ScratchDir dir;
  std::mt19937 rng(5);
  for (std::size_t size : {1u, 99u, 100u, 4096u, 70000u}) {
    std::string bytes(size, '\0');
    for (auto& c : bytes) c = char(rng());
    writeText(dir / "noise.hexf", bytes);
    expectRefused(dir / "noise.hexf", "not a Hexforge project");
    std::filesystem::remove(dir / "noise.hexf");
  }
}

TEST(ProjectBadFiles, TruncatedProject) {
  ScratchDir dir;
  const auto path = dir / "whole.hexf";
  makeProject(path, 120);
  const std::string bytes = readText(path);
  ASSERT_GT(bytes.size(), 8 * 4096u);
  for (std::size_t keep : {bytes.size() / 2, bytes.size() - 4096, std::size_t(4096), std::size_t(50)}) {
    const auto cut = dir / ("cut" + std::to_string(keep) + ".hexf");
    writeText(cut, bytes.substr(0, keep));
    SCOPED_TRACE(keep);
    expectRefused(cut, keep < 100 ? "not a Hexforge project" : "damaged project file");
  }
}

TEST(ProjectBadFiles, AnotherApplicationsDatabase) {
  ScratchDir dir;
  const auto path = dir / "other.hexf";
  {
    RawDb db(path);
    db.exec("PRAGMA application_id = 1234; CREATE TABLE t(x); INSERT INTO t VALUES(1)");
  }
  expectRefused(path, "not a Hexforge project (application id 1234)");
  {
    RawDb plain(dir / "plain.hexf");
    plain.exec("CREATE TABLE events(x)");
  }
  expectRefused(dir / "plain.hexf", "not a Hexforge project (application id 0)");
}

TEST(ProjectBadFiles, NewerSchema) {
  ScratchDir dir;
  const auto path = dir / "future.hexf";
  makeProject(path, 5);
  {
    RawDb db(path);
    db.exec("UPDATE meta SET value = '5' WHERE key = 'schema_version'; PRAGMA user_version = 5");
  }
  expectRefused(path, "written by a newer Hexforge (schema 5; this build reads up to 4)");
}

TEST(ProjectBadFiles, CorruptedDeltaBlob) {
  ScratchDir dir;
  const auto path = dir / "blob.hexf";
  makeProject(path);
  {
    RawDb db(path);
    std::string delta = db.blob("SELECT delta FROM events WHERE id = 12");
    delta.resize(delta.size() - 3);
    db.setBlob("UPDATE events SET delta = ?1 WHERE id = 12", delta);
  }
  expectRefused(path, "event 12: delta blob: ");
  {
    RawDb db(path);
    db.exec("UPDATE events SET delta = 'text, not a blob' WHERE id = 12");
  }
  expectRefused(path, "event 12: column delta holds TEXT, expected BLOB");
}

TEST(ProjectBadFiles, DeltaNamingAHexThatDoesNotExist) {
  ScratchDir dir;
  const auto path = dir / "ids.hexf";
  makeProject(path);
  {
    RawDb db(path);
    kernel::Delta delta = decodeDelta(db.blob("SELECT delta FROM events WHERE id = 20"));
    delta.killedHexes.push_back(99999);
    db.setBlob("UPDATE events SET delta = ?1 WHERE id = 20", encodeDelta(delta));
  }
  expectRefused(path, "event 20: delta removes hex 99999, which does not exist");
}

TEST(ProjectBadFiles, DeltaThatDoesNotFitItsState) {
  // Ids that exist but a hex that is not live there: found by the kernel while
  // replaying towards head.
  ScratchDir dir;
  const auto path = dir / "dead.hexf";
  makeProject(path, 40, 1000);
  {
    RawDb db(path);
    const kernel::EventId last = 39;
    kernel::Delta delta = decodeDelta(db.blob("SELECT delta FROM events WHERE id = " + std::to_string(last)));
    delta.killedHexes.push_back(0);
    delta.killedHexes.push_back(0);
    db.setBlob("UPDATE events SET delta = ?1 WHERE id = " + std::to_string(last), encodeDelta(delta));

  }
  resealChain(path);  // a careful tamperer: the replay must still catch it
  expectRefused(path, "cannot restore the state at event 39");
}

TEST(ProjectBadFiles, BadJson) {
  ScratchDir dir;
  const auto path = dir / "json.hexf";
  makeProject(path);
  {
    RawDb db(path);
    db.exec("UPDATE events SET selection = '{\"faces\":[[1,9]]}' WHERE id = 7");
  }
  expectRefused(path, "event 7: selection JSON: \"faces\"[0]: face index must be an integer 0..5, got 9");
}

TEST(ProjectBadFiles, BrokenTree) {
  ScratchDir dir;
  const auto path = dir / "tree.hexf";
  makeProject(path);
  {
    RawDb db(path);
    db.exec("UPDATE events SET parent = 30 WHERE id = 10");
  }
  expectRefused(path, "event 10: parent 30 is not an earlier event");
  {
    RawDb db(path);
    db.exec("UPDATE events SET parent = 9 WHERE id = 10; DELETE FROM events WHERE id = 5");
  }
  expectRefused(path, "events are not numbered 0, 1, 2, ...: found event 6 where event 5 should be");
}

TEST(ProjectBadFiles, HeadMoveToNowhere) {
  ScratchDir dir;
  const auto path = dir / "head.hexf";
  makeProject(path);
  {
    RawDb db(path);
    db.exec("INSERT INTO head_moves(event, kind, time_ms) VALUES(4000, 'undone', 0)");
  }
  expectRefused(path, "goes to event 4000, which does not exist");
}

TEST(ProjectBadFiles, CorruptedCheckpoint) {
  ScratchDir dir;
  const auto path = dir / "checkpoint.hexf";
  makeProject(path, 40, 16);
  {
    RawDb db(path);
    ASSERT_EQ(db.column("SELECT count(*) FROM checkpoints"), std::vector<std::string>{"2"});
    db.exec("UPDATE checkpoints SET mesh = x'01ff' WHERE event = 32");
  }
  expectRefused(path, "checkpoint of event 32: mesh checkpoint: ");
}

TEST(ProjectBadFiles, AddedTrigger) {
  ScratchDir dir;
  const auto path = dir / "trigger.hexf";
  makeProject(path, 5);
  {
    RawDb db(path);
    db.exec("CREATE TRIGGER sneaky AFTER INSERT ON events BEGIN DELETE FROM events; END");
  }
  expectRefused(path, "unexpected trigger 'sneaky' in the schema");
}

TEST(ProjectBadFiles, AddedViewIndexOrAlteredTable) {
  ScratchDir dir;
  const struct {
    const char* sql;
    const char* expected;
  } cases[] = {
      {"CREATE VIEW v AS SELECT * FROM events", "unexpected view 'v'"},
      {"CREATE INDEX i ON events(label)", "unexpected index 'i'"},
      {"ALTER TABLE events ADD COLUMN extra TEXT", "table 'events' has an unexpected definition"},
      {"DROP TABLE bookmarks", "table 'bookmarks' is missing"},
      {"ANALYZE", "unexpected table 'sqlite_stat1'"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const auto path = dir / ("case" + std::to_string(i++) + ".hexf");
    makeProject(path, 3);
    {
      RawDb db(path);
      db.exec(c.sql);
    }
    SCOPED_TRACE(c.sql);
    expectRefused(path, c.expected);
  }
}

TEST(ProjectBadFiles, AFailedOpenOfAWalFileLeavesItAlone) {
  // A project whose last session crashed keeps committed transactions in its -wal file.
  // Refusing it must not fold them into the main file (SQLite does that when the last
  // connection closes) nor touch the WAL.
  ScratchDir dir;
  const auto path = dir / "crashed.hexf";
  makeProject(path, 10);
  {
    RawDb db(path);
    db.keepWalOnClose();
    db.exec("UPDATE events SET parent = 8 WHERE id = 2");
  }
  const std::string wal = path.string() + "-wal";
  ASSERT_TRUE(std::filesystem::exists(wal));
  const std::string main = readText(path), log = readText(wal);
  EXPECT_THROW(
      try { Project::open(path); } catch (const ProjectError& e) {
        EXPECT_NE(std::string(e.what()).find("event 2: parent 8 is not an earlier event"), std::string::npos) << e.what();
        throw;
      },
      ProjectError);
  EXPECT_EQ(readText(path), main);
  EXPECT_EQ(readText(wal), log);
  EXPECT_FALSE(Project::verify(path).problems.empty());
  EXPECT_EQ(readText(path), main);
  EXPECT_EQ(readText(wal), log);
}

}  // namespace
}  // namespace hexforge::storage::test

namespace hexforge::storage::test {
namespace {

// ---- tamper evidence (schema 3) ----

TEST(ProjectTamperEvidence, OneFlippedCoordinateBitIsCaught) {
  ScratchDir dir;
  const auto path = dir / "bit.hexf";
  makeProject(path);
  {
    RawDb db(path);
    std::string delta = db.blob("SELECT delta FROM events WHERE id = 12");
    delta[5] ^= 0x01;  // the low bits of the first new vertex's x: still a well-formed delta
    db.setBlob("UPDATE events SET delta = ?1 WHERE id = 12", delta);
  }
  expectRefused(path, "event 12: its stored content does not match its checksum");
  const auto report = Project::verify(path);
  EXPECT_NE(joined(report.problems).find("event 12: its stored content does not match its checksum"), std::string::npos)
      << joined(report.problems);
}

TEST(ProjectTamperEvidence, AnEditedLabelIsCaught) {
  ScratchDir dir;
  const auto path = dir / "label.hexf";
  makeProject(path);
  {
    RawDb db(path);
    db.exec("UPDATE events SET label = 'something else' WHERE id = 3");
  }
  expectRefused(path, "event 3: its stored content does not match its checksum");
}

TEST(ProjectTamperEvidence, ADeletedLastEventIsCaught) {
  ScratchDir dir;
  const auto path = dir / "short.hexf";
  makeProject(path, 40, 1000);
  {
    RawDb db(path);
    db.exec("DELETE FROM events WHERE id = 39; DELETE FROM dag_operations WHERE event = 39; "
            "DELETE FROM event_digests WHERE event = 39; DELETE FROM head_moves WHERE event = 39");
  }
  expectRefused(path, "events were deleted from its end");
}

TEST(ProjectTamperEvidence, ASelectionNamingAHexThatNeverExistedIsCaughtEvenResealed) {
  ScratchDir dir;
  const auto path = dir / "selection.hexf";
  makeProject(path);
  {
    RawDb db(path);
    db.exec("UPDATE events SET selection = '{\"hexes\":[123456]}' WHERE id = 9");
  }
  resealChain(path);
  expectRefused(path, "event 9: its selection names hex 123456, which never existed before it");
}

TEST(ProjectTamperEvidence, ANumericBookmarkIsReported) {
  ScratchDir dir;
  const auto path = dir / "bookmark.hexf";
  makeProject(path);
  {
    RawDb db(path);
    db.exec("INSERT INTO bookmarks(event, name) VALUES(4, '12')");
  }
  const auto report = Project::verify(path);
  EXPECT_NE(joined(report.problems).find("bookmark of event 4: "), std::string::npos) << joined(report.problems);
}

}  // namespace
}  // namespace hexforge::storage::test
