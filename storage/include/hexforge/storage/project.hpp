#pragma once
// Project files (.hexf): one SQLite database per project (DESIGN.md, "Storage").
//
// A Project is a DocumentObserver: in willCommit() it writes each new event, and each
// head move, in its own SQLite transaction (WAL, synchronous=NORMAL) before the change
// becomes final; if the write fails the document undoes the change. There is no "save":
// closing loses nothing. Opening restores the exact state and head of the last session
// from the newest checkpoint on the root→head path plus the deltas below it.
//
// Project files are untrusted input: opened with defensive settings (no extension
// loading, SQLITE_DBCONFIG_DEFENSIVE, trusted_schema off, unexpected schema objects such
// as triggers refused), every BLOB decoded with bounds checks, every id validated by
// applying deltas through the kernel's checks. A bad file gives a ProjectError naming
// the problem and is not modified.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hexforge/kernel/document.hpp"
#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage {

// 1: first layout; 2: adds `bookmarks`. Older files are migrated on open (in a copy-safe
// SQLite transaction); newer ones are refused.
inline constexpr int kProjectSchemaVersion = 2;
inline constexpr const char* kProjectExtension = ".hexf";

class ProjectError : public FileError {
 public:
  using FileError::FileError;
};

struct ProjectOptions {
  // A checkpoint (full mesh + DAG state) is written with an applied event whose depth is
  // a multiple of this (0: never), so opening replays at most this many deltas below the
  // newest checkpoint on the root→head path. The root event needs none: its delta is a
  // whole state and opens through the bulk build. See docs/projects.md.
  std::size_t checkpointInterval = 256;
};

class Project final : public kernel::DocumentObserver {
 public:
  // Creates `path` (refusing an existing file) holding every event of `document`, its
  // head and redo choices, and subscribes to it. The file is written as "<path>.part"
  // and renamed into place when complete. The document must outlive the project.
  static std::unique_ptr<Project> create(const std::filesystem::path& path, kernel::Document& document,
                                         ProjectOptions options = {});

  struct Opened {
    std::unique_ptr<kernel::Document> document;
    std::unique_ptr<Project> project;  // already subscribed to *document
  };
  static Opened open(const std::filesystem::path& path, ProjectOptions options = {});

  ~Project() override;
  Project(const Project&) = delete;
  Project& operator=(const Project&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Copies the whole project to a new file through SQLite's backup API (refuses an
  // existing file; written as "<target>.part", then renamed). This project keeps writing
  // to its own path.
  void saveAs(const std::filesystem::path& target) const;

  // Bookmarks: names for states, stored in the project (schema 2). An empty name removes
  // the bookmark. Throws ProjectError for an event the history does not have.
  void setBookmark(kernel::EventId event, const std::string& name);
  std::vector<std::pair<kernel::EventId, std::string>> bookmarks() const;

  void willCommit(const kernel::Change& change) override;

  struct VerifyReport {
    std::vector<std::string> problems;  // empty = the file is sound
    std::size_t events = 0;
    std::size_t checkpoints = 0;
    std::size_t headMoves = 0;
  };
  // SQLite integrity check + replay of every branch from the empty mesh (each delta
  // applied with the kernel's local checks), compared with every checkpoint and, at head,
  // with the state open() restores; invariants and DAG consistency at head. Never
  // throws for the file's content: a file that is missing or no project at all is one
  // problem line. Does not modify the file.
  static VerifyReport verify(const std::filesystem::path& path);

 private:
  struct Connection;  // the SQLite connection and its prepared statements
  Project(std::filesystem::path path, std::unique_ptr<Connection> connection, kernel::Document* document,
          ProjectOptions options);

  std::filesystem::path path_;
  std::unique_ptr<Connection> connection_;
  kernel::Document* document_;
  ProjectOptions options_;
};

}  // namespace hexforge::storage
