#pragma once
// Runs operators for the window: apply (on the GUI thread, or on the Session's worker
// when the work is big), and previews for interactive tools and the operator panel.
// Owned by the Session, which keeps the document, the worker thread and the scene; the
// runner only decides and asks (DESIGN.md: the GUI talks to the kernel through the
// Document API and its notifications).
//
// Previews (Document::preview) run on the GUI thread, never on the worker, and only while
// the background reader is idle (it reads the mesh a preview changes). One preview is
// open at a time, owned by whoever asked last (a tool, the panel): a refused preview (an
// operator error, an inverting move) brings back the last one that worked with the same
// operator and selection, so the view never shows a state the operator refused, and
// previewError() says why until a preview succeeds again. Any other change — apply,
// undo, redo, checkout, a project replaced — cancels the open preview first.

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include <QObject>
#include <QString>

#include "hexforge/kernel/growth_limit.hpp"
#include "hexforge/kernel/operator.hpp"

class QTimer;

namespace hexforge::gui {

class Session;

class OperatorRunner : public QObject {
  Q_OBJECT

 public:
  explicit OperatorRunner(Session& session);

  // ---- apply ----
  // Runs `op` on the selection the SelectionModel gives for it (the selected elements it
  // accepts, else the hovered one). Returns false with `error` set when it refused
  // (nothing changed). Runs on the worker with a progress dialog when the work is big:
  // the operator's estimate (workOf: new hexes + new vertices, or the whole mesh for
  // an operator that makes nothing and has no selection) reaches asyncThreshold(); when it
  // cannot estimate, when the mesh has that many live hexes; then returns true at once
  // and busyChanged(false) follows. Asked while the background reader runs, the run is
  // deferred until it ends (returns true).
  bool apply(const kernel::Operator& op, const kernel::Parameters& parameters, std::string* error = nullptr);
  bool applyWith(const kernel::Operator& op, const kernel::Parameters& parameters, const kernel::Selection& selection,
                 std::string* error);
  void setAsyncThreshold(std::size_t elements) { asyncThreshold_ = elements; }
  std::size_t asyncThreshold() const { return asyncThreshold_; }
  void setGrowthLimit(kernel::GrowthLimit limit) { growthLimit_ = limit; }
  void setGrowthQuestion(std::function<bool(const std::string& what)> question) { growthQuestion_ = std::move(question); }
  // Work of one run as the worker decision counts it: new hexes + new vertices, or the
  // mesh's live hexes for an operator that makes nothing new and is given no selection
  // (core.project, core.untangle, core.smooth of everything: their estimates report no
  // growth, yet they work on the whole mesh); nullopt when the operator cannot estimate
  // (throws as Document::estimate does).
  static std::size_t workOf(const kernel::WorkEstimate& estimate, const kernel::Selection& selection);
  std::optional<std::size_t> estimatedWork(const kernel::Operator& op, const kernel::Parameters& parameters,
                                           const kernel::Selection& selection) const;

  // ---- previews ----
  // Shows `op` with these parameters now (waits for the background reader). True when
  // it is shown (or changed nothing: then no preview is open); false when refused: then
  // the last successful preview of the same operator and selection is shown again (or
  // none), and previewError() says why.
  // `owner` (the tool or panel that asked) is kept until the preview is confirmed or
  // cancelled, so each can tell whether the open preview is still its own.
  bool preview(const kernel::Operator& op, const kernel::Parameters& parameters, const kernel::Selection& selection,
               const QObject* owner = nullptr);
  // The same, coalesced: at most one preview per frame (~60 Hz), with the latest values;
  // mouse motion asks for one per event.
  void schedulePreview(const kernel::Operator& op, const kernel::Parameters& parameters,
                       const kernel::Selection& selection, const QObject* owner = nullptr);
  void flushPreview();  // runs a scheduled preview now, if any
  bool previewing() const;
  bool previewPending() const { return pending_.has_value(); }
  const QObject* previewOwner() const { return owner_; }
  const std::string& previewError() const { return previewError_; }
  // The open preview becomes exactly one event. False with `error` when none is open
  // (nothing to confirm) or the document refused it.
  bool confirmPreview(std::string* error = nullptr);
  void cancelPreview();  // bit-exact; also drops a scheduled one

 signals:
  void previewChanged();  // a preview shown, refused, confirmed or cancelled

 private:
  struct Request {
    const kernel::Operator* op = nullptr;
    kernel::Parameters parameters;
    kernel::Selection selection;
    const QObject* owner = nullptr;
  };
  void runPending();

  Session& session_;
  std::size_t asyncThreshold_ = 20000;
  // Lower than the CLI's (10M, half the free memory): a window keeps a copy on screen.
  kernel::GrowthLimit growthLimit_{.maxNewHexes = 2'000'000, .maxShareOfFreeMemory = 0.25};
  std::function<bool(const std::string&)> growthQuestion_;

  std::optional<Request> pending_;    // scheduled, not yet shown
  std::optional<Request> lastShown_;  // the open preview's request (the last that worked)
  std::string previewError_;
  const QObject* owner_ = nullptr;  // of the open (or refused) preview
  QTimer* frame_ = nullptr;
  std::chrono::steady_clock::time_point lastPreview_;  // when the last preview ran
};

}  // namespace hexforge::gui
