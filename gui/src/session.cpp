#include "hexforge/gui/session.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <QCoreApplication>
#include <QMetaObject>
#include <QTimer>

namespace hexforge::gui {

using namespace hexforge::kernel;

namespace {

// Elements a delta touches: what replaying it costs the mesh and the scene.
std::size_t deltaWork(const Delta& d) {
  return d.addedVertices.size() + d.moves.size() + d.killedHexes.size() + d.bornHexes.size();
}

std::uintmax_t fileSize(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return ec ? 0 : size;
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

QString fileName(const std::filesystem::path& path) { return QString::fromStdString(path.filename().string()); }

// Meshes from which closing the old project (its checkpoint) or exporting goes to the worker.
constexpr std::size_t kBigMeshHexes = 50000;

}  // namespace

Session::Session(QObject* parent) : QObject(parent), host_(std::make_unique<plugins::PluginHost>(registry_)) {
  host_->loadDefault();
  selection_ = new SelectionModel(this);
  runner_ = new OperatorRunner(*this);
  // The Scene's highlight first, then whoever listens to the Session.
  connect(selection_, &SelectionModel::selectionChanged, this, [this] {
    if (scene_) scene_->setSelectedFaces(selection().faces, selection().hexes);
    emit selectionChanged();
  });
  connect(selection_, &SelectionModel::hoverChanged, this, &Session::hoverChanged);
  connect(selection_, &SelectionModel::activeOperatorChanged, this, &Session::activeOperatorChanged);
  poll_ = new QTimer(this);
  poll_->setInterval(30);
  connect(poll_, &QTimer::timeout, this, &Session::pollWorker);
  reader_ = new BackgroundReader(this);
  connect(reader_, &BackgroundReader::becameIdle, this, &Session::runDeferred);
  idleTimer_ = new QTimer(this);
  idleTimer_->setSingleShot(true);
  idleTimer_->setInterval(0);  // "when the event loop has nothing else to do"
  connect(idleTimer_, &QTimer::timeout, this, &Session::idleWork);
  newUnitCube();
}

Session::~Session() {
  // Changes still waiting for the reader are dropped with the window; the reader's own
  // jobs end before the document they read goes.
  deferred_.clear();
  disconnect(reader_, nullptr, this, nullptr);
  finish();
  delete reader_;
  reader_ = nullptr;
  scene_.reset();
  files_.close();
  if (document_) document_->unsubscribe(this);
}

std::string Session::finish() {
  waitForWorker();
  reader_->wait();
  return files_.finish();
}

void Session::replace(ProjectFiles::Loaded loaded, std::unique_ptr<Scene> scene) {
  // Changes still deferred were asked for on the old document: its selections name its
  // elements, not the new one's.
  deferred_.clear();
  waitForWorker();
  reader_->wait();  // its jobs read the old document
  if (document_) emit aboutToReplace();  // the window records the session it leaves
  scene_.reset();
  // The old project closes while its document still exists (it unsubscribes from it).
  std::unique_ptr<Document> document = files_.install(std::move(loaded));
  if (document_) document_->unsubscribe(this);
  document_ = std::move(document);
  ++serial_;
  document_->subscribe(this);
  scene_ = scene ? std::move(scene) : std::make_unique<Scene>(document_->mesh());
  installTint();
  selection_->replaceQuietly({});
  selection_->resetHoverQuietly();
  pending_.clear();
  emit documentReplaced();
  emit selectionChanged();
  emit statisticsChanged();
  scheduleIdleWork();
}

void Session::replaceWith(bool big, const QString& title, const QString& done,
                          std::function<ProjectFiles::Loaded()> make) {
  if (busy()) throw std::runtime_error(title.toStdString() + ": wait until the running operator ends (or cancel it)");
  runner_->cancelPreview();  // a preview is never written: the project closes on head's state
  reader_->wait();
  if (!big) {
    if (const std::string error = files_.finish(); !error.empty()) emit message(QString::fromStdString(error), true);
    replace(make());
    return;
  }
  workerProgress_.reset();
  startWorker(title, [this, make = std::move(make), done = done.toStdString()] {
    // The worker owns the document now: the old project's checkpoint is written here, not
    // when it is destroyed on the GUI thread.
    const std::string finishError = files_.finish();
    auto loaded = std::make_shared<ProjectFiles::Loaded>(make());
    // The new scene (surface, vertex data, BVH) is built here too, on the new mesh.
    auto scene = std::make_shared<std::unique_ptr<Scene>>(std::make_unique<Scene>(loaded->document->mesh()));
    (*scene)->bvh().commit();
    std::string label = finishError.empty() ? done : finishError;
    return WorkerResult{label, [this, loaded, scene] { replace(std::move(*loaded), std::move(*scene)); }};
  });
}

void Session::newUnitCube() {
  const bool big = document_ && document_->mesh().liveHexCount() >= kBigMeshHexes;
  replaceWith(big, tr("Closing the project …"), tr("New project: the unit cube"), &ProjectFiles::unitCube);
}

void Session::openProject(const std::filesystem::path& path) {
  // The project already open here: it is the one asked for (opening it twice would wait
  // for its own writer lock).
  std::error_code ec;
  if (project() && std::filesystem::equivalent(path, project()->path(), ec)) return;
  replaceWith(fileSize(path) >= fileThreshold_, tr("Opening %1 …").arg(fileName(path)),
              tr("Opened %1").arg(fileName(path)), [path] { return ProjectFiles::open(path); });
}

void Session::requireIdle(const char* what) const {
  // While the worker owns the document nothing may read it or its project file.
  if (busy()) throw std::runtime_error(std::string(what) + ": wait until the running operator ends (or cancel it)");
}

void Session::saveProjectAs(const std::filesystem::path& path) {
  requireIdle("Save As");
  if (path.extension() != storage::kProjectExtension)
    throw std::invalid_argument("project files end in .hexf: " + path.string());
  const bool big = fileSize(project()->path()) >= fileThreshold_;
  // Copied on the worker (for a big file) while the document is its: nothing writes the
  // project meanwhile, so the copy is of the state on screen.
  replaceWith(big, tr("Saving as %1 …").arg(fileName(path)), tr("Saved as %1").arg(fileName(path)),
              [this, path] { return files_.saveAs(path); });
}

void Session::importMesh(const std::filesystem::path& path) {
  replaceWith(fileSize(path) >= fileThreshold_, tr("Importing %1 …").arg(fileName(path)),
              tr("Imported %1").arg(fileName(path)), [path] { return ProjectFiles::import(path); });
}

void Session::exportMesh(const std::filesystem::path& path, EventId state) {
  requireIdle("Export");
  runner_->cancelPreview();  // what is exported is head's state
  reader_->wait();
  if (state == kNone) state = document_->head();
  // Another state costs what meshAt replays besides the mesh written; both by elements.
  const std::size_t replay = state == document_->head() ? 0 : document_->planMeshAt(state).deltaElements;
  if (document_->mesh().liveHexCount() < kBigMeshHexes && replay < asyncThreshold()) {
    ProjectFiles::exportMesh(path, *document_, state);
    return;
  }
  workerProgress_.reset();
  startWorker(tr("Exporting %1 …").arg(fileName(path)), [this, path, state] {
    ProjectFiles::exportMesh(path, *document_, state);
    return WorkerResult{"Exported " + path.filename().string(), {}};
  });
}

void Session::exportJournal(const std::filesystem::path& path) const {
  requireIdle("Export journal");
  reader_->wait();  // the bookmarks come from the connection a checkpoint may be writing on
  files_.exportJournal(path, *document_, registry_);
}

void Session::setBookmark(EventId event, const std::string& name) {
  // The project's connection is the worker's while it writes an event, the reader's
  // while it writes a checkpoint.
  requireIdle("Naming a state");
  reader_->wait();
  files_.setBookmark(event, name);
}

std::vector<std::pair<EventId, std::string>> Session::bookmarks() const {
  if (busy()) return {};
  reader_->wait();
  return files_.bookmarks();
}

// ---- editing ----------------------------------------------------------------------

bool Session::applyById(const std::string& id, std::string* error) {
  const Operator* op = registry_.find(id);
  if (!op) {
    if (error) *error = "operator " + id + " is not available (no plugin provides it)";
    return false;
  }
  return apply(*op, {}, error);
}

bool Session::whenReaderIdle(std::function<void()> change) {
  if (reader_->idle() && deferred_.empty()) {
    change();
    return true;
  }
  deferred_.push_back(std::move(change));
  return true;
}

void Session::runDeferred() {
  // In order; one that starts the worker leaves the rest for when it ends.
  while (!deferred_.empty() && !busy() && reader_->idle()) {
    auto change = std::move(deferred_.front());
    deferred_.erase(deferred_.begin());
    change();
  }
}

void Session::startWorker(QString title, std::function<WorkerResult()> job) {
  workerError_.clear();
  workerLabel_.clear();
  workerThen_ = nullptr;
  workerTitle_ = std::move(title);
  workerFraction_ = 0;
  workerDone_ = false;
  workerRunning_ = true;
  const spatial::Clip clip = scene_->surface().clip();
  stages_ = {};
  stages_.onWorker = true;
  worker_ = std::thread([this, job = std::move(job), clip] {
    try {
      const auto t0 = std::chrono::steady_clock::now();
      WorkerResult result = job();
      stages_.operatorMs = msSince(t0);
      workerLabel_ = std::move(result.label);
      workerThen_ = std::move(result.then);
      // A change touching much of the mesh: the scene is rebuilt here rather than
      // patched on the GUI thread (Scene::wantsRebuild).
      std::vector<const Delta*> deltas;
      for (const auto& [id, forward] : pending_) deltas.push_back(&document_->history().event(id).delta);
      if (!deltas.empty() && Scene::wantsRebuild(document_->mesh(), deltas)) {
        const auto t1 = std::chrono::steady_clock::now();
        rebuiltScene_ = std::make_unique<Scene>(document_->mesh(), clip);
        stages_.sceneMs = msSince(t1);
        const auto t2 = std::chrono::steady_clock::now();
        rebuiltScene_->bvh().commit();
        stages_.bvhMs = msSince(t2);
      }
    } catch (const std::exception& e) {
      workerError_ = e.what();
    }
    workerDone_ = true;
    // At once, not at the next poll: the result shows as soon as it exists.
    QMetaObject::invokeMethod(this, [this] { pollWorker(); }, Qt::QueuedConnection);
  });
  emit busyChanged(true);
  poll_->start();
}

void Session::pollWorker() {
  if (!workerRunning_) return;
  emit progress(workerFraction_.load(), QString());
  if (!workerDone_) return;
  poll_->stop();
  worker_.join();
  workerRunning_ = false;
  // A scene rebuilt on the worker already shows the new state (a clip moved meanwhile is
  // applied by the viewport after busyChanged).
  const bool rebuilt = rebuiltScene_ != nullptr;
  if (rebuilt) {
    scene_ = std::move(rebuiltScene_);
    installTint();
  }
  catchUp(rebuilt);
  if (auto then = std::move(workerThen_)) {
    workerThen_ = nullptr;
    try {
      then();
    } catch (const std::exception& e) {
      workerError_ = e.what();
    }
  }
  emit busyChanged(false);
  if (!workerError_.empty()) emit message(QString::fromStdString(workerError_), true);
  else emit message(QString::fromStdString(workerLabel_), false);
  scheduleIdleWork();
  runDeferred();
}

void Session::waitForWorker() {
  if (!worker_.joinable()) return;
  while (!workerDone_) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  pollWorker();
}

void Session::cancel() {
  if (busy() && workerProgress_) workerProgress_->cancel();
}

std::size_t Session::routeWork(EventId target) const {
  const Route route = document_->history().routeTo(target);
  std::size_t work = 0;
  for (EventId e : route.revert) work += deltaWork(document_->history().event(e).delta);
  for (EventId e : route.apply) work += deltaWork(document_->history().event(e).delta);
  return work;
}

// Head moves go to the worker by the deltas they replay: undoing a global refinement of
// a million hexes takes about as long as doing it. They cannot be cancelled.
void Session::moveHead(std::function<void()> move, EventId target, const QString& title, const char* done) {
  runner_->cancelPreview();
  if (routeWork(target) < runner_->asyncThreshold()) {
    stages_ = {};
    const auto t0 = std::chrono::steady_clock::now();
    move();
    stages_.operatorMs = msSince(t0) - (stages_.sceneMs + stages_.bvhMs + stages_.notifyMs);
    return;
  }
  workerProgress_.reset();
  startWorker(title, [move = std::move(move), done] {
    move();
    return WorkerResult{done, {}};
  });
}

// Each decides its target when it runs: deferred moves follow each other.
void Session::undo() {
  if (!canUndo()) return;
  whenReaderIdle([this] {
    if (!canUndo()) return;
    const Event& e = document_->history().event(document_->head());
    moveHead([this] { document_->undo(); }, e.parent, tr("Undoing “%1” …").arg(QString::fromStdString(e.label)),
             "Undone");
  });
}

void Session::redo() {
  if (!canRedo()) return;
  whenReaderIdle([this] {
    if (!canRedo()) return;
    const EventId target = document_->history().redoTarget(document_->head());
    moveHead([this] { document_->redo(); }, target,
             tr("Redoing “%1” …").arg(QString::fromStdString(document_->history().event(target).label)), "Redone");
  });
}

void Session::checkout(EventId event) {
  if (busy() || event == document_->head()) return;
  whenReaderIdle([this, event] {
    if (busy() || event == document_->head()) return;
    moveHead([this, event] { document_->checkout(event); }, event, tr("Checking out event %1 …").arg(event),
             "Checked out");
  });
}

void Session::installTint() {
  scene_->setTint([this](kernel::FaceRef f) { return groupTint(document_->state(), f); });
}

void Session::didChange(const Change& change) {
  if (change.kind == ChangeKind::Previewed || change.kind == ChangeKind::PreviewReverted) {
    // A preview's event is not in the history and goes with the preview: the scene
    // catches up now, from the delta in hand (previews run on the GUI thread).
    catchUp();
    scene_->update(change);  // a replaced preview: its old delta reverted, the new one applied
    for (const auto& step : change.steps)
      if (step.event->delta.changesState()) scene_->retint();
    // The selection names head's elements and stays as it is (a preview that kills a
    // selected hex must not lose it for the next preview or a cancel); the highlight
    // shows what of it the preview left.
    const Selection shown = change.kind == ChangeKind::Previewed ? liveSubset(selection(), document_->mesh()) : selection();
    scene_->setSelectedFaces(shown.faces, shown.hexes);
    emit meshChanged();
    return;
  }
  for (const auto& step : change.steps) pending_.emplace_back(step.event->id, step.forward);
  if (!busy()) catchUp();  // on a worker thread the GUI thread catches up when it ends
}

void Session::catchUp(bool sceneRebuilt) {
  if (pending_.empty()) return;
  std::vector<const Delta*> deltas;
  for (const auto& [id, forward] : pending_) deltas.push_back(&document_->history().event(id).delta);
  pending_.clear();
  // What is still there stays selected (an undo does not lose the selection made before
  // it); what the change removed or buried inside the mesh goes.
  selection_->replaceQuietly(liveSubset(selection(), document_->mesh()));
  selection_->resetHoverQuietly();
  if (!sceneRebuilt) {
    const auto t0 = std::chrono::steady_clock::now();
    scene_->update(deltas);
    // Group edits change no face: every shown face is asked for its colour again.
    if (std::any_of(deltas.begin(), deltas.end(), [](const Delta* d) { return d->changesState(); })) scene_->retint();
    stages_.sceneMs = msSince(t0);
    // Now rather than lazily in the re-pick below: the same cost, measured apart.
    const auto t1 = std::chrono::steady_clock::now();
    scene_->bvh().commit();
    stages_.bvhMs = msSince(t1);
  }
  const auto t2 = std::chrono::steady_clock::now();
  scene_->setSelectedFaces(selection().faces, selection().hexes);
  emit selectionChanged();
  emit hoverChanged();
  emit meshChanged();
  emit statisticsChanged();  // out of date now, unless head came back to a computed state
  stages_.notifyMs = msSince(t2);
  scheduleIdleWork();
}

// ---- background reading -----------------------------------------------------------

void Session::scheduleIdleWork() { idleTimer_->start(); }

void Session::idleWork() {
  if (busy() || !project()) return;  // the worker's end schedules it again
  if (document_->previewing()) return;  // a checkpoint is of head's state; the next change schedules it
  const EventId head = document_->head();
  // Replacing the project waits for the reader first: files_ holds this project until then.
  reader_->post([this, head]() -> BackgroundReader::Continuation {
    try {
      if (!files_.writeCheckpointIfDue()) return {};
    } catch (const std::exception& e) {
      return [this, text = std::string(e.what())] { emit message(QString::fromStdString(text), true); };
    }
    return [this, head] { emit checkpointWritten(head); };
  });
}

void Session::computeStatistics() {
  if (busy() || computingStatistics_ || document_->previewing()) return;  // head's state only
  computingStatistics_ = true;
  emit statisticsChanged();
  const Mesh* mesh = &document_->mesh();
  const auto key = stateKey();
  reader_->post([this, mesh, key]() -> BackgroundReader::Continuation {
    auto stats = std::make_shared<MeshStatistics>(kernel::computeStatistics(*mesh));
    return [this, stats, key] {
      computingStatistics_ = false;
      statistics_ = std::move(*stats);
      statisticsKey_ = key;
      emit statisticsChanged();
    };
  });
}

}  // namespace hexforge::gui
