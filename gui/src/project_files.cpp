#include "hexforge/gui/project_files.hpp"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#include <QStandardPaths>
#include <QString>

#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/journal.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/mesh_files.hpp"

namespace hexforge::gui {

namespace fs = std::filesystem;
using namespace hexforge::kernel;

namespace {

// A project file and the journal files SQLite keeps beside it.
void removeProjectFiles(const fs::path& path) {
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix, ignored);
}

}  // namespace

ProjectFiles::~ProjectFiles() { close(); }

fs::path ProjectFiles::unnamedFolder() {
  if (const char* dir = std::getenv("HEXFORGE_UNNAMED_DIR"); dir && *dir) return dir;
  const QString data = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
  return fs::path(data.toStdString()) / "hexforge" / "unnamed";
}

std::pair<std::unique_ptr<storage::Project>, fs::path> ProjectFiles::createUnnamed(Document& document) {
  const auto folder = unnamedFolder();
  fs::create_directories(folder);
  // Time + pid: two windows never share a file, and sorting by name sorts by age.
  const auto path = folder / ("unnamed-" + std::to_string(nowMs()) + "-" + std::to_string(::getpid()) + ".hexf");
  auto project = storage::Project::create(path, document);
  return {std::move(project), path};
}

ProjectFiles::Loaded ProjectFiles::unitCube() {
  Loaded r{.document = std::make_unique<Document>(makeGrid(1, 1, 1), "Unit cube"), .unnamed = true, .fromCube = true};
  std::tie(r.project, r.unnamedPath) = createUnnamed(*r.document);
  return r;
}

ProjectFiles::Loaded ProjectFiles::open(const fs::path& path) {
  auto opened = storage::Project::open(path);
  return {.document = std::move(opened.document), .project = std::move(opened.project)};
}

ProjectFiles::Loaded ProjectFiles::import(const fs::path& path) {
  Loaded r{.document = std::make_unique<Document>(
                storage::documentFromFile(storage::loadMesh(path), "Import " + path.filename().string())),
           .unnamed = true};
  std::tie(r.project, r.unnamedPath) = createUnnamed(*r.document);
  return r;
}

ProjectFiles::Loaded ProjectFiles::saveAs(const fs::path& path) const {
  if (path.extension() != storage::kProjectExtension)
    throw std::invalid_argument("project files end in .hexf: " + path.string());
  if (!project_) throw std::runtime_error("no project to save");
  // The file dialog asked before replacing an existing file; storage still refuses the
  // open project itself, a file in use, another window's project and non-projects.
  project_->saveAs(path, {.replaceExisting = true});
  Loaded r = open(path);
  r.copyOfCurrent = true;
  return r;
}

std::unique_ptr<Document> ProjectFiles::install(Loaded next) {
  const bool discardUnnamed = next.copyOfCurrent && unnamed_;
  const fs::path oldUnnamed = unnamedPath_;
  close();
  if (discardUnnamed && !oldUnnamed.empty()) removeProjectFiles(oldUnnamed);  // its content lives on in the copy
  project_ = std::move(next.project);
  document_ = next.document.get();
  unnamed_ = next.unnamed;
  unnamedPath_ = next.unnamed ? std::move(next.unnamedPath) : fs::path();
  fromCube_ = next.fromCube;
  return std::move(next.document);
}

void ProjectFiles::close() {
  const bool discard = untouched() && !unnamedPath_.empty();
  project_.reset();  // closes the connection first: its WAL is folded in or left beside it
  if (discard) removeProjectFiles(unnamedPath_);
  document_ = nullptr;
}

bool ProjectFiles::untouched() const {
  return unnamed_ && fromCube_ && document_ && document_->history().size() == 1 && project_ &&
         project_->bookmarks().empty();
}

std::string ProjectFiles::finish() {
  if (!project_) return {};
  try {
    project_->finish();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

bool ProjectFiles::writeCheckpointIfDue() { return project_ && project_->writeCheckpointIfDue(); }

void ProjectFiles::exportMesh(const fs::path& path, const Document& document, EventId state) {
  if (state == document.head() && !document.previewing()) {
    storage::saveMesh(path, storage::exportedMesh(document.mesh(), document.state()), {.overwrite = true});
    return;
  }
  storage::saveMesh(path, storage::exportedMesh(document.meshAt(state), document.stateAt(state)), {.overwrite = true});
}

void ProjectFiles::exportJournal(const fs::path& path, const Document& document, const Registry& registry) const {
  const JournalOptions options{.rootLine = journalRootLine(document.history().event(0)), .bookmarks = bookmarks()};
  storage::writeFileAtomically(path, formatJournal(document.history(), registry, options));
}

void ProjectFiles::setBookmark(EventId event, const std::string& name) {
  if (!project_) throw std::runtime_error("no project to store the name in");
  project_->setBookmark(event, name);
}

std::vector<std::pair<EventId, std::string>> ProjectFiles::bookmarks() const {
  return project_ ? project_->bookmarks() : std::vector<std::pair<EventId, std::string>>{};
}

}  // namespace hexforge::gui
