// Schema migration: a file written by the first layout (schema 1, no bookmarks) opens,
// becomes schema 2 and keeps every event.

#include <gtest/gtest.h>

#include "hexforge/storage/mesh_files.hpp"
#include "project_support.hpp"
#include "test_operators.hpp"

namespace hexforge::storage::test {
namespace {

// Schema 1 exactly as the first release wrote it. Never edit: files in the wild have it.
const char* const kVersion1Ddl = R"(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE events(id INTEGER PRIMARY KEY, parent INTEGER, operator TEXT NOT NULL, label TEXT NOT NULL, parameters TEXT NOT NULL, selection TEXT NOT NULL, plugin TEXT NOT NULL, time_ms INTEGER NOT NULL, inverts INTEGER NOT NULL, delta BLOB NOT NULL);
CREATE TABLE head_moves(seq INTEGER PRIMARY KEY AUTOINCREMENT, event INTEGER NOT NULL, kind TEXT NOT NULL, time_ms INTEGER NOT NULL);
CREATE TABLE dag_operations(event INTEGER NOT NULL, ordinal INTEGER NOT NULL, kind TEXT NOT NULL, inputs BLOB NOT NULL, outputs BLOB NOT NULL, PRIMARY KEY(event, ordinal));
CREATE TABLE checkpoints(event INTEGER PRIMARY KEY, mesh BLOB NOT NULL, dag BLOB NOT NULL);
CREATE TABLE targets(id INTEGER PRIMARY KEY, name TEXT NOT NULL, format TEXT NOT NULL, data BLOB NOT NULL);
PRAGMA application_id = 1213744711;
PRAGMA user_version = 1;
INSERT INTO meta VALUES('schema_version', '1'), ('app_version', '0.0.1'), ('created_ms', '1700000000000');
)";

TEST(ProjectMigration, Version1FileOpensAndBecomesTheCurrentVersion) {
  ScratchDir dir;
  const auto current = dir / "current.hexf";
  kernel::Document doc(makeGrid(2, 2, 2));
  {
    auto project = Project::create(current, doc, {.checkpointMaxEvents = 6});
    RandomEditor editor(77);
    for (int i = 0; i < 50; ++i) editor.step(doc);
  }
  // The same events in a file with the version-1 layout.
  const auto old = dir / "old.hexf";
  {
    RawDb db(old);
    db.exec(kVersion1Ddl);
    db.exec("ATTACH '" + current.string() + "' AS src");
    for (const char* table : {"events", "head_moves", "dag_operations", "checkpoints", "targets"})
      db.exec(std::string("INSERT INTO main.") + table + " SELECT * FROM src." + table);
    db.exec("DETACH src");
  }
  {
    RawDb db(old);
    ASSERT_EQ(db.column("SELECT name FROM sqlite_master WHERE name = 'bookmarks'").size(), 0u);
  }
  {
    auto opened = Project::open(old, {6});
    expectSameDocument(doc, *opened.document);
    opened.project->setBookmark(0, "root");  // the table migration added
    RandomEditor editor(78);
    for (int i = 0; i < 5; ++i) editor.edit(*opened.document);
  }
  RawDb db(old);
  EXPECT_EQ(db.column("SELECT value FROM meta WHERE key = 'schema_version'"), std::vector<std::string>{"4"});
  EXPECT_EQ(db.column("PRAGMA user_version"), std::vector<std::string>{"4"});
  EXPECT_EQ(db.column("SELECT count(*) FROM blobs"), std::vector<std::string>{"0"});
  EXPECT_EQ(db.column("PRAGMA journal_mode"), std::vector<std::string>{"wal"});
  EXPECT_EQ(db.column("SELECT name FROM bookmarks"), std::vector<std::string>{"root"});
  EXPECT_EQ(db.column("SELECT value FROM meta WHERE key = 'app_version'"), std::vector<std::string>{"0.0.1"});
  EXPECT_TRUE(Project::verify(old).problems.empty());
}

}  // namespace
}  // namespace hexforge::storage::test

namespace hexforge::storage::test {
namespace {

// The frozen file of schema 2 (tests/data/projects): opens as it was, verifies, gains
// its checksum chain when opened for editing, and keeps its history and head state.
TEST(ProjectMigration, TheFrozenSchema2FileOpensMigratesAndKeepsItsState) {
  ScratchDir dir;
  const auto path = dir / "schema2.hexf";
  std::filesystem::copy_file(std::filesystem::path(HEXFORGE_PROJECTS_DIR) / "schema2.hexf", path);
  {
    RawDb db(path);
    ASSERT_EQ(db.column("PRAGMA user_version"), std::vector<std::string>{"2"});
  }
  EXPECT_TRUE(Project::verify(path).problems.empty()) << joined(Project::verify(path).problems);
  const auto head = loadMesh(std::filesystem::path(HEXFORGE_PROJECTS_DIR) / "schema2-head.mesh");
  {
    // Reading changes nothing: still schema 2.
    auto reading = Project::openForReading(path);
    EXPECT_EQ(reading.document->history().size(), 6u);
    EXPECT_EQ(reading.document->head(), 5u);
    EXPECT_EQ(reading.project->bookmarks(), (std::vector<std::pair<kernel::EventId, std::string>>{{3, "conforming"}}));
    EXPECT_EQ(reading.document->mesh().liveHexCount(), head.mesh.liveHexCount());
  }
  {
    RawDb db(path);
    EXPECT_EQ(db.column("PRAGMA user_version"), std::vector<std::string>{"2"});
  }
  {
    auto opened = Project::open(path);  // migrates
    EXPECT_EQ(opened.document->history().size(), 6u);
    opened.document->undo();
    opened.document->redo();
  }
  RawDb db(path);
  EXPECT_EQ(db.column("PRAGMA user_version"), std::vector<std::string>{"4"});
  EXPECT_EQ(db.column("SELECT count(*) FROM event_digests"), std::vector<std::string>{"6"});
  EXPECT_TRUE(Project::verify(path).problems.empty()) << joined(Project::verify(path).problems);
  // And from now on a change shows.
  db.exec("UPDATE events SET label = 'rewritten' WHERE id = 2");
  EXPECT_FALSE(Project::verify(path).problems.empty());
}

}  // namespace
}  // namespace hexforge::storage::test
