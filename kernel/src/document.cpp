#include "hexforge/kernel/document.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/groups.hpp"
#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/kernel/invariants.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "hexforge/kernel/text.hpp"

namespace hexforge::kernel {

std::int64_t nowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

const char* toString(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::Applied: return "applied";
    case ChangeKind::Undone: return "undone";
    case ChangeKind::Redone: return "redone";
    case ChangeKind::CheckedOut: return "checked-out";
    case ChangeKind::Previewed: return "previewed";
    case ChangeKind::PreviewReverted: return "preview-reverted";
  }
  return "?";
}

struct Document::Preview {
  ApplyOptions options;  // without its progress, which belongs to the preview() call
  Event event;           // what confirmPreview() records
};

Document::Document(Document&&) noexcept = default;
Document& Document::operator=(Document&&) noexcept = default;
Document::~Document() = default;

Document::Document(HexSoup initial, std::string rootLabel, std::int64_t timeMs, const std::vector<InitialGroup>& groups) {
  Event root;
  root.id = 0;
  root.operatorId = "root";
  root.label = toValidUtf8(rootLabel);  // a file name in Latin-1 still makes a readable label
  root.plugin = "hexforge@kernel";
  root.timeMs = timeMs < 0 ? nowMs() : timeMs;
  Delta& d = root.delta;
  d.addedVertices = std::move(initial.points);
  d.bornHexes = std::move(initial.hexes);
  d.bornLive.assign(d.bornHexes.size(), 1);
  DagOperation op{kRootKind, {}, {}};
  for (HexId h = 0; h < d.bornHexes.size(); ++h) op.outputs.push_back(h);
  d.operations.push_back(std::move(op));
  if (d.bornHexes.empty()) throw KernelError("the initial mesh has no hexes");
  // Whether the initial mesh has hanging vertices is recorded in its DAG node (one scan
  // of its boundary, once): make-conforming then knows whether the DAG explains the
  // non-conformity it finds or has to look at the geometry.
  mesh_.apply(d);
  if (!findHangingVertices(mesh_).empty()) d.operations.front().kind = kNonConformingRootKind;
  if (!groups.empty()) {
    // The groups are the root event's state edits, made through a transaction like any
    // other (its checks of names and members), with no mesh change of its own.
    Transaction tx(mesh_, {}, &state_);
    for (const InitialGroup& g : groups) {
      const SetId id = createGroup(tx, g.name, g.kind);
      for (std::uint32_t e : g.members) {
        const bool fits = g.kind == GroupKind::Hexes      ? e < mesh_.hexCount()
                          : g.kind == GroupKind::Vertices ? e < mesh_.vertexCount()
                                                          : e / 6 < mesh_.hexCount() && mesh_.isBoundaryFace(unpackFace(e));
        if (!fits)
          throw KernelError("group '" + g.name + "': member " + std::to_string(e) + " is not " +
                            (g.kind == GroupKind::Faces ? "a boundary face" : std::string("a ") + (g.kind == GroupKind::Hexes ? "hex" : "vertex")) +
                            " of the initial mesh");
        tx.addToSet(id, e);
      }
    }
    Delta edits = tx.commit();
    d.records = std::move(edits.records);
    d.setEdits = std::move(edits.setEdits);
  }
  history_.append(std::move(root));
  dag_.apply(history_.event(0).delta, 0, mesh_.hexCount());
  // Strict checks on what becomes the root of everything else.
  // An imported mesh may be cracked on purpose (parts that touch); stats reports it.
  const auto problems = checkDelta(mesh_, history_.event(0).delta, {.rejectCoincidentVertices = false});
  if (!problems.empty()) throw InvariantViolation("initial mesh: " + problems.front());
  history_.setHead(0);
}

Document Document::withUnitCube() { return Document(makeGrid(1, 1, 1), "Unit cube"); }

Document Document::restore(std::vector<Event> events, EventId head, std::optional<StoredState> base,
                           const std::vector<EventId>& visits) {
  if (events.empty()) throw KernelError("no events to restore");
  Document doc;
  for (auto& e : events) doc.history_.append(std::move(e));
  if (!doc.history_.contains(head)) throw KernelError("head event " + std::to_string(head) + " does not exist");
  StateArrays state;
  std::vector<std::pair<EventId, DagOperation>> operations;
  std::vector<EventId> path = doc.history_.pathFromRoot(head);
  // The state beyond the mesh is small beside it: rebuilt from the whole root path, not
  // kept in checkpoints.
  for (EventId e : path) {
    try {
      doc.state_.apply(doc.history_.event(e).delta);
    } catch (const KernelError& x) {
      throw DeltaMismatch("event " + std::to_string(e) + ": " + x.what());
    }
  }
  if (base) {
    if (!doc.history_.contains(base->event))
      throw KernelError("checkpoint of event " + std::to_string(base->event) + ", which does not exist");
    const auto at = std::find(path.begin(), path.end(), base->event);
    if (at == path.end())
      throw KernelError("checkpoint of event " + std::to_string(base->event) + " is not on the path to head " +
                        std::to_string(head));
    path.erase(path.begin(), at + 1);
    state = std::move(base->state);
    operations = std::move(base->operations);
  }
  // One allocation per array for the whole path (huge pages): growing them delta by delta
  // copied the big ones several times.
  std::size_t vertices = state.positions.size(), hexes = state.hexes.size(), ops = operations.size();
  for (EventId e : path) {
    const Delta& d = doc.history_.event(e).delta;
    vertices += d.addedVertices.size(), hexes += d.bornHexes.size(), ops += d.operations.size();
  }
  reserveHuge(state.positions, vertices);
  reserveHuge(state.hexes, hexes);
  reserveHuge(state.live, hexes);
  operations.reserve(ops);
  bool inverts = false;
  for (EventId e : path) {
    const Event& ev = doc.history_.event(e);
    try {
      applyToArrays(ev.delta, state);
    } catch (const KernelError& x) {
      throw DeltaMismatch("event " + std::to_string(e) + ": " + x.what());
    }
    for (const DagOperation& op : ev.delta.operations) operations.emplace_back(e, op);
    inverts = inverts || ev.invertsElements;
  }
  try {
    doc.mesh_ = std::move(state).build();
  } catch (const KernelError& x) {
    throw InvariantViolation("the state at event " + std::to_string(head) + ": " + x.what());
  }
  try {
    doc.dag_ = Dag::rebuild(operations, doc.mesh_.hexCount());
  } catch (const KernelError& x) {
    throw DeltaMismatch("the DAG at event " + std::to_string(head) + ": " + x.what());
  }
  // Stored deltas are untrusted: the local checks of each one, on the state they lead
  // to (hexes born along the path that are still live, hexes around moved vertices).
  const InvariantOptions options{.requirePositiveJacobian = !inverts, .rejectCoincidentVertices = false};
  std::vector<std::string> problems;
  for (EventId e : path) {
    const Delta& d = doc.history_.event(e).delta;
    for (std::size_t i = 0; i < d.bornHexes.size() && problems.empty(); ++i)
      if (doc.mesh_.isLive(HexId(d.firstHex + i))) checkHex(doc.mesh_, HexId(d.firstHex + i), options, problems);
    if (problems.empty() && !d.moves.empty() && options.requirePositiveJacobian) {
      Delta moved;
      moved.moves = d.moves;
      moved.firstVertex = VertexId(doc.mesh_.vertexCount());
      moved.firstHex = HexId(doc.mesh_.hexCount());
      problems = checkDelta(doc.mesh_, moved, options);
    }
    if (!problems.empty()) throw InvariantViolation("event " + std::to_string(e) + ": " + problems.front());
  }
  doc.history_.setHead(base ? base->event : 0);  // as the path was walked from there
  for (EventId v : visits) {
    if (!doc.history_.contains(v)) throw KernelError("remembered visit of event " + std::to_string(v) + ", which does not exist");
    doc.history_.rememberVisit(v);
  }
  doc.history_.setHead(head);
  return doc;
}

void Document::applyDelta(const Delta& d) {
  mesh_.apply(d);
  if (!d.changesState()) return;
  try {
    state_.apply(d);
  } catch (...) {
    mesh_.revert(d);
    throw;
  }
}

void Document::revertDelta(const Delta& d) {
  if (d.changesState()) state_.revert(d);
  try {
    mesh_.revert(d);
  } catch (...) {
    if (d.changesState()) state_.apply(d);
    throw;
  }
}

void Document::applyEvent(const Event& e) {
  applyDelta(e.delta);
  try {
    dag_.apply(e.delta, e.id, mesh_.hexCount());
  } catch (...) {
    revertDelta(e.delta);
    throw;
  }
}

void Document::revertEvent(const Event& e) {
  dag_.revert(e.delta);
  try {
    revertDelta(e.delta);
  } catch (...) {
    dag_.apply(e.delta, e.id, mesh_.hexCount());
    throw;
  }
}

std::optional<WorkEstimate> Document::estimate(const Operator& op, const Parameters& parameters,
                                               const Selection& selection) const {
  const OperatorDeclaration& decl = op.declaration();
  const Parameters complete = completeParameters(decl, parameters);
  validateSelection(decl, selection, mesh_);
  static const Progress kNoProgress;
  try {
    return op.estimate(OperatorInput{complete, selection, dag_, kNoProgress, state_}, mesh_);
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw KernelError(decl.id + ": its estimate failed with something that is not an exception");
  }
}

Document::Run Document::run(const Operator& op, const Parameters& complete, const Selection& selection,
                           const ApplyOptions& options) {
  const OperatorDeclaration& decl = op.declaration();
  static const Progress kNoProgress;
  const Progress& progress = options.progress ? *options.progress : kNoProgress;
  Transaction tx(mesh_, {.mayAllowInvertedElements = decl.mayInvertElements, .operationKind = decl.id}, &state_);
  const OperatorInput input{complete, selection, dag_, progress, state_, options.files};
  OperatorResult result;
  try {
    result = op.run(input, tx);  // throws: tx's destructor rolls back
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    // A plugin may throw anything (`throw 42`); the caller gets an error it can print.
    throw KernelError(decl.id + " (" + options.plugin + ") failed with something that is not an exception; the mesh is unchanged");
  }
  progress.checkpoint();
  Run r{.delta = tx.commit(), .label = std::move(result.label), .invertsElements = tx.invertedElementsAllowed()};
  if (!r.delta.empty() && options.checkWholeMesh) {
    const auto problems = checkInvariants(mesh_, {.requirePositiveJacobian = !r.invertsElements});
    if (!problems.empty()) {
      revertDelta(r.delta);
      throw InvariantViolation(decl.id + " broke an invariant: " + problems.front());
    }
  }
  return r;
}

Event Document::eventFor(const OperatorDeclaration& decl, const Parameters& complete, const Selection& selection,
                         const ApplyOptions& options, Run run) const {
  Event event;
  event.id = EventId(history_.size());
  event.parent = head();
  event.operatorId = decl.id;
  event.label = toValidUtf8(run.label.empty() ? decl.label : run.label);
  event.parameters = complete;
  event.selection = selection;
  event.plugin = options.plugin;
  event.timeMs = options.timeMs < 0 ? nowMs() : options.timeMs;
  event.invertsElements = run.invertsElements;
  event.delta = std::move(run.delta);
  return event;
}

Document::ApplyResult Document::record(Event event) {
  const EventId from = head();
  const EventId id = event.id;
  try {
    dag_.apply(event.delta, id, mesh_.hexCount());
  } catch (...) {
    revertDelta(event.delta);
    throw;
  }
  history_.append(std::move(event));
  const Event& stored = history_.event(id);
  Change change{ChangeKind::Applied, from, id, {{&stored, true}}};
  try {
    notifyWill(change);
  } catch (...) {
    dag_.revert(stored.delta);
    revertDelta(stored.delta);
    history_.popNewest();
    throw;
  }
  history_.setHead(id);
  notifyDid(change);
  return {id, stored.label};
}

Document::ApplyResult Document::apply(const Operator& op, const Parameters& parameters, const Selection& selection,
                                      const ApplyOptions& options) {
  refuseWhilePreviewing("apply");
  const OperatorDeclaration& decl = op.declaration();
  const Parameters complete = completeParameters(decl, parameters);
  validateSelection(decl, selection, mesh_);
  Run r = run(op, complete, selection, options);
  if (r.delta.empty()) return {kNone, r.label};
  return record(eventFor(decl, complete, selection, options, std::move(r)));
}

// ---- previews -----------------------------------------------------------------------

const Event* Document::previewEvent() const { return preview_ ? &preview_->event : nullptr; }

std::string Document::preview(const Operator& op, const Parameters& parameters, const Selection& selection,
                              const ApplyOptions& options) {
  const OperatorDeclaration& decl = op.declaration();
  const Parameters complete = completeParameters(decl, parameters);
  // The open preview is taken back silently and shown again if the new run is refused:
  // observers hear of one change (old preview out, new one in) or of none.
  std::unique_ptr<Preview> old = std::move(preview_);
  if (old) revertDelta(old->event.delta);
  Run r;
  try {
    validateSelection(decl, selection, mesh_);
    r = run(op, complete, selection, options);
  } catch (...) {
    if (old) {
      applyDelta(old->event.delta);
      preview_ = std::move(old);
    }
    throw;
  }
  const std::string label = r.label.empty() ? decl.label : r.label;
  if (r.delta.empty()) {
    if (old) notifyDid(Change{ChangeKind::PreviewReverted, head(), head(), {{&old->event, false}}});
    return label;
  }
  auto p = std::make_unique<Preview>();
  p->options = options;
  p->options.progress = nullptr;
  p->event = eventFor(decl, complete, selection, options, std::move(r));
  preview_ = std::move(p);
  Change change{ChangeKind::Previewed, head(), head(), {}};
  if (old) change.steps.push_back({&old->event, false});
  change.steps.push_back({&preview_->event, true});
  notifyDid(change);
  return preview_->event.label;
}

std::unique_ptr<Document::Preview> Document::revertPreview() {
  revertDelta(preview_->event.delta);
  std::unique_ptr<Preview> gone = std::move(preview_);  // observers see it reverted, no longer open
  notifyDid(Change{ChangeKind::PreviewReverted, head(), head(), {{&gone->event, false}}});
  return gone;
}

void Document::cancelPreview() {
  if (preview_) revertPreview();
}

Document::ApplyResult Document::confirmPreview() {
  if (!preview_) throw KernelError("no preview to confirm: nothing is being previewed");
  const std::unique_ptr<Preview> p = revertPreview();
  applyDelta(p->event.delta);
  p->event.timeMs = p->options.timeMs < 0 ? nowMs() : p->options.timeMs;  // when it was confirmed
  return record(std::move(p->event));
}

void Document::refuseWhilePreviewing(const char* what) const {
  if (preview_)
    throw KernelError(std::string("cannot ") + what + " while a preview of " + preview_->event.operatorId +
                      " is open: confirm it or cancel it first");
}

bool Document::canUndo() const { return history_.event(head()).parent != kNone; }
bool Document::canRedo() const { return history_.redoTarget(head()) != kNone; }

void Document::undo() {
  refuseWhilePreviewing("undo");
  const EventId parent = history_.event(head()).parent;
  if (parent == kNone) throw KernelError("nothing to undo: this is the initial state");
  moveHead(parent, ChangeKind::Undone);
}

void Document::redo(std::optional<EventId> child) {
  refuseWhilePreviewing("redo");
  EventId target = history_.redoTarget(head());
  if (child) {
    if (!history_.contains(*child) || history_.event(*child).parent != head())
      throw KernelError("event " + std::to_string(*child) + " is not a child of the current state (event " +
                        std::to_string(head()) + "); use checkout to go there");
    target = *child;
  }
  if (target == kNone) throw KernelError("nothing to redo: no event follows the current state");
  moveHead(target, ChangeKind::Redone);
}

namespace {

// Elements a delta touches: what replaying it costs, whichever way.
std::size_t deltaElements(const Delta& d) {
  return d.addedVertices.size() + d.moves.size() + d.killedHexes.size() + d.bornHexes.size();
}

}  // namespace

Document::MeshAtPlan Document::planMeshAt(EventId e) const {
  const Route route = history_.routeTo(e);  // throws for an unknown event
  std::size_t fromHead = preview_ ? deltaElements(preview_->event.delta) : 0;
  for (EventId r : route.revert) fromHead += deltaElements(history_.event(r).delta);
  for (EventId a : route.apply) fromHead += deltaElements(history_.event(a).delta);
  std::size_t fromRoot = 0;
  for (EventId x = e; x != kNone; x = history_.event(x).parent) fromRoot += deltaElements(history_.event(x).delta);
  // Ties go to head: its copy is a memory copy, the bulk build sorts faces.
  if (fromRoot < fromHead) return {.source = MeshAtPlan::Source::FromRoot, .deltaElements = fromRoot};
  return {.source = MeshAtPlan::Source::FromHead, .deltaElements = fromHead};
}

Mesh Document::meshAt(EventId e) const {
  const MeshAtPlan plan = planMeshAt(e);
  if (plan.source == MeshAtPlan::Source::FromHead) {
    Mesh mesh = mesh_;
    if (preview_) mesh.revert(preview_->event.delta);
    const Route route = history_.routeTo(e);
    for (EventId r : route.revert) mesh.revert(history_.event(r).delta);
    for (EventId a : route.apply) mesh.apply(history_.event(a).delta);
    return mesh;
  }
  const std::vector<EventId> path = history_.pathFromRoot(e);
  StateArrays state;
  std::size_t vertices = 0, hexes = 0;
  for (EventId x : path) {
    vertices += history_.event(x).delta.addedVertices.size();
    hexes += history_.event(x).delta.bornHexes.size();
  }
  // One allocation per array, as restore() does.
  reserveHuge(state.positions, vertices);
  reserveHuge(state.hexes, hexes);
  reserveHuge(state.live, hexes);
  for (EventId x : path) applyToArrays(history_.event(x).delta, state);
  return std::move(state).build();
}

DocumentState Document::stateAt(EventId e) const {
  DocumentState state;
  for (EventId x : history_.pathFromRoot(e)) state.apply(history_.event(x).delta);
  return state;
}

void Document::checkout(EventId target) {
  refuseWhilePreviewing("check out");
  if (!history_.contains(target))
    throw KernelError("no event " + std::to_string(target) + " (events are 0.." + std::to_string(history_.size() - 1) +
                      ")");
  if (target == head()) return;
  moveHead(target, ChangeKind::CheckedOut);
}

void Document::moveHead(EventId target, ChangeKind kind) {
  const Route route = history_.routeTo(target);
  Change change{kind, head(), target, {}};
  auto undoSteps = [&] {
    for (auto it = change.steps.rbegin(); it != change.steps.rend(); ++it)
      if (it->forward) revertEvent(*it->event);
      else applyEvent(*it->event);
  };
  try {
    for (EventId e : route.revert) {
      revertEvent(history_.event(e));
      change.steps.push_back({&history_.event(e), false});
    }
    for (EventId e : route.apply) {
      applyEvent(history_.event(e));
      change.steps.push_back({&history_.event(e), true});
    }
    notifyWill(change);
  } catch (...) {
    undoSteps();
    throw;
  }
  history_.setHead(target);
  notifyDid(change);
}

void Document::notifyWill(const Change& change) {
  for (DocumentObserver* o : observers_) o->willCommit(change);
}

void Document::notifyDid(const Change& change) {
  // A copy: an observer may unsubscribe while being notified.
  const auto observers = observers_;
  for (DocumentObserver* o : observers) o->didChange(change);
}

void Document::subscribe(DocumentObserver* observer) {
  if (std::find(observers_.begin(), observers_.end(), observer) == observers_.end()) observers_.push_back(observer);
}

void Document::unsubscribe(DocumentObserver* observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), observer), observers_.end());
}

}  // namespace hexforge::kernel
