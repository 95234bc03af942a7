// Project: the document's observer that keeps its SQLite file up to date (create, open,
// append in willCommit, saveAs, bookmarks). verify() is in project_verify.cpp.

#include "hexforge/storage/project.hpp"

#include <algorithm>
#include <system_error>

#include "hexforge/kernel/journal.hpp"
#include "head_move_kinds.hpp"
#include "project_load.hpp"
#include "project_open.hpp"
#include "project_schema.hpp"
#include "project_write.hpp"
#include "publish_file.hpp"
#include "sqlite_db.hpp"

namespace hexforge::storage {

namespace fs = std::filesystem;
using kernel::EventId;

struct Project::Connection {
  explicit Connection(sql::Database database) : db(std::move(database)), writer(db) {}
  sql::Database db;
  ProjectWriter writer;  // refers to db: Connection never moves (held by unique_ptr)
};

namespace {

void refuseExisting(const fs::path& path) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec)))
    throw ProjectError(path.string(), 0, "already exists (a project is never overwritten)");
}

// Head moves that make redo follow, after reopening, the children it follows in
// `history` now: one per branch point, deepest first, each to the end of the chain of
// redo choices below it; then head (see load::redoVisits, which reads them back).
std::vector<EventId> currentRedoVisits(const kernel::History& history) {
  std::vector<EventId> branchPoints;
  for (EventId e = 0; e < history.size(); ++e)
    if (history.children(e).size() > 1) branchPoints.push_back(e);
  std::stable_sort(branchPoints.begin(), branchPoints.end(),
                   [&](EventId a, EventId b) { return history.depth(a) > history.depth(b); });
  std::vector<EventId> visits;
  for (EventId p : branchPoints) {
    EventId x = p;
    while (history.redoTarget(x) != kernel::kNone) x = history.redoTarget(x);
    visits.push_back(x);
  }
  visits.push_back(history.head());
  return visits;
}

void writeDocument(ProjectWriter& writer, const kernel::Document& document, const ProjectOptions& options) {
  const kernel::History& history = document.history();
  for (EventId e = 0; e < history.size(); ++e) writer.writeEvent(history.event(e));
  // Only the head's state is at hand; it gets a checkpoint when opening would otherwise
  // replay a full interval or more. Other branches replay from their nearest one.
  const EventId head = history.head();
  if (options.checkpointInterval > 0 && head != 0 && history.depth(head) >= options.checkpointInterval)
    writer.writeCheckpoint(head, document.mesh(), document.dag());
  const std::int64_t now = kernel::nowMs();
  for (EventId v : currentRedoVisits(history)) writer.writeHeadMove(v, headmove::kCreated, now);
}

}  // namespace

Project::Project(fs::path path, std::unique_ptr<Connection> connection, kernel::Document* document,
                 ProjectOptions options)
    : path_(std::move(path)), connection_(std::move(connection)), document_(document), options_(options) {
  document_->subscribe(this);
}

Project::~Project() {
  document_->unsubscribe(this);
  // Closing the last connection checkpoints the WAL into the file and removes it.
  connection_.reset();
}

std::unique_ptr<Project> Project::create(const fs::path& path, kernel::Document& document, ProjectOptions options) {
  refuseExisting(path);
  const fs::path scratch = scratchPathFor(path);
  removeScratch(scratch);
  try {
    project_open::guarded(path, [&] {
      sql::Database db(scratch.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
      db.harden();
      // The scratch file is published by a rename only once complete, and discarded
      // after a crash: it needs no journal and no syncs until then.
      db.exec("PRAGMA journal_mode = OFF");
      db.exec("PRAGMA synchronous = OFF");
      {
        sql::WriteTransaction tx(db);
        schema::create(db, HEXFORGE_VERSION, kernel::nowMs());
        ProjectWriter writer(db);
        writeDocument(writer, document, options);
        tx.commit();
      }
      db.exec("PRAGMA journal_mode = WAL");  // recorded in the header: the file opens in WAL mode
      db.close();
      std::error_code ec;
      if (fs::exists(scratch.string() + "-wal", ec)) throw std::runtime_error("SQLite left a WAL file behind");
      publishFile(scratch, path);
    });
  } catch (...) {
    removeScratch(scratch);
    throw;
  }
  std::unique_ptr<Connection> connection;
  project_open::guarded(path, [&] {
    connection = std::make_unique<Connection>(project_open::connectForAppending(path));
  });
  return std::unique_ptr<Project>(new Project(path, std::move(connection), &document, options));
}

Project::Opened Project::open(const fs::path& path, ProjectOptions options) {
  auto validated = project_open::openValidated(path, project_open::Purpose::Edit);
  Opened opened;
  std::unique_ptr<Connection> connection;
  project_open::guarded(path, [&] {
    sql::Database& db = validated.db;
    opened.document = load::restore(db, load::read(db));
    // Only now, with the file known to be sound, is anything written to it.
    project_open::allowWrites(db);
    schema::migrate(db, validated.version);
    project_open::useWal(db);
    connection = std::make_unique<Connection>(std::move(db));
  });
  opened.project.reset(new Project(path, std::move(connection), opened.document.get(), options));
  return opened;
}

void Project::saveAs(const fs::path& target) const {
  refuseExisting(target);
  const fs::path scratch = scratchPathFor(target);
  removeScratch(scratch);
  try {
    project_open::guarded(target, [&] {
      sql::Database copy(scratch.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
      copy.harden();
      sqlite3_backup* backup = sqlite3_backup_init(copy.get(), "main", connection_->db.get(), "main");
      if (!backup) throw sql::Error(sqlite3_errmsg(copy.get()), sqlite3_errcode(copy.get()));
      const int stepped = sqlite3_backup_step(backup, -1);
      const int finished = sqlite3_backup_finish(backup);
      if (stepped != SQLITE_DONE) throw sql::Error(std::string("backup: ") + sqlite3_errstr(stepped), stepped);
      copy.check(finished, "backup");
      copy.exec("PRAGMA journal_mode = WAL");
      copy.close();
      publishFile(scratch, target);
    });
  } catch (...) {
    removeScratch(scratch);
    throw;
  }
}

void Project::setBookmark(EventId event, const std::string& name) {
  if (!document_->history().contains(event))
    throw ProjectError(path_.string(), 0, "cannot bookmark event " + std::to_string(event) + ": no such event");
  if (!name.empty())
    if (const auto problem = kernel::bookmarkNameProblem(name)) throw ProjectError(path_.string(), 0, *problem);
  project_open::guarded(path_, [&] {
    sql::Statement s(connection_->db.get(), name.empty() ? "DELETE FROM bookmarks WHERE event = ?1"
                                                         : "INSERT OR REPLACE INTO bookmarks(event, name) VALUES(?1, ?2)");
    s.bind(1, event);
    if (!name.empty()) s.bindText(2, name);
    s.run();
  });
}

std::vector<std::pair<EventId, std::string>> Project::bookmarks() const {
  std::vector<std::pair<EventId, std::string>> out;
  project_open::guarded(path_, [&] {
    sql::Statement s(connection_->db.get(), "SELECT event, name FROM bookmarks ORDER BY event");
    while (s.step()) {
      // setBookmark only names events of this history; a row naming anything else came
      // from elsewhere and names nothing.
      const std::int64_t event = s.integer(0);
      if (event >= 0 && document_->history().contains(EventId(event))) out.emplace_back(EventId(event), s.text(1));
    }
  });
  return out;
}

void Project::willCommit(const kernel::Change& change) {
  const bool applied = change.kind == kernel::ChangeKind::Applied;
  const std::string what = applied ? "event " + std::to_string(change.to) : "the move to event " + std::to_string(change.to);
  try {
    project_open::guarded(path_, [&] {
      if (applied && (change.steps.size() != 1 || !change.steps.front().forward))
        throw std::logic_error("an applied change must have exactly one forward step");
      sql::WriteTransaction tx(connection_->db);
      if (applied) {
        const kernel::Event& event = *change.steps.front().event;
        connection_->writer.writeEvent(event);
        if (checkpointDue(document_->history().depth(event.id), options_.checkpointInterval))
          connection_->writer.writeCheckpoint(event.id, document_->mesh(), document_->dag());
      }
      connection_->writer.writeHeadMove(change.to, headmove::of(change.kind), kernel::nowMs());
      tx.commit();
    });
  } catch (const ProjectError& e) {
    throw ProjectError(path_.string(), 0, "cannot record " + what + ": " + e.problem());
  }
}

}  // namespace hexforge::storage
