#pragma once
// The GUI's model: the operators (plugin host + registry), the document and its project
// file (ProjectFiles), the Scene shown in the viewport, and the wiring of its two parts
// with their own files: the SelectionModel (selection, hover, the active operator and
// what clicks pick) and the OperatorRunner (apply, previews, the worker decision). The
// window, its docks and the viewport talk to the kernel only through these objects,
// which in turn use only the document API and its change notifications (DESIGN.md, gui/).
//
// Big work runs on a worker thread, decided by the work itself (see apply(), moveHead(),
// the project functions): while it runs the document belongs to it, so busy() is true
// and nothing may read the mesh; its change notification is recorded and the Scene
// catches up (or is rebuilt on the worker, for a change touching much of the mesh).
//
// Read-only background jobs (the idle checkpoint, statistics) run on a second thread
// (BackgroundReader) while the GUI keeps reading; changes asked for meanwhile are
// deferred until it is idle (never refused, never waiting in the event loop).

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QObject>
#include <QString>

#include "hexforge/gui/background_reader.hpp"
#include "hexforge/gui/operator_runner.hpp"
#include "hexforge/gui/project_files.hpp"
#include "hexforge/gui/scene.hpp"
#include "hexforge/gui/selection_model.hpp"
#include "hexforge/kernel/growth_limit.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/registry.hpp"
#include "hexforge/plugins/host.hpp"

class QTimer;

namespace hexforge::gui {

class Session : public QObject, public kernel::DocumentObserver {
  Q_OBJECT

 public:
  // Loads the plugins of the default search path, starts on the unit cube in a new
  // unnamed (temporary, recoverable) project.
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  const kernel::Registry& registry() const { return registry_; }
  const plugins::PluginHost& plugins() const { return *host_; }
  const kernel::Document& document() const { return *document_; }
  Scene& scene() { return *scene_; }
  // The project file, for reading its path; everything else goes through the functions
  // below (ProjectFiles does the work).
  const storage::Project* project() const { return files_.project(); }
  bool unnamed() const { return files_.unnamed(); }
  // An unnamed unit cube nobody edited: closing it deletes its file (it holds nothing
  // worth recovering, and would only crowd the recent sessions).
  bool untouched() const { return files_.untouched(); }
  // Folder of unnamed projects: $HEXFORGE_UNNAMED_DIR, else the per-user data folder.
  static std::filesystem::path unnamedFolder() { return ProjectFiles::unnamedFolder(); }

  // ---- projects (errors: std::exception with a message for the user) ----
  // Big files (fileWorkThreshold() bytes) and big meshes are opened, imported, saved
  // and exported on the worker ("Opening …", "Importing …" …); then these return at once
  // and the result (or the error, as message()) follows when busy() ends.
  void newUnitCube();
  void openProject(const std::filesystem::path& path);
  // Copies the project to `path` (replacing a project there: the window's dialog asked;
  // storage::Project::saveAs refuses the open project itself, a file in use, another
  // window's project and files that are no project) and continues in the copy.
  void saveProjectAs(const std::filesystem::path& path);
  void importMesh(const std::filesystem::path& path);  // a new unnamed project rooted at the mesh
  // The mesh of `state` (default: head; another state through Document::meshAt, head not
  // moved) to a mesh file.
  void exportMesh(const std::filesystem::path& path, kernel::EventId state = kernel::kNone);
  // Ends the session with the project: waits for the threads, writes a due checkpoint
  // and folds the WAL into the file (Project::finish). Returns the error to show, or "".
  // Called on quit; the destructor does it too.
  std::string finish();
  // Throws (a message for the user) while an operator runs on the worker.
  void requireIdle(const char* what) const;
  // The journal of the root→head path (docs/journal.md), with the project's bookmarks.
  void exportJournal(const std::filesystem::path& path) const;
  // Names of states, stored in the project. Throws (a message for the user) while the
  // worker runs, for a bad name or an unknown event; an empty name removes one.
  void setBookmark(kernel::EventId event, const std::string& name);
  std::vector<std::pair<kernel::EventId, std::string>> bookmarks() const;

  // ---- selection and hover (the SelectionModel; these forward to it) ----
  SelectionModel& selectionModel() { return *selection_; }
  const SelectionModel& selectionModel() const { return *selection_; }
  const kernel::Selection& selection() const { return selection_->selection(); }
  void setSelection(kernel::Selection selection) { selection_->setSelection(std::move(selection)); }
  void clearSelection() { setSelection({}); }
  void toggle(const spatial::SurfaceHit& hit, PickKind kind) { selection_->toggle(hit, kind); }
  void select(const spatial::SurfaceHit& hit, PickKind kind) { selection_->select(hit, kind); }
  const std::optional<spatial::SurfaceHit>& hover() const { return selection_->hover(); }
  void setHover(std::optional<spatial::SurfaceHit> hit) { selection_->setHover(std::move(hit)); }
  const kernel::Operator* activeOperator() const { return selection_->activeOperator(); }
  void setActiveOperator(const kernel::Operator* op) { selection_->setActiveOperator(op); }

  // ---- editing (the OperatorRunner; these forward to it) ----
  OperatorRunner& runner() { return *runner_; }
  // Runs `op` (OperatorRunner::apply: the selection or the hovered element; on the worker
  // when the work is big; deferred while the background reader runs).
  bool apply(const kernel::Operator& op, const kernel::Parameters& parameters, std::string* error = nullptr) {
    return runner_->apply(op, parameters, error);
  }
  bool applyById(const std::string& id, std::string* error = nullptr);
  // `withHover` false: only what is selected (the panel tells the two apart).
  kernel::Selection selectionFor(const kernel::OperatorDeclaration& declaration, bool withHover = true) const {
    return selection_->selectionFor(declaration, withHover);
  }
  bool busy() const { return workerRunning_.load(); }
  // What the worker is doing ("Undoing 1 event …"), and whether it can be cancelled.
  const QString& workerTitle() const { return workerTitle_; }
  bool workerCancellable() const { return workerProgress_ != nullptr; }
  void cancel();  // asks a running worker to stop (its change is rolled back)
  // Elements of work (estimated new hexes + vertices; delta elements of a head move) from
  // which the work goes to the worker.
  void setAsyncThreshold(std::size_t elements) { runner_->setAsyncThreshold(elements); }
  // Above this growth (the operator's estimate) apply() asks `question` first — the
  // window shows a dialog — and runs only on yes; without a question it refuses.
  void setGrowthLimit(kernel::GrowthLimit limit) { runner_->setGrowthLimit(limit); }
  void setGrowthQuestion(std::function<bool(const std::string& what)> question) {
    runner_->setGrowthQuestion(std::move(question));
  }
  std::size_t asyncThreshold() const { return runner_->asyncThreshold(); }
  // File size (open, import, Save As) from which those run on the worker.
  void setFileWorkThreshold(std::uintmax_t bytes) { fileThreshold_ = bytes; }
  void waitForWorker();  // for tests and shutdown
  // Work on the mesh that a head move along this route costs (delta elements).
  std::size_t routeWork(kernel::EventId target) const;

  // Where the last change's time went (milliseconds; the end-to-end benchmark reads it):
  // the operator or head move, the Scene update or rebuild, the BVH recommit, and the
  // change notification (every panel's update and the hover re-pick), and whether the
  // first two ran on the worker.
  struct StageTimes {
    double operatorMs = 0, sceneMs = 0, bvhMs = 0, notifyMs = 0;
    bool onWorker = false;
  };
  const StageTimes& lastStages() const { return stages_; }

  // ---- background reading ----
  BackgroundReader& reader() { return *reader_; }
  // Changes (operators, undo, redo, checkout) waiting for the reader to be idle.
  std::size_t deferredCount() const { return deferred_.size(); }
  // Computes the statistics of head on the reader; statisticsReady() follows.
  void computeStatistics();
  // The last computed statistics, and whether they are those of the current state.
  const std::optional<kernel::MeshStatistics>& statistics() const { return statistics_; }
  bool statisticsCurrent() const { return statistics_ && statisticsKey_ == stateKey(); }
  bool computingStatistics() const { return computingStatistics_; }

  // Undo, redo and checkout first cancel an open preview (the document refuses them while
  // one is open; the user asked for another state).
  bool canUndo() const { return !busy() && document_->canUndo(); }
  bool canRedo() const { return !busy() && document_->canRedo(); }
  void undo();
  void redo();
  void checkout(kernel::EventId event);

  void didChange(const kernel::Change& change) override;

 signals:
  void aboutToReplace();    // the current document is still there, about to be closed
  void documentReplaced();  // a new document: everything must be re-read
  void meshChanged();       // the scene caught up with a change
  void selectionChanged();
  void hoverChanged();
  void activeOperatorChanged();
  void busyChanged(bool busy);
  void progress(double fraction, const QString& message);
  void message(const QString& text, bool error);
  void statisticsChanged();                    // computed, started, or made out of date
  void checkpointWritten(kernel::EventId event);  // by the idle-time checkpoint

 private:
  friend class OperatorRunner;  // runs operators on this document and its worker
  // What a worker job hands back to the GUI thread: the message, and what to do there.
  struct WorkerResult {
    std::string label;
    std::function<void()> then;
  };
  // Installs a new document and its project (`scene`: built on the worker, else here).
  void replace(ProjectFiles::Loaded loaded, std::unique_ptr<Scene> scene = nullptr);
  void catchUp(bool sceneRebuilt = false);
  void installTint();  // the scene shows group colours from the document's state
  void pollWorker();
  // Runs `job` on the worker thread with `title` in the progress dialog.
  void startWorker(QString title, std::function<WorkerResult()> job);
  void moveHead(std::function<void()> move, kernel::EventId target, const QString& title, const char* done);
  // Runs `change` now, or once the reader is idle; returns false if it was refused now.
  bool whenReaderIdle(std::function<void()> change);
  void runDeferred();
  // Replaces the document by `make()`'s (a ProjectFiles function), on the worker when
  // `big`; the old project is finished first (its due checkpoint, the WAL folded) where
  // the work runs.
  void replaceWith(bool big, const QString& title, const QString& done, std::function<ProjectFiles::Loaded()> make);
  void scheduleIdleWork();
  void idleWork();
  std::pair<std::uint64_t, kernel::EventId> stateKey() const { return {serial_, document_->head()}; }

  kernel::Registry registry_;
  std::unique_ptr<plugins::PluginHost> host_;
  std::unique_ptr<kernel::Document> document_;
  ProjectFiles files_;  // after document_: its project, which observes the document, goes first
  std::unique_ptr<Scene> scene_;
  SelectionModel* selection_ = nullptr;  // children of this object
  OperatorRunner* runner_ = nullptr;

  // Changes not yet shown: (event, forward) in order. Event ids stay valid whatever
  // the history does later, unlike pointers into it.
  std::vector<std::pair<kernel::EventId, bool>> pending_;
  std::thread worker_;
  std::atomic<bool> workerRunning_{false}, workerDone_{false};
  std::atomic<double> workerFraction_{0};
  std::unique_ptr<kernel::Progress> workerProgress_;
  std::string workerError_, workerLabel_;
  QString workerTitle_;
  std::function<void()> workerThen_;
  std::unique_ptr<Scene> rebuiltScene_;
  StageTimes stages_;  // made by the worker for a change touching much of the mesh
  QTimer* poll_ = nullptr;
  std::uintmax_t fileThreshold_ = 4u << 20;

  BackgroundReader* reader_ = nullptr;
  std::vector<std::function<void()>> deferred_;
  QTimer* idleTimer_ = nullptr;
  std::uint64_t serial_ = 0;  // one per document: states of different documents differ
  std::optional<kernel::MeshStatistics> statistics_;
  std::pair<std::uint64_t, kernel::EventId> statisticsKey_{0, kernel::kNone};
  bool computingStatistics_ = false;
};

}  // namespace hexforge::gui
