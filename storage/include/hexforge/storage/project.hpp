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
#include "hexforge/kernel/registry.hpp"
#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage {

// 1: first layout; 2: adds `bookmarks`; 3: adds `event_digests` (a checksum chain over
// the events); 4: adds `blobs` (content-addressed payloads: target surfaces). Older files
// are migrated on open (in a copy-safe SQLite transaction); newer ones are refused.
inline constexpr int kProjectSchemaVersion = 4;
inline constexpr const char* kProjectExtension = ".hexf";

class ProjectError : public FileError {
 public:
  using FileError::FileError;
};

struct ProjectOptions {
  // Checkpoints (full mesh + DAG states) keep opening fast: one is due for head when the
  // deltas between it and the newest checkpoint on its path (or the root) outweigh the
  // state itself (elements counted: vertices and hexes created, moved, removed), or when
  // more than `checkpointMaxEvents` events lie between them (0: never by count). They
  // are written by writeCheckpointIfDue(), never inside an event's commit: the host calls
  // it when the user is not waiting (the CLI after reporting, the GUI when idle), and
  // closing the project does. See docs/projects.md.
  std::size_t checkpointMaxEvents = 4096;
  bool checkpoints = true;  // false: never (tests of the replay path)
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
  // For editing: takes the project's writer lock (another Hexforge editing it makes this
  // wait up to 2 s, then refuse) and needs the file and its folder writable.
  static Opened open(const std::filesystem::path& path, ProjectOptions options = {});
  // For reading (log, list, export, render, journals): no lock, works on read-only files,
  // folders and media and on a full disk, leaves nothing beside the file; the project
  // refuses every change (willCommit throws), so the document is for looking only.
  static Opened openForReading(const std::filesystem::path& path);

  // The event tree, head and bookmarks without any delta or mesh: what `log` needs, in
  // about the time it takes to read the event rows, whatever the mesh size.
  struct HistoryInfo {
    kernel::History history;  // events without deltas (no DAG operations either)
    std::vector<std::pair<kernel::EventId, std::string>> bookmarks;
  };
  static HistoryInfo readHistory(const std::filesystem::path& path);

  ~Project() override;
  Project(const Project&) = delete;
  Project& operator=(const Project&) = delete;

  const std::filesystem::path& path() const { return path_; }
  bool readOnly() const { return readOnly_; }

  // Writes the checkpoint of head if the policy says one is due (see ProjectOptions).
  // Returns whether it wrote one. Throws ProjectError when the write fails (nothing is
  // lost: a checkpoint only makes opening faster).
  bool writeCheckpointIfDue();

  // Ends an editing session the way a command ends: a due checkpoint, then the WAL folded
  // into the file and removed, so that the .hexf alone holds every event. Throws
  // ProjectError saying what to keep when that cannot be done (a full disk: the events
  // are safe in "<path>-wal", which must stay beside the file). The project stays usable.
  void finish();

  // Copies the whole project to `target` (Save As): one consistent snapshot through
  // SQLite's backup API — every event, head move, checkpoint and bookmark — written as
  // "<target>.part", switched to WAL, closed, fsynced and only then renamed into place,
  // so `target` is at every moment what it was or the whole copy, even across a crash
  // (which leaves at most the .part, removed by the next attempt). This project is only
  // read and keeps writing to its own path. Throws ProjectError naming the problem; the
  // target is then unchanged.
  //
  // An existing target is refused unless `replaceExisting` (the user confirmed it), and
  // even then when it is this project itself, a file this process has open (a project,
  // an input), a project another Hexforge has open for editing (its writer lock), a
  // folder or anything but a regular file, or a non-empty file that is no SQLite database
  // (not a project: never overwritten by one). A replaced project's WAL (a crashed
  // session's changes) is folded into it first, under its writer lock, so that no stale
  // "-wal" is left to be replayed into the copy; if that cannot be done it is refused.
  struct SaveAsOptions {
    bool replaceExisting = false;
  };
  void saveAs(const std::filesystem::path& target, SaveAsOptions options) const;
  void saveAs(const std::filesystem::path& target) const { saveAs(target, SaveAsOptions{}); }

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
  // With `operators` (the CLI's loaded plugins), every event whose operator is known also
  // has its parameters checked against the declaration (no unknown key, types and ranges,
  // nothing a default would change) and its selection against the kinds it accepts.
  static VerifyReport verify(const std::filesystem::path& path, const kernel::Registry* operators = nullptr);

 private:
  struct Connection;  // the SQLite connection and its prepared statements
  Project(std::filesystem::path path, std::unique_ptr<Connection> connection, kernel::Document* document,
          ProjectOptions options, bool readOnly);
  // Throws ProjectError when this connection may not write (read-only, or the path no
  // longer names the file it opened).
  void requireWritable(const std::string& what) const;
  bool checkpointDueAtHead() const;

  std::filesystem::path path_;
  std::unique_ptr<Connection> connection_;
  kernel::Document* document_;
  ProjectOptions options_;
  bool readOnly_ = false;
  std::vector<kernel::EventId> checkpointed_;  // events with a checkpoint in the file, ascending
};

}  // namespace hexforge::storage
