// Project: the document's observer that keeps its SQLite file up to date (create, open,
// append in willCommit, saveAs, bookmarks). verify() is in project_verify.cpp.

#include "hexforge/storage/project.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include "hexforge/kernel/journal.hpp"
#include "hexforge/storage/creatable_path.hpp"
#include "hexforge/storage/protected_files.hpp"
#include "head_move_kinds.hpp"
#include "project_load.hpp"
#include "project_open.hpp"
#include "project_schema.hpp"
#include "project_write.hpp"
#include "publish_file.hpp"
#include "sqlite_db.hpp"
#include "writer_lock.hpp"

namespace hexforge::storage {

namespace fs = std::filesystem;
using kernel::EventId;

struct Project::Connection {
  // The lock is declared first so that it is released last, after SQLite closed the file.
  // An editing connection (it holds the lock) gets a writer; a reading one has none.
  Connection(WriterLock writerLock, sql::Database database)
      : lock(std::move(writerLock)), db(std::move(database)) {
    if (lock.held()) writer = std::make_unique<ProjectWriter>(db);
  }
  WriterLock lock;       // held by editing connections only
  sql::Database db;
  std::unique_ptr<ProjectWriter> writer;  // refers to db: Connection never moves (held by unique_ptr)
  FileIdentity wal;      // our "-wal" file, once it exists
  std::unique_ptr<ProtectedFile> guard;  // no writer of this process replaces the open project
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

void writeDocument(ProjectWriter& writer, const kernel::Document& document) {
  const kernel::History& history = document.history();
  for (EventId e = 0; e < history.size(); ++e) writer.writeEvent(history.event(e));
  const std::int64_t now = kernel::nowMs();
  for (EventId v : currentRedoVisits(history)) writer.writeHeadMove(v, headmove::kCreated, now);
}

constexpr int kWriterWaitMs = 2000;

// Elements a delta creates, moves and removes: what replaying it costs, in the same units
// as a state (its vertices and hexes).
std::size_t weightOf(const kernel::Delta& d) {
  return d.addedVertices.size() + d.moves.size() + d.killedHexes.size() + d.bornHexes.size();
}

}  // namespace

Project::Project(fs::path path, std::unique_ptr<Connection> connection, kernel::Document* document,
                 ProjectOptions options, bool readOnly)
    : path_(std::move(path)),
      connection_(std::move(connection)),
      document_(document),
      options_(options),
      readOnly_(readOnly) {
  connection_->guard = std::make_unique<ProtectedFile>(path_);
  if (!readOnly_) {
    project_open::guarded(path_, [&] {
      sql::Statement s(connection_->db.get(), "SELECT event FROM checkpoints ORDER BY event");
      while (s.step()) checkpointed_.push_back(EventId(s.integer(0)));
    });
  }
  document_->subscribe(this);
}

Project::~Project() {
  document_->unsubscribe(this);
  if (readOnly_) return;
  try {
    writeCheckpointIfDue();
  } catch (...) {
    // A checkpoint only makes opening faster; nothing is lost without it.
  }
  if (!connection_->lock.stillNamedBy(path_)) {
    // Renamed or replaced while open: fold our WAL into the file we opened (wherever it is
    // now), and leave nothing under a name that is no longer ours — another project may
    // live there already. Our "-wal" is removed only if it is still the one we made.
    try {
      connection_->db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    } catch (...) {
    }
    int actual = -1;
    sqlite3_db_config(connection_->db.get(), SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, &actual);
    const FileIdentity wal = connection_->wal;
    connection_.reset();
    if (wal.exists() && identityOf(path_.string() + "-wal") == wal) {
      ::unlink((path_.string() + "-wal").c_str());
      ::unlink((path_.string() + "-shm").c_str());
    }
    return;
  }
  // Closing the last connection checkpoints the WAL into the file and removes it.
  connection_.reset();
}

std::unique_ptr<Project> Project::create(const fs::path& path, kernel::Document& document, ProjectOptions options) {
  refuseExisting(path);
  requireCreatablePath(path);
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
        writeDocument(writer, document);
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
    WriterLock lock(path, kWriterWaitMs);
    connection = std::make_unique<Connection>(std::move(lock), project_open::connectForAppending(path));
    connection->writer->continueChain();
  });
  return std::unique_ptr<Project>(new Project(path, std::move(connection), &document, options, false));
}

Project::Opened Project::open(const fs::path& path, ProjectOptions options) {
  // The lock first: a writer still at work (or a window editing it) must not be read
  // half-way, and two editors must never share the file.
  WriterLock lock;
  project_open::guarded(path, [&] {
    if (!fs::is_regular_file(path)) return;  // openValidated names the problem
    lock = WriterLock(path, kWriterWaitMs);
  });
  auto validated = project_open::openValidated(path, project_open::Purpose::Edit);
  Opened opened;
  std::unique_ptr<Connection> connection;
  project_open::guarded(path, [&] {
    sql::Database& db = validated.db;
    {
      sql::ReadTransaction read(db);  // one snapshot: events, head moves and checkpoints agree
      opened.document = load::restore(db, load::read(db, validated.version));
    }
    // Only now, with the file known to be sound, is anything written to it.
    project_open::allowWrites(db);
    schema::migrate(db, validated.version);
    project_open::useWal(db);
    connection = std::make_unique<Connection>(std::move(lock), std::move(db));
    connection->writer->continueChain();
  });
  opened.project.reset(new Project(path, std::move(connection), opened.document.get(), options, false));
  return opened;
}

Project::Opened Project::openForReading(const fs::path& path) {
  auto validated = project_open::openValidated(path, project_open::Purpose::Inspect);
  Opened opened;
  std::unique_ptr<Connection> connection;
  project_open::guarded(path, [&] {
    sql::Database& db = validated.db;
    {
      sql::ReadTransaction read(db);
      opened.document = load::restore(db, load::read(db, validated.version));
    }
    connection = std::make_unique<Connection>(WriterLock(), std::move(db));
  });
  opened.project.reset(new Project(path, std::move(connection), opened.document.get(), {}, true));
  return opened;
}

Project::HistoryInfo Project::readHistory(const fs::path& path) {
  auto validated = project_open::openValidated(path, project_open::Purpose::Inspect);
  HistoryInfo info;
  project_open::guarded(path, [&] {
    sql::Database& db = validated.db;
    sql::ReadTransaction read(db);
    load::HistoryRows rows = load::readHistoryRows(db);
    const auto visits = load::redoVisits(rows.events, rows.headMoves);
    for (auto& e : rows.events) info.history.append(std::move(e));
    info.history.setHead(0);
    for (EventId v : visits) info.history.rememberVisit(v);
    info.history.setHead(rows.headMoves.back());
    if (validated.version >= 2) {
      sql::Statement s(db.get(), "SELECT event, name FROM bookmarks ORDER BY event");
      while (s.step()) {
        const std::int64_t event = s.integer(0);
        if (event >= 0 && info.history.contains(EventId(event))) info.bookmarks.emplace_back(EventId(event), s.text(1));
      }
    }
  });
  return info;
}

namespace {

// How long Save As waits for another writer of a project it is to replace.
constexpr int kReplaceWaitMs = 200;

bool isNonEmpty(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec) && fs::file_size(path, ec) > 0 && !ec;
}

// Folds an existing project's journal files (a crashed session's "-wal", a hot rollback
// "-journal") into it, so that none is left to be replayed into the file that replaces
// it. Throws ProjectError when some remain.
void foldJournals(const fs::path& target) {
  const std::string wal = target.string() + "-wal", journal = target.string() + "-journal";
  if (!isNonEmpty(wal) && !isNonEmpty(journal)) return;
  try {
    sql::Database db(target.string(), SQLITE_OPEN_READWRITE);
    db.harden();
    // The first read rolls a hot journal back; the checkpoint folds the WAL (a no-op
    // for a file not in WAL mode); closing the last connection removes both files.
    db.exec("SELECT count(*) FROM sqlite_master");
    db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    db.close();
  } catch (const std::exception& e) {
    throw ProjectError(target.string(), 0,
                       std::string("cannot replace it: its journal (a crashed session's changes) could not be folded "
                                   "in: ") + e.what());
  }
  for (const std::string& side : {wal, journal})
    if (isNonEmpty(side))
      throw ProjectError(target.string(), 0,
                         "cannot replace it: " + fs::path(side).filename().string() +
                             " beside it could not be folded in (another program is reading it?); it would be "
                             "read as part of the copy");
}

// An existing target of Save As from `project` (holding `projectLock`, or none when
// read-only): what the checks below refuse, else the target's writer lock, held until
// the copy has replaced it (so no other Hexforge starts editing it meanwhile).
WriterLock lockForReplacing(const fs::path& target, const fs::path& project, const WriterLock& projectLock) {
  const std::string name = target.string();
  std::error_code ec;
  if (identityOf(target) == identityOf(project) || projectLock.stillNamedBy(target))
    throw ProjectError(name, 0, "is the open project itself; every action is already saved in it");
  if (!fs::is_regular_file(fs::status(target, ec)))
    throw ProjectError(name, 0, "is not a regular file (a folder?); refusing to replace it");
  if (isProtected(target))
    throw ProjectError(name, 0, "is a file this program is using (an open project or an input); refusing to replace it");
  if (isNonEmpty(target)) {
    char header[16] = {};
    std::ifstream in(target, std::ios::binary);
    if (!in.read(header, sizeof header) || std::memcmp(header, "SQLite format 3", 16) != 0)
      throw ProjectError(name, 0, "is not a Hexforge project; refusing to replace it with one");
  }
  WriterLock lock;
  try {
    lock = WriterLock(target, kReplaceWaitMs);
  } catch (const ProjectError& e) {
    throw ProjectError(name, 0, "cannot replace it: " + e.problem());
  }
  foldJournals(target);
  return lock;
}

}  // namespace

void Project::saveAs(const fs::path& requested, SaveAsOptions options) const {
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(requested, ec));
  if (exists && !options.replaceExisting) refuseExisting(requested);
  // A link is followed: the file it names is replaced, as writeFileAtomically does.
  fs::path target = requested;
  if (exists && fs::is_symlink(fs::symlink_status(requested, ec))) {
    target = fs::canonical(requested, ec);
    if (ec) throw ProjectError(requested.string(), 0, "is a link to nothing; refusing to replace it");
  }
  requireCreatablePath(target);
  WriterLock lock;
  if (exists) lock = lockForReplacing(target, path_, connection_->lock);
  const fs::path scratch = scratchPathFor(target);
  removeScratch(scratch);
  try {
    project_open::guarded(target, [&] {
      sql::Database copy(scratch.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
      copy.harden();
      // One step: one read transaction on this project, so the copy is one state of it.
      sqlite3_backup* backup = sqlite3_backup_init(copy.get(), "main", connection_->db.get(), "main");
      if (!backup) throw sql::Error(sqlite3_errmsg(copy.get()), sqlite3_errcode(copy.get()));
      const int stepped = sqlite3_backup_step(backup, -1);
      const int finished = sqlite3_backup_finish(backup);
      if (stepped != SQLITE_DONE) throw sql::Error(std::string("backup: ") + sqlite3_errstr(stepped), stepped);
      copy.check(finished, "backup");
      copy.exec("PRAGMA journal_mode = WAL");
      copy.close();
      if (fs::exists(scratch.string() + "-wal", ec)) throw std::runtime_error("SQLite left a WAL file behind");
      if (!exists) return publishFile(scratch, target);
      // Replaced or renamed by someone else while we copied: that file is not the one
      // the user agreed to replace.
      if (!lock.stillNamedBy(target)) throw ProjectError(target.string(), 0, "changed while the copy was written; nothing replaced");
      publishReplacing(scratch, target);
    });
  } catch (...) {
    removeScratch(scratch);
    throw;
  }
}

void Project::requireWritable(const std::string& what) const {
  if (readOnly_)
    throw ProjectError(path_.string(), 0, "cannot record " + what + ": the project was opened for reading only");
  if (!connection_->lock.stillNamedBy(path_))
    throw ProjectError(path_.string(), 0,
                       "cannot record " + what +
                           ": the project file was moved, renamed or replaced since it was opened, so this path no "
                           "longer names it; the file it was keeps everything recorded before — reopen it where it is now");
}

void Project::setBookmark(EventId event, const std::string& name) {
  requireWritable("the bookmark");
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
  requireWritable(what);
  try {
    project_open::guarded(path_, [&] {
      if (applied && (change.steps.size() != 1 || !change.steps.front().forward))
        throw std::logic_error("an applied change must have exactly one forward step");
      sql::WriteTransaction tx(connection_->db);
      if (applied) connection_->writer->writeEvent(*change.steps.front().event);
      connection_->writer->writeHeadMove(change.to, headmove::of(change.kind), kernel::nowMs());
      // The path may have been renamed between the check above and the lock the
      // transaction took; committing now would write into a WAL no longer beside it.
      if (!connection_->lock.stillNamedBy(path_)) throw ProjectError(path_.string(), 0, "the project file was moved");
      tx.commit();
    });
  } catch (const ProjectError& e) {
    throw ProjectError(path_.string(), 0, "cannot record " + what + ": " + e.problem());
  }
  if (!connection_->wal.exists()) connection_->wal = identityOf(path_.string() + "-wal");
}

bool Project::checkpointDueAtHead() const {
  if (!options_.checkpoints) return false;
  const kernel::History& history = document_->history();
  const EventId head = history.head();
  if (head == 0 || std::binary_search(checkpointed_.begin(), checkpointed_.end(), head)) return false;
  // What opening at head replays on top of its base (the newest checkpoint on head's
  // path, or the root, itself a state): the deltas in between.
  std::size_t weight = 0, events = 0;
  for (EventId e = head; e != 0 && !std::binary_search(checkpointed_.begin(), checkpointed_.end(), e);
       e = history.event(e).parent) {
    weight += weightOf(history.event(e).delta);
    if (options_.checkpointMaxEvents && ++events >= options_.checkpointMaxEvents) return true;
  }
  const kernel::Mesh& mesh = document_->mesh();
  return weight >= mesh.vertexCount() + mesh.hexCount();
}

bool Project::writeCheckpointIfDue() {
  if (readOnly_ || !checkpointDueAtHead()) return false;
  const EventId head = document_->head();
  requireWritable("the checkpoint of event " + std::to_string(head));
  try {
    project_open::guarded(path_, [&] {
      sql::WriteTransaction tx(connection_->db);
      connection_->writer->writeCheckpoint(head, document_->mesh(), document_->dag());
      tx.commit();
    });
  } catch (const ProjectError& e) {
    throw ProjectError(path_.string(), 0, "cannot write the checkpoint of event " + std::to_string(head) + ": " +
                                              e.problem() + " (nothing is lost; opening replays the events instead)");
  }
  checkpointed_.insert(std::upper_bound(checkpointed_.begin(), checkpointed_.end(), head), head);
  return true;
}

void Project::finish() {
  if (readOnly_) return;
  requireWritable("the end of the session");
  try {
    writeCheckpointIfDue();
  } catch (const ProjectError&) {
    // Continue: folding the WAL matters more, and says what to keep if it fails too.
  }
  const std::string wal = path_.string() + "-wal";
  try {
    project_open::guarded(path_, [&] {
      sql::Statement s(connection_->db.get(), "PRAGMA wal_checkpoint(TRUNCATE)");
      if (!s.step()) throw std::runtime_error("the WAL checkpoint returned nothing");
      const bool busy = s.integer(0) != 0;
      s.reset();
      if (busy) throw std::runtime_error("another program is reading the project");
    });
  } catch (const ProjectError& e) {
    throw ProjectError(path_.string(), 0,
                       "the change is saved, but only in " + fs::path(wal).filename().string() +
                           " so far: folding it into the file failed (" + e.problem() + "); keep " +
                           fs::path(wal).filename().string() +
                           " beside the project — the next command that can (once there is room) folds it in");
  }
}

}  // namespace hexforge::storage
