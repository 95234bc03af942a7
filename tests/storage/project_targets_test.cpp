// Targets in project files (schema 4): the triangles stored once in table `blobs`, found
// again by digest when the project opens, checked against that digest, and a schema-3
// file (no blobs table) migrated to hold them.

#include <gtest/gtest.h>

#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/targets.hpp"
#include "hexforge/storage/blobs.hpp"
#include "hexforge/storage/project.hpp"
#include "project_support.hpp"
#include "target_shapes.hpp"

namespace hexforge::storage::test {
namespace {

using namespace hexforge::kernel;

// What core.target-add does, without the operator plugin (storage tests link no operators).
class AddTargetOp final : public Operator {
 public:
  AddTargetOp() {
    decl_.id = "test.target-add";
    decl_.label = "Add target";
    decl_.parameters.push_back({.name = "name", .type = ParamType::String, .defaultValue = std::string("t")});
  }
  const OperatorDeclaration& declaration() const override { return decl_; }
  OperatorResult run(const OperatorInput& in, Transaction& tx) const override {
    addTarget(tx, std::get<std::string>(in.parameters.at("name")), in.file("file"));
    return {"Add target"};
  }

 private:
  OperatorDeclaration decl_;
};

const AddTargetOp kAddTarget;

void add(kernel::Document& doc, const std::string& name, const kernel::TriangleSurface& surface) {
  doc.apply(kAddTarget, {{"name", name}}, {}, {.plugin = "test@0", .timeMs = 0, .files = {{"file", triangleSurfaceBlob(surface)}}});
}

std::unique_ptr<kernel::Document> unitCube() {
  return std::make_unique<kernel::Document>(kernel::makeGrid(1, 1, 1), "cube", 0);
}

TEST(ProjectTargets, StoredOnceAndOpenedAsTheyWere) {
  ScratchDir dir;
  const auto path = dir / "targets.hexf";
  const auto sphere = hexforge::test::icosphere(1, 2);
  kernel::DocumentState state;
  {
    auto doc = unitCube();
    auto project = Project::create(path, *doc);
    add(*doc, "a", sphere);
    add(*doc, "b", sphere);                             // the same triangles again
    add(*doc, "c", hexforge::test::icosphere(1, 1));
    state = doc->state();
    project->finish();
  }
  {
    RawDb db(path);
    EXPECT_EQ(db.column("SELECT count(*) FROM blobs"), std::vector<std::string>{"2"});
    EXPECT_EQ(db.column("SELECT kind FROM blobs LIMIT 1"), std::vector<std::string>{"triangle-surface"});
  }
  EXPECT_TRUE(Project::verify(path).problems.empty()) << joined(Project::verify(path).problems);
  auto opened = Project::open(path);
  EXPECT_TRUE(opened.document->state() == state);
  ASSERT_EQ(opened.document->state().targets().size(), 3u);
  EXPECT_EQ(*opened.document->state().targets()[0].surface, sphere);
  opened.document->undo();
  opened.document->undo();
  EXPECT_EQ(opened.document->state().targets().size(), 1u);
}

TEST(ProjectTargets, ADamagedOrMissingBlobIsRefusedByName) {
  ScratchDir dir;
  const auto path = dir / "t.hexf";
  {
    auto doc = unitCube();
    auto project = Project::create(path, *doc);
    add(*doc, "a", hexforge::test::icosphere(1, 1));
    project->finish();
  }
  const auto damaged = dir / "damaged.hexf";
  std::filesystem::copy_file(path, damaged);
  {
    RawDb db(damaged);
    db.exec("UPDATE blobs SET data = CAST(zeroblob(length(data)) AS BLOB)");
  }
  EXPECT_THROW(
      {
        try {
          Project::openForReading(damaged);
        } catch (const ProjectError& e) {
          EXPECT_NE(std::string(e.what()).find("is damaged: its bytes do not have its digest"), std::string::npos)
              << e.what();
          throw;
        }
      },
      ProjectError);
  const auto missing = dir / "missing.hexf";
  std::filesystem::copy_file(path, missing);
  {
    RawDb db(missing);
    db.exec("DELETE FROM blobs");
  }
  EXPECT_THROW(
      {
        try {
          Project::openForReading(missing);
        } catch (const ProjectError& e) {
          EXPECT_NE(std::string(e.what()).find("event 1"), std::string::npos) << e.what();
          EXPECT_NE(std::string(e.what()).find("which the project does not hold"), std::string::npos) << e.what();
          throw;
        }
      },
      ProjectError);
  EXPECT_FALSE(Project::verify(missing).problems.empty());
  // A stray row (no event brings it) and a damaged one: verify names both.
  const auto stray = dir / "stray.hexf";
  std::filesystem::copy_file(path, stray);
  {
    RawDb db(stray);
    db.exec("INSERT INTO blobs(digest, kind, data) VALUES(zeroblob(32), 'triangle-surface', x'00')");
  }
  const auto problems = joined(Project::verify(stray).problems);
  EXPECT_NE(problems.find("blob 0000000000000000000000000000000000000000000000000000000000000000 is damaged"),
            std::string::npos)
      << problems;
  EXPECT_NE(problems.find("is referred to by no event"), std::string::npos) << problems;
}

// Schema 3 is schema 4 without table `blobs`: such a file opens for reading unchanged,
// and opened for editing gains the table and can hold targets.
TEST(ProjectTargets, ASchema3FileMigratesAndThenHoldsTargets) {
  ScratchDir dir;
  const auto path = dir / "old.hexf";
  {
    auto doc = unitCube();
    auto project = Project::create(path, *doc);
    project->finish();
  }
  {
    RawDb db(path);
    db.exec("DROP TABLE blobs; UPDATE meta SET value = '3' WHERE key = 'schema_version'; PRAGMA user_version = 3");
  }
  EXPECT_TRUE(Project::verify(path).problems.empty()) << joined(Project::verify(path).problems);
  {
    auto reading = Project::openForReading(path);
    EXPECT_EQ(reading.document->history().size(), 1u);
  }
  {
    RawDb db(path);
    EXPECT_EQ(db.column("PRAGMA user_version"), std::vector<std::string>{"3"});
  }
  {
    auto opened = Project::open(path);
    add(*opened.document, "a", hexforge::test::icosphere(1, 1));
    opened.project->finish();
  }
  RawDb db(path);
  EXPECT_EQ(db.column("PRAGMA user_version"), std::vector<std::string>{"4"});
  EXPECT_EQ(db.column("SELECT count(*) FROM blobs"), std::vector<std::string>{"1"});
  EXPECT_TRUE(Project::verify(path).problems.empty()) << joined(Project::verify(path).problems);
  EXPECT_EQ(Project::openForReading(path).document->state().targets().size(), 1u);
}

}  // namespace
}  // namespace hexforge::storage::test
