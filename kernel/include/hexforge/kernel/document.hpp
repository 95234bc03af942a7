#pragma once
// The document: mesh + DAG + history + observers. Every user-level action is one
// operator run in one transaction, appended as one event; undo/redo/checkout move head
// through the event tree by reverting and re-applying deltas along the path.
//
// Observers see each change twice: willCommit() before it becomes final (the project
// file writes it there; throwing vetoes the change, which the document then undoes, so
// nothing is ever on screen that is not on disk) and didChange() after. A preview (an
// operator run shown but not recorded, see preview()) is never final: observers see it
// and its reversal through didChange() alone, as ChangeKind::Previewed and
// PreviewReverted, and nothing writes it.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hexforge/kernel/dag.hpp"
#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/history.hpp"
#include "hexforge/kernel/hex_soup.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/state_arrays.hpp"

namespace hexforge::kernel {

enum class ChangeKind { Applied, Undone, Redone, CheckedOut, Previewed, PreviewReverted };
const char* toString(ChangeKind kind);

struct ChangeStep {
  const Event* event;  // for a preview: an event that is not (yet) in the history
  bool forward;  // true: its delta was applied; false: reverted
};

struct Change {
  ChangeKind kind;
  EventId from;  // head before
  EventId to;    // head after
  std::vector<ChangeStep> steps;  // in the order they happened
};

class DocumentObserver {
 public:
  virtual ~DocumentObserver() = default;
  virtual void willCommit(const Change&) {}
  virtual void didChange(const Change&) {}
};

struct ApplyOptions {
  std::string plugin = "unknown@0";  // name@version of the module that provides the operator
  std::int64_t timeMs = -1;          // -1: now
  const Progress* progress = nullptr;
  bool checkWholeMesh = false;       // also run checkInvariants over the whole mesh (tests, debug)
  // The files of parameters that declare a fileKind (OperatorInput::files).
  OperatorFiles files;
};

// A group the root event creates with the initial mesh (an imported file's blocks and
// side sets): members are hex ids, packed faces (hex * 6 + local face) or vertex ids of
// the initial mesh, by kind.
struct InitialGroup {
  std::string name;
  GroupKind kind = GroupKind::Hexes;
  std::vector<std::uint32_t> members;
};

class Document {
 public:
  // A document whose root event creates `initial` (label e.g. "Unit cube") and `groups`
  // (KernelError for a bad name, a repeated one, or a member that is not in the mesh:
  // a hex, a boundary face, a vertex).
  explicit Document(HexSoup initial, std::string rootLabel = "Unit cube", std::int64_t timeMs = -1,
                    const std::vector<InitialGroup>& groups = {});
  static Document withUnitCube();

  // Rebuilds a document from stored events (ids 0..n-1, parents before children). The
  // state is reached from `base`, a known state at event `base->event` on the root→head
  // path (a checkpoint; or nullopt to start from nothing before the root), by applying
  // the path's deltas to plain arrays (state_arrays.hpp) and building the adjacency once,
  // so opening costs about a bulk build of the head state whatever the path. Every delta
  // is checked as it is applied (DeltaMismatch naming the event), the head state's hexes
  // born along the path get the local invariant checks (InvariantViolation naming the
  // event). `visits` replays remembered redo choices (History::rememberVisit, in order)
  // before head is set, so redo after reopening follows the same branches.
  struct StoredState {
    EventId event;
    StateArrays state;
    std::vector<std::pair<EventId, DagOperation>> operations;  // the DAG of that state, in order
  };
  static Document restore(std::vector<Event> events, EventId head, std::optional<StoredState> base = std::nullopt,
                          const std::vector<EventId>& visits = {});

  Document(Document&&) noexcept;
  Document& operator=(Document&&) noexcept;
  ~Document();

  const Mesh& mesh() const { return mesh_; }
  const Dag& dag() const { return dag_; }
  // Groups and the rest of the state beyond the mesh, at head (with an open preview's).
  const DocumentState& state() const { return state_; }
  const History& history() const { return history_; }
  EventId head() const { return history_.head(); }

  // ---- the mesh of any state, head left where it is ----
  // Bit for bit the mesh checkout(e) would give (same ids, coordinates, liveness and
  // adjacency), built without moving head, notifying anyone or touching an open preview
  // (it is left out: the state is the event's). Two ways, the cheaper taken:
  //  - FromHead: a copy of head's mesh (flat arrays: a memory copy) moved along the
  //    route to `e`, delta by delta, as checkout would — costs the copy plus the route's
  //    deltas (an open preview's included);
  //  - FromRoot: the root→e path's deltas applied to plain arrays and the adjacency built
  //    once (Document::restore's way) — costs the path's deltas plus a bulk build of the
  //    state, whatever head is.
  // Costs are counted in delta elements (vertices added and moved, hexes born and
  // killed); FromRoot is taken when the path weighs less than the route, e.g. an early
  // state of a history that later refined everything. Throws KernelError for an unknown
  // event. Safe beside other readers of the document (const, no shared scratch state).
  struct MeshAtPlan {
    enum class Source { FromHead, FromRoot } source = Source::FromHead;
    std::size_t deltaElements = 0;  // what the chosen way replays
  };
  MeshAtPlan planMeshAt(EventId e) const;
  Mesh meshAt(EventId e) const;
  // The state beyond the mesh at any event (its root path's records and set edits).
  DocumentState stateAt(EventId e) const;

  struct ApplyResult {
    EventId event = kNone;  // kNone: the operator changed nothing, no event was made
    std::string label;      // the operator's description of what it did (or why not)
  };
  // Runs `op` on the head state: one transaction, one event. On any error the document
  // is unchanged and the error propagates (the operator's message, or the invariant it
  // broke).
  ApplyResult apply(const Operator& op, const Parameters& parameters, const Selection& selection,
                    const ApplyOptions& options = {});
  // What apply() would make (Operator::estimate), after the same checks of parameters and
  // selection (which throw as apply's do); nullopt when the operator cannot tell.
  std::optional<WorkEstimate> estimate(const Operator& op, const Parameters& parameters,
                                       const Selection& selection) const;

  // ---- previews: what an interactive tool shows while the user drags or types ----
  // Runs `op` as apply() would (same checks, same transaction, same refusals) but keeps
  // the result tentative: the mesh shows it, observers get a Previewed change, nothing
  // is in the history or the project. Another preview() replaces the current one, so a
  // tool can follow the mouse by calling it with new parameters: observers see one
  // Previewed change whose steps are the old preview reverted, then the new one applied.
  // When the new run is refused (it throws), the old preview stays open as it was and
  // observers hear nothing. Returns the label.
  // While a preview is open, apply/undo/redo/checkout refuse (confirm or cancel first).
  std::string preview(const Operator& op, const Parameters& parameters, const Selection& selection,
                      const ApplyOptions& options = {});
  bool previewing() const { return preview_ != nullptr; }
  // The open preview as the event it would become (id, parameters, label, delta).
  const Event* previewEvent() const;
  // The last preview becomes exactly one event, as apply() with its parameters would have
  // made it (observers see the preview reverted, then the event applied). Throws when no
  // preview is open; if the event is refused (a veto), the preview is gone and the
  // document is at head, unchanged.
  ApplyResult confirmPreview();
  // Reverts the open preview, bit for bit; nothing when none is open.
  void cancelPreview();

  bool canUndo() const;
  bool canRedo() const;
  void undo();                                        // throws KernelError at the root
  void redo(std::optional<EventId> child = std::nullopt);  // a child of head; default: last visited
  void checkout(EventId target);

  void subscribe(DocumentObserver* observer);
  void unsubscribe(DocumentObserver* observer);

 private:
  Document() = default;
  void moveHead(EventId target, ChangeKind kind);
  void applyEvent(const Event& e);
  void revertEvent(const Event& e);
  // A delta's mesh and state changes (not the DAG), both or neither.
  void applyDelta(const Delta& d);
  void revertDelta(const Delta& d);
  void notifyWill(const Change& change);
  void notifyDid(const Change& change);
  void refuseWhilePreviewing(const char* what) const;
  struct Run {
    Delta delta;
    std::string label;
    bool invertsElements = false;
  };
  // The operator's transaction, validated and committed into the mesh (not the DAG).
  Run run(const Operator& op, const Parameters& complete, const Selection& selection, const ApplyOptions& options);
  Event eventFor(const OperatorDeclaration& decl, const Parameters& complete, const Selection& selection,
                 const ApplyOptions& options, Run run) const;
  // The event's delta is already in the mesh: the DAG, the history, the observers.
  ApplyResult record(Event event);
  struct Preview;
  // Reverts the open preview (the mesh, then observers told) and hands it back.
  std::unique_ptr<Preview> revertPreview();

  Mesh mesh_;
  DocumentState state_;
  Dag dag_;
  History history_;
  std::vector<DocumentObserver*> observers_;
  std::unique_ptr<Preview> preview_;
};

std::int64_t nowMs();

}  // namespace hexforge::kernel
