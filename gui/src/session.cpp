#include "hexforge/gui/session.hpp"

#include "hexforge/kernel/journal.hpp"
#include "hexforge/storage/atomic_write.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include <QCoreApplication>
#include <QStandardPaths>
#include <QTimer>
#include <unistd.h>

#include "hexforge/kernel/grid.hpp"
#include "hexforge/storage/mesh_files.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

PickKind pickKindFor(const OperatorDeclaration& d) {
  if (d.accepts & (kSelectBoundaryFaces | kSelectFaces)) return PickKind::Face;
  if (d.accepts & kSelectHexes) return PickKind::Hex;
  if (d.accepts & kSelectEdges) return PickKind::Edge;
  if (d.accepts & kSelectVertices) return PickKind::Vertex;
  return PickKind::Face;
}

Session::Session(QObject* parent) : QObject(parent), host_(std::make_unique<plugins::PluginHost>(registry_)) {
  host_->loadDefault();
  poll_ = new QTimer(this);
  poll_->setInterval(30);
  connect(poll_, &QTimer::timeout, this, &Session::pollWorker);
  newUnitCube();
}

Session::~Session() {
  waitForWorker();
  scene_.reset();
  closeProject();
  if (document_) document_->unsubscribe(this);
}

bool Session::untouched() const {
  return unnamed_ && fromCube_ && document_ && document_->history().size() == 1 && project_ &&
         project_->bookmarks().empty();
}

void Session::closeProject() {
  const bool discard = untouched() && !unnamedPath_.empty();
  project_.reset();  // closes the connection first: its WAL is folded in or left beside it
  if (!discard) return;
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(unnamedPath_.string() + suffix, ignored);
}

std::filesystem::path Session::unnamedFolder() {
  if (const char* dir = std::getenv("HEXFORGE_UNNAMED_DIR"); dir && *dir) return dir;
  const QString data = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
  return std::filesystem::path(data.toStdString()) / "hexforge" / "unnamed";
}

std::unique_ptr<storage::Project> Session::createUnnamed(Document& document, std::filesystem::path& path) {
  const auto folder = unnamedFolder();
  std::filesystem::create_directories(folder);
  // Time + pid: two windows never share a file, and sorting by name sorts by age.
  path = folder / ("unnamed-" + std::to_string(nowMs()) + "-" + std::to_string(::getpid()) + ".hexf");
  return storage::Project::create(path, document);
}

void Session::replace(std::unique_ptr<Document> document, std::unique_ptr<storage::Project> project,
                      std::filesystem::path unnamedPath, bool fromCube) {
  waitForWorker();
  if (document_) emit aboutToReplace();
  scene_.reset();
  closeProject();
  if (document_) document_->unsubscribe(this);
  document_ = std::move(document);
  project_ = std::move(project);
  unnamed_ = !unnamedPath.empty();
  unnamedPath_ = std::move(unnamedPath);
  fromCube_ = fromCube;
  document_->subscribe(this);
  scene_ = std::make_unique<Scene>(document_->mesh());
  selection_ = {};
  hover_.reset();
  pending_.clear();
  emit documentReplaced();
  emit selectionChanged();
}

void Session::newUnitCube() {
  auto document = std::make_unique<Document>(makeGrid(1, 1, 1), "Unit cube");
  std::filesystem::path path;
  auto project = createUnnamed(*document, path);
  replace(std::move(document), std::move(project), std::move(path), true);
}

void Session::openProject(const std::filesystem::path& path) {
  // The project already open here: it is the one asked for (opening it twice would wait
  // for its own writer lock).
  std::error_code ec;
  if (project_ && std::filesystem::equivalent(path, project_->path(), ec)) return;
  auto opened = storage::Project::open(path);
  replace(std::move(opened.document), std::move(opened.project), {}, false);
}

void Session::requireIdle(const char* what) const {
  // While the worker owns the document nothing may read it or its project file.
  if (busy()) throw std::runtime_error(std::string(what) + ": wait until the running operator ends (or cancel it)");
}

void Session::saveProjectAs(const std::filesystem::path& path) {
  requireIdle("Save As");
  if (path.extension() != storage::kProjectExtension)
    throw std::invalid_argument("project files end in .hexf: " + path.string());
  // An existing file is replaced only once the copy is complete: copy beside it, then
  // rename over it, then drop the replaced file's journal files.
  std::filesystem::path scratch = path;
  scratch += ".saving.hexf";
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(scratch.string() + suffix, ignored);
  project_->saveAs(scratch);  // closes the copy: its journal is checkpointed into it
  std::filesystem::rename(scratch, path);
  // The replaced file's WAL and shared-memory files would be read as the new file's.
  for (const char* suffix : {"-wal", "-shm"}) std::filesystem::remove(path.string() + suffix, ignored);
  const auto oldUnnamed = unnamed_ ? unnamedPath_ : std::filesystem::path();
  openProject(path);
  // Its content now lives under the new name; nothing left to recover.
  if (!oldUnnamed.empty()) {
    std::error_code ignored;
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(oldUnnamed.string() + suffix, ignored);
  }
}

void Session::importMesh(const std::filesystem::path& path) {
  auto loaded = storage::loadMesh(path);
  auto document = std::make_unique<Document>(storage::compactSoup(loaded.mesh), "Import " + path.filename().string());
  std::filesystem::path unnamedPath;
  auto project = createUnnamed(*document, unnamedPath);
  replace(std::move(document), std::move(project), std::move(unnamedPath), false);
}

void Session::exportMesh(const std::filesystem::path& path) const {
  requireIdle("Export");
  storage::saveMesh(path, document_->mesh(), {.overwrite = true});
}

void Session::exportJournal(const std::filesystem::path& path) const {
  requireIdle("Export journal");
  const kernel::JournalOptions options{kernel::journalRootLine(document_->history().event(0)),
                                       project_ ? project_->bookmarks() : std::vector<std::pair<EventId, std::string>>{},
                                       false};
  storage::writeFileAtomically(path, kernel::formatJournal(document_->history(), registry_, options));
}

// ---- selection --------------------------------------------------------------------

void Session::setSelection(Selection selection) {
  selection_ = std::move(selection);
  scene_->setSelectedFaces(selection_.faces, selection_.hexes);
  emit selectionChanged();
}

namespace {

template <class T>
bool toggleIn(std::vector<T>& v, const T& x) {
  if (auto it = std::find(v.begin(), v.end(), x); it != v.end()) {
    v.erase(it);
    return false;
  }
  v.push_back(x);
  return true;
}

std::pair<VertexId, VertexId> edgeOf(const spatial::SurfaceHit& hit) {
  return {std::min(hit.edge.first, hit.edge.second), std::max(hit.edge.first, hit.edge.second)};
}

}  // namespace

void Session::toggle(const spatial::SurfaceHit& hit, PickKind kind) {
  Selection s = selection_;
  switch (kind) {
    case PickKind::Face: toggleIn(s.faces, hit.face); break;
    case PickKind::Hex: toggleIn(s.hexes, hit.face.hex); break;
    case PickKind::Edge: toggleIn(s.edges, edgeOf(hit)); break;
    case PickKind::Vertex: toggleIn(s.vertices, hit.vertex); break;
  }
  setSelection(std::move(s));
}

void Session::select(const spatial::SurfaceHit& hit, PickKind kind) {
  selection_ = {};
  toggle(hit, kind);
}

void Session::setHover(std::optional<spatial::SurfaceHit> hit) {
  const bool same = hit.has_value() == hover_.has_value() &&
                    (!hit || (hit->slot == hover_->slot && hit->edge == hover_->edge && hit->vertex == hover_->vertex));
  hover_ = std::move(hit);
  if (!same) emit hoverChanged();
}

void Session::setActiveOperator(const Operator* op) {
  active_ = op;
  emit activeOperatorChanged();
}

// ---- editing ----------------------------------------------------------------------

Selection Session::selectionFor(const OperatorDeclaration& d, bool withHover) const {
  Selection s;
  if (d.accepts & kSelectHexes) {
    s.hexes = selection_.hexes;
    // Faces picked for another operator name their hexes when this one wants hexes.
    if (!(d.accepts & (kSelectFaces | kSelectBoundaryFaces)))
      for (const auto& f : selection_.faces)
        if (std::find(s.hexes.begin(), s.hexes.end(), f.hex) == s.hexes.end()) s.hexes.push_back(f.hex);
  }
  if (d.accepts & (kSelectFaces | kSelectBoundaryFaces)) s.faces = selection_.faces;
  if (d.accepts & kSelectEdges) s.edges = selection_.edges;
  if (d.accepts & kSelectVertices) s.vertices = selection_.vertices;
  if (withHover && s.empty() && hover_ && d.accepts != kSelectNothing) {
    switch (pickKindFor(d)) {
      case PickKind::Face: s.faces = {hover_->face}; break;
      case PickKind::Hex: s.hexes = {hover_->face.hex}; break;
      case PickKind::Edge: s.edges = {edgeOf(*hover_)}; break;
      case PickKind::Vertex: s.vertices = {hover_->vertex}; break;
    }
  }
  return s;
}

bool Session::applyById(const std::string& id, std::string* error) {
  const Operator* op = registry_.find(id);
  if (!op) {
    if (error) *error = "operator " + id + " is not available (no plugin provides it)";
    return false;
  }
  return apply(*op, {}, error);
}

bool Session::apply(const Operator& op, const Parameters& parameters, std::string* error) {
  if (busy()) {
    if (error) *error = "another operator is still running";
    return false;
  }
  const Selection selection = selectionFor(op.declaration());
  const ApplyOptions base{.plugin = registry_.pluginOf(op)};
  if (document_->mesh().liveHexCount() >= asyncThreshold_) {
    workerProgress_ = std::make_unique<Progress>([this](double f, std::string_view) { workerFraction_ = f; });
    ApplyOptions options = base;
    options.progress = workerProgress_.get();
    startWorker([this, &op, parameters, selection, options] {
      return document_->apply(op, parameters, selection, options).label;
    });
    return true;
  }
  try {
    const auto result = document_->apply(op, parameters, selection, base);
    if (result.event == kNone) emit message(QString::fromStdString("Nothing changed: " + result.label), false);
    else emit message(QString::fromStdString(result.label), false);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    emit message(QString::fromStdString(e.what()), true);
    return false;
  }
  return true;
}

void Session::startWorker(std::function<std::string()> job) {
  workerError_.clear();
  workerLabel_.clear();
  workerFraction_ = 0;
  workerDone_ = false;
  workerRunning_ = true;
  worker_ = std::thread([this, job = std::move(job)] {
    try {
      workerLabel_ = job();
    } catch (const std::exception& e) {
      workerError_ = e.what();
    }
    workerDone_ = true;
  });
  emit busyChanged(true);
  poll_->start();
}

void Session::pollWorker() {
  emit progress(workerFraction_.load(), QString());
  if (!workerDone_) return;
  poll_->stop();
  worker_.join();
  workerRunning_ = false;
  catchUp();
  emit busyChanged(false);
  if (!workerError_.empty()) emit message(QString::fromStdString(workerError_), true);
  else emit message(QString::fromStdString(workerLabel_), false);
}

void Session::waitForWorker() {
  if (!worker_.joinable()) return;
  while (!workerDone_) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  pollWorker();
}

void Session::cancel() {
  if (busy() && workerProgress_) workerProgress_->cancel();
}

// Head moves on a big mesh go to the worker too: undoing a global refinement of a
// million hexes takes about as long as doing it. They cannot be cancelled.
void Session::moveHead(std::function<void()> move, const char* what) {
  if (document_->mesh().liveHexCount() < asyncThreshold_) {
    move();
    return;
  }
  workerProgress_.reset();
  startWorker([move = std::move(move), what] {
    move();
    return std::string(what);
  });
}

void Session::undo() {
  if (!canUndo()) return;
  moveHead([this] { document_->undo(); }, "Undone");
}

void Session::redo() {
  if (!canRedo()) return;
  moveHead([this] { document_->redo(); }, "Redone");
}

void Session::checkout(EventId event) {
  if (busy() || event == document_->head()) return;
  moveHead([this, event] { document_->checkout(event); }, "Checked out");
}

void Session::didChange(const Change& change) {
  for (const auto& step : change.steps) pending_.emplace_back(step.event->id, step.forward);
  if (!busy()) catchUp();  // on a worker thread the GUI thread catches up when it ends
}

void Session::catchUp() {
  if (pending_.empty()) return;
  std::vector<const Delta*> deltas;
  for (const auto& [id, forward] : pending_) deltas.push_back(&document_->history().event(id).delta);
  pending_.clear();
  selection_ = {};  // its elements may be gone or changed
  hover_.reset();
  scene_->update(deltas);
  scene_->setSelectedFaces({}, {});
  emit selectionChanged();
  emit hoverChanged();
  emit meshChanged();
}

}  // namespace hexforge::gui
