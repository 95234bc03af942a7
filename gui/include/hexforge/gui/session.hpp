#pragma once
// The GUI's model: the operators (plugin host + registry), the document and its project
// file, the Scene shown in the viewport, the selection and what is hovered. The window,
// its docks and the viewport talk to the kernel only through this object, which in
// turn uses only the document API and its change notifications (DESIGN.md, gui/).
//
// Long operators (and head moves on big meshes) run on a worker thread (see apply()):
// while one runs the document
// belongs to it, so busy() is true and nothing may read the mesh; its change
// notification is recorded and the Scene catches up on the GUI thread afterwards.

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

#include "hexforge/gui/scene.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/registry.hpp"
#include "hexforge/plugins/host.hpp"
#include "hexforge/storage/project.hpp"

class QTimer;

namespace hexforge::gui {

// What a click on the hovered element selects, from the operator's accepted kinds.
enum class PickKind { Face, Hex, Edge, Vertex };
PickKind pickKindFor(const kernel::OperatorDeclaration& declaration);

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
  const storage::Project* project() const { return project_.get(); }
  storage::Project* project() { return project_.get(); }  // bookmarks (the history panel)
  bool unnamed() const { return unnamed_; }
  // An unnamed unit cube nobody edited: closing it deletes its file (it holds nothing
  // worth recovering, and would only crowd the recent sessions).
  bool untouched() const;
  // Folder of unnamed projects: $HEXFORGE_UNNAMED_DIR, else the per-user data folder.
  static std::filesystem::path unnamedFolder();

  // ---- projects (errors: std::exception with a message for the user) ----
  void newUnitCube();
  void openProject(const std::filesystem::path& path);
  void saveProjectAs(const std::filesystem::path& path);
  void importMesh(const std::filesystem::path& path);  // a new unnamed project rooted at the mesh
  void exportMesh(const std::filesystem::path& path) const;
  // Throws (a message for the user) while an operator runs on the worker.
  void requireIdle(const char* what) const;
  // The journal of the root→head path (docs/journal.md), with the project's bookmarks.
  void exportJournal(const std::filesystem::path& path) const;

  // ---- selection and hover ----
  const kernel::Selection& selection() const { return selection_; }
  void setSelection(kernel::Selection selection);
  void clearSelection() { setSelection({}); }
  // Adds or (when present) removes one element; `kind` says which part of the hit.
  void toggle(const spatial::SurfaceHit& hit, PickKind kind);
  void select(const spatial::SurfaceHit& hit, PickKind kind);  // replaces the selection
  const std::optional<spatial::SurfaceHit>& hover() const { return hover_; }
  void setHover(std::optional<spatial::SurfaceHit> hit);

  // The operator whose panel is shown; decides what clicks select.
  const kernel::Operator* activeOperator() const { return active_; }
  void setActiveOperator(const kernel::Operator* op);

  // ---- editing ----
  // Runs `op`. The selection is the current one (only the kinds the operator accepts)
  // or, when that is empty, the hovered element as the operator wants it (context
  // picking). Returns false with `error` set when the operator refused (nothing
  // changed). Runs on a worker thread with a progress dialog when the mesh has at least
  // asyncThreshold() live hexes; then returns true at once and finished() follows.
  bool apply(const kernel::Operator& op, const kernel::Parameters& parameters, std::string* error = nullptr);
  bool applyById(const std::string& id, std::string* error = nullptr);
  // `withHover` false: only what is selected (the panel tells the two apart).
  kernel::Selection selectionFor(const kernel::OperatorDeclaration& declaration, bool withHover = true) const;
  bool busy() const { return workerRunning_.load(); }
  void cancel();  // asks a running worker to stop (its change is rolled back)
  void setAsyncThreshold(std::size_t hexes) { asyncThreshold_ = hexes; }
  std::size_t asyncThreshold() const { return asyncThreshold_; }
  void waitForWorker();  // for tests and shutdown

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

 private:
  // `unnamedPath`: the new project's temporary file when it is unnamed, else empty.
  void replace(std::unique_ptr<kernel::Document> document, std::unique_ptr<storage::Project> project,
               std::filesystem::path unnamedPath, bool fromCube);
  std::unique_ptr<storage::Project> createUnnamed(kernel::Document& document, std::filesystem::path& path);
  // Closes the project; deletes its file when untouched().
  void closeProject();
  void catchUp();
  void pollWorker();
  // Runs `job` (returning the label to show) on the worker thread.
  void startWorker(std::function<std::string()> job);
  void moveHead(std::function<void()> move, const char* what);

  kernel::Registry registry_;
  std::unique_ptr<plugins::PluginHost> host_;
  std::unique_ptr<kernel::Document> document_;
  std::unique_ptr<storage::Project> project_;
  std::filesystem::path unnamedPath_;  // the temporary file while unnamed
  bool unnamed_ = true;
  bool fromCube_ = false;  // the document started as New's unit cube (not an import)
  std::unique_ptr<Scene> scene_;
  kernel::Selection selection_;
  std::optional<spatial::SurfaceHit> hover_;
  const kernel::Operator* active_ = nullptr;

  // Changes not yet shown: (event, forward) in order. Event ids stay valid whatever
  // the history does later, unlike pointers into it.
  std::vector<std::pair<kernel::EventId, bool>> pending_;
  std::thread worker_;
  std::atomic<bool> workerRunning_{false}, workerDone_{false};
  std::atomic<double> workerFraction_{0};
  std::unique_ptr<kernel::Progress> workerProgress_;
  std::string workerError_, workerLabel_;
  QTimer* poll_ = nullptr;
  std::size_t asyncThreshold_ = 100000;
};

}  // namespace hexforge::gui
