#include "project_open.hpp"

#include <system_error>

#include "hexforge/storage/project.hpp"
#include "project_schema.hpp"

namespace hexforge::storage::project_open {

namespace fs = std::filesystem;

namespace {

constexpr int kBusyTimeoutMs = 2000;

void setNoCheckpointOnClose(sql::Database& db, bool on) {
  int actual = -1;
  db.check(sqlite3_db_config(db.get(), SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, on ? 1 : 0, &actual), "no checkpoint on close");
}

}  // namespace

std::string describe(const sql::Error& error) {
  switch (error.code() & 0xFF) {
    case SQLITE_NOTADB: return "not a Hexforge project (not an SQLite database)";
    case SQLITE_CORRUPT: return std::string("damaged project file (SQLite: ") + error.what() + ")";
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return std::string("the project is in use by another program (SQLite: ") + error.what() + ")";
    case SQLITE_READONLY: return std::string("the project file is read-only (SQLite: ") + error.what() + ")";
    case SQLITE_FULL: return std::string("the disk is full (SQLite: ") + error.what() + ")";
    default: return std::string("SQLite: ") + error.what();
  }
}

void guarded(const fs::path& path, const std::function<void()>& fn) {
  try {
    fn();
  } catch (const ProjectError&) {
    throw;
  } catch (const sql::Error& e) {
    throw ProjectError(path.string(), 0, describe(e));
  } catch (const FileError& e) {
    throw ProjectError(e.file(), e.line(), e.problem());
  } catch (const std::bad_alloc&) {
    throw ProjectError(path.string(), 0, "out of memory");
  } catch (const std::exception& e) {
    throw ProjectError(path.string(), 0, e.what());
  }
}

Validated openValidated(const fs::path& path, Purpose purpose) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) throw ProjectError(name, 0, "no such project file");
  if (!fs::is_regular_file(status)) throw ProjectError(name, 0, "not a regular file");
  // SQLite would take an empty file for an empty database.
  if (fs::file_size(path, ec) == 0) throw ProjectError(name, 0, "empty file, not a Hexforge project");

  // A WAL with frames in it holds transactions of a session that crashed: closing the
  // last connection would fold them into the file, so a refused file keeps them where
  // they are. (An empty or absent WAL is left to SQLite, which then removes it safely.)
  const bool walHasFrames = fs::file_size(name + "-wal", ec) > 0 && !ec;

  Validated v;
  guarded(path, [&] {
    v.db = sql::Database(name, SQLITE_OPEN_READWRITE);
    v.db.harden();
    setNoCheckpointOnClose(v.db, walHasFrames);
    v.db.exec("PRAGMA query_only = ON");
    v.db.exec("PRAGMA cell_size_check = ON");  // notices damaged pages earlier
    v.version = schema::validate(v.db);
    // The OS may refuse writing; SQLite then silently opens read-only. Say so now rather
    // than at the first edit.
    if (purpose == Purpose::Edit && sqlite3_db_readonly(v.db.get(), "main") == 1)
      throw ProjectError(name, 0, "the project file is read-only (no write permission)");
  });
  return v;
}

void allowWrites(sql::Database& db) {
  db.exec("PRAGMA query_only = OFF");
  setNoCheckpointOnClose(db, false);
  sqlite3_busy_timeout(db.get(), kBusyTimeoutMs);
}

void useWal(sql::Database& db) {
  // One transaction per event: WAL with synchronous=NORMAL survives a crash of the
  // program (not of the OS between checkpoints) at a fraction of FULL's cost.
  sql::Statement mode(db.get(), "PRAGMA journal_mode = WAL");
  if (!mode.step() || mode.text(0) != "wal") throw sql::Error("cannot switch to WAL mode", SQLITE_ERROR);
  mode.reset();
  db.exec("PRAGMA synchronous = NORMAL");
  // A checkpoint of a big mesh passes through the WAL; do not keep the file that big.
  db.exec("PRAGMA journal_size_limit = 16777216");
}

sql::Database connectForAppending(const fs::path& path) {
  sql::Database db(path.string(), SQLITE_OPEN_READWRITE);
  db.harden();
  allowWrites(db);
  useWal(db);
  return db;
}

}  // namespace hexforge::storage::project_open
