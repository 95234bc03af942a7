#include "hexforge/gui/operator_runner.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include <QTimer>

#include "hexforge/gui/session.hpp"
#include "hexforge/storage/blobs.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
// One preview per frame at 60 Hz: mouse events come faster than that on most systems.
constexpr int kFrameMs = 16;
}  // namespace

OperatorRunner::OperatorRunner(Session& session) : QObject(&session), session_(session) {
  frame_ = new QTimer(this);
  frame_->setSingleShot(true);
  frame_->setInterval(kFrameMs);
  connect(frame_, &QTimer::timeout, this, &OperatorRunner::runPending);
  // A replaced document took its preview with it (replaceWith cancels it first).
  connect(&session_, &Session::documentReplaced, this, [this] {
    pending_.reset();
    lastShown_.reset();
    previewError_.clear();
    owner_ = nullptr;
    emit previewChanged();
  });
}

// ---- apply ------------------------------------------------------------------------

bool OperatorRunner::apply(const Operator& op, const Parameters& parameters, std::string* error) {
  if (session_.busy()) {
    if (error) *error = "another operator is still running";
    return false;
  }
  // The selection is taken now: what is under the cursor when the key is pressed.
  const Selection selection = session_.selectionFor(op.declaration());
  if (!session_.reader_->idle() || !session_.deferred_.empty()) {
    session_.deferred_.push_back([this, &op, parameters, selection] { applyWith(op, parameters, selection, nullptr); });
    return true;
  }
  return applyWith(op, parameters, selection, error);
}

std::size_t OperatorRunner::workOf(const WorkEstimate& estimate, const Selection& selection) {
  const std::size_t growth = estimate.newHexes + estimate.newVertices;
  // No growth says nothing about the time: an operator that makes nothing new and was
  // given no selection works on the whole mesh (projection, untangling, smoothing every
  // vertex), so its work is the mesh's hexes. Without this, core.project of a 1M-hex mesh
  // ran on the GUI thread with no progress and no Cancel.
  if (growth == 0 && selection.empty()) return estimate.liveHexesAfter;
  return growth;
}

std::optional<std::size_t> OperatorRunner::estimatedWork(const Operator& op, const Parameters& parameters,
                                                         const Selection& selection) const {
  const auto estimate = session_.document_->estimate(op, parameters, selection);
  if (!estimate) return std::nullopt;
  return workOf(*estimate, selection);
}

bool OperatorRunner::applyWith(const Operator& op, const Parameters& parameters, const Selection& selection,
                               std::string* error) {
  auto refuse = [&](const std::string& text) {
    if (error) *error = text;
    emit session_.message(QString::fromStdString(text), true);
    return false;
  };
  if (session_.busy()) return refuse("another operator is still running");
  cancelPreview();  // the document refuses to apply while one is open
  Document& document = *session_.document_;
  ApplyOptions base{.plugin = session_.registry_.pluginOf(op)};
  try {
    // Files of file parameters (target-add file=…), relative to the working folder.
    base.files = storage::readOperatorFiles(op.declaration(), parameters, std::filesystem::current_path());
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  // By the work it will do, not by the mesh it starts from: a local edit of a million
  // hexes stays here, the 3×3×3 refinement of 36K hexes goes to the worker.
  bool onWorker = false;
  try {
    const auto estimate = document.estimate(op, parameters, selection);
    onWorker = estimate ? workOf(*estimate, selection) >= asyncThreshold_
                        : document.mesh().liveHexCount() >= asyncThreshold_;
    if (estimate)
      if (const std::string beyond = kernel::growthBeyond(*estimate, growthLimit_, op.declaration().id); !beyond.empty())
        if (!growthQuestion_ || !growthQuestion_(beyond)) return refuse("not run: " + beyond + "; select fewer hexes");
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  if (onWorker) {
    session_.workerProgress_ =
        std::make_unique<Progress>([this](double f, std::string_view) { session_.workerFraction_ = f; });
    ApplyOptions options = base;
    options.progress = session_.workerProgress_.get();
    session_.startWorker(tr("Running %1 …").arg(QString::fromStdString(op.declaration().label)),
                         [this, &op, parameters, selection, options] {
                           return Session::WorkerResult{
                               session_.document_->apply(op, parameters, selection, options).label, {}};
                         });
    return true;
  }
  try {
    auto& stages = session_.stages_;
    stages = {};
    const auto t0 = std::chrono::steady_clock::now();
    const auto result = document.apply(op, parameters, selection, base);
    // The catch-up ran inside, through didChange.
    stages.operatorMs = msSince(t0) - (stages.sceneMs + stages.bvhMs + stages.notifyMs);
    if (result.event == kNone) emit session_.message(QString::fromStdString("Nothing changed: " + result.label), false);
    else emit session_.message(QString::fromStdString(result.label), false);
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  return true;
}

// ---- previews ---------------------------------------------------------------------

bool OperatorRunner::previewing() const { return session_.document_ && session_.document_->previewing(); }

bool OperatorRunner::preview(const Operator& op, const Parameters& parameters, const Selection& selection,
                             const QObject* owner) {
  pending_.reset();
  owner_ = owner;
  frame_->stop();
  if (session_.busy()) {
    previewError_ = "another operator is still running";
    emit previewChanged();
    return false;
  }
  session_.reader_->wait();  // it may be reading the mesh the preview changes
  lastPreview_ = std::chrono::steady_clock::now();
  Document& document = *session_.document_;
  const ApplyOptions options{.plugin = session_.registry_.pluginOf(op)};
  try {
    document.preview(op, parameters, selection, options);
    lastShown_.reset();
    if (document.previewing()) lastShown_ = Request{.op = &op, .parameters = parameters, .selection = selection};
    previewError_.clear();
    emit previewChanged();
    return true;
  } catch (const std::exception& e) {
    previewError_ = e.what();
  }
  // The document keeps the preview before a refused one open, as it was: still shown.
  emit previewChanged();
  return false;
}

void OperatorRunner::schedulePreview(const Operator& op, const Parameters& parameters, const Selection& selection,
                                     const QObject* owner) {
  pending_ = Request{.op = &op, .parameters = parameters, .selection = selection, .owner = owner};
  if (frame_->isActive()) return;
  // The first move after a pause previews on the next pass of the event loop (the moves
  // queued meanwhile coalesce into it); later ones wait out the rest of the frame.
  const auto since = std::chrono::steady_clock::now() - lastPreview_;
  const int waited = int(std::chrono::duration_cast<std::chrono::milliseconds>(since).count());
  frame_->start(std::clamp(kFrameMs - waited, 0, kFrameMs));
}

void OperatorRunner::runPending() {
  if (!pending_) return;
  if (session_.busy()) {
    pending_.reset();
    return;
  }
  if (!session_.reader_->idle()) {
    frame_->start(kFrameMs);  // next frame, rather than blocking the event loop on the reader
    return;
  }
  flushPreview();
}

void OperatorRunner::flushPreview() {
  if (!pending_) return;
  const Request r = std::move(*pending_);
  pending_.reset();
  preview(*r.op, r.parameters, r.selection, r.owner);
}

bool OperatorRunner::confirmPreview(std::string* error) {
  flushPreview();
  auto fail = [&](const std::string& text) {
    if (error) *error = text;
    emit session_.message(QString::fromStdString(text), true);
    emit previewChanged();
    return false;
  };
  if (!previewing()) return fail("nothing to confirm: no preview is shown");
  session_.reader_->wait();
  lastShown_.reset();
  previewError_.clear();
  owner_ = nullptr;
  try {
    auto& stages = session_.stages_;
    stages = {};
    const auto t0 = std::chrono::steady_clock::now();
    const auto result = session_.document_->confirmPreview();
    stages.operatorMs = msSince(t0) - (stages.sceneMs + stages.bvhMs + stages.notifyMs);
    emit session_.message(QString::fromStdString(result.label), false);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  emit previewChanged();
  return true;
}

void OperatorRunner::cancelPreview() {
  pending_.reset();
  frame_->stop();
  const bool open = previewing();
  const bool changed = open || lastShown_ || !previewError_.empty();
  if (open) {
    session_.reader_->wait();
    session_.document_->cancelPreview();
  }
  lastShown_.reset();
  previewError_.clear();
  owner_ = nullptr;
  if (changed) emit previewChanged();
}

}  // namespace hexforge::gui
