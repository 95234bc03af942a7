#pragma once
// The window's project file: the storage::Project the document records into, and the
// unnamed (temporary, recoverable) file a session starts in until Save As names it.
//
// It makes what New, Open, Import and Save As install — a document with its project —
// without touching any Qt object, so the Session can run that on its worker for big
// files; then the Session installs the result (install(), on the GUI thread). Export,
// the journal export and bookmarks go through it too: the GUI reaches the project file
// only here. It knows nothing of threads: the Session calls it only when the document is
// not in use elsewhere (Session::requireIdle, the background reader waited for).

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/registry.hpp"
#include "hexforge/storage/project.hpp"

namespace hexforge::gui {

class ProjectFiles {
 public:
  ProjectFiles() = default;
  ~ProjectFiles();  // closes the project (deleting an untouched one's file)
  ProjectFiles(const ProjectFiles&) = delete;
  ProjectFiles& operator=(const ProjectFiles&) = delete;

  // A document and the project it records into, made (on any thread) to be installed.
  struct Loaded {
    std::unique_ptr<kernel::Document> document;
    std::unique_ptr<storage::Project> project;  // subscribed to *document
    bool unnamed = false;
    std::filesystem::path unnamedPath;  // its file while unnamed
    bool fromCube = false;              // New's unit cube (not an import)
    // A Save As copy of the current project: an unnamed original has nothing left to
    // recover once the copy is installed, so its file goes then.
    bool copyOfCurrent = false;
  };
  // New: the unit cube in a new unnamed project.
  static Loaded unitCube();
  // Open: an existing project for editing (its writer lock taken).
  static Loaded open(const std::filesystem::path& path);
  // Import: a mesh file as the root of a new unnamed project.
  static Loaded import(const std::filesystem::path& path);
  // Save As: copies the current project to `path` (storage::Project::saveAs, replacing an
  // existing project there — the window's dialog asked — or refusing what must not be
  // replaced) and opens the copy. The current project is only read; until install()
  // it stays the one recorded into.
  Loaded saveAs(const std::filesystem::path& path) const;

  // Closes the current project (an untouched one's file deleted; an unnamed one's too
  // when `next` is its Save As copy), makes `next`'s current and hands back its document
  // for the Session to own. The old document must still exist: its project unsubscribes.
  std::unique_ptr<kernel::Document> install(Loaded next);
  // Closes the project for good (the Session's end), as install() would.
  void close();

  const storage::Project* project() const { return project_.get(); }
  bool unnamed() const { return unnamed_; }
  // An unnamed unit cube nobody edited: closing it deletes its file (it holds nothing
  // worth recovering, and would only crowd the recent sessions).
  bool untouched() const;
  // Folder of unnamed projects: $HEXFORGE_UNNAMED_DIR, else the per-user data folder.
  static std::filesystem::path unnamedFolder();

  // A due checkpoint and the WAL folded into the file (Project::finish); the error to
  // show, or "". writeCheckpointIfDue: the idle-time checkpoint (the reader's job);
  // throws as Project's does.
  std::string finish();
  bool writeCheckpointIfDue();

  // The mesh of `state` (head: the document's own, else Document::meshAt) to a mesh file,
  // replacing an export there (storage::saveMesh refuses to replace a project).
  static void exportMesh(const std::filesystem::path& path, const kernel::Document& document, kernel::EventId state,
                         const std::string& format = "");
  // The journal of the root→head path with the project's bookmarks (docs/journal.md).
  void exportJournal(const std::filesystem::path& path, const kernel::Document& document,
                     const kernel::Registry& registry) const;

  // Names of states (project bookmarks); an empty name removes one. Throws a message for
  // the user (no project, a bad name, an unknown event).
  void setBookmark(kernel::EventId event, const std::string& name);
  std::vector<std::pair<kernel::EventId, std::string>> bookmarks() const;

 private:
  static std::pair<std::unique_ptr<storage::Project>, std::filesystem::path> createUnnamed(kernel::Document& document);

  std::unique_ptr<storage::Project> project_;
  const kernel::Document* document_ = nullptr;  // the one project_ records (owned by the Session)
  std::filesystem::path unnamedPath_;  // the temporary file while unnamed
  bool unnamed_ = true;
  bool fromCube_ = false;
};

}  // namespace hexforge::gui
