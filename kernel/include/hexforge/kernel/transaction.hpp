#pragma once
// A transaction is how operators change a mesh: every call takes effect immediately (so
// mesh() is the read view including pending changes) and is recorded in a Delta.
// commit() checks the invariants of DESIGN.md on everything the transaction touched —
// a cost proportional to the change, not to the mesh — and returns the delta; if the
// check fails, or the transaction is destroyed without commit (an exception unwinding
// through an operator), every change is rolled back and the mesh is bit-for-bit as
// before.

#include <string>
#include <unordered_map>
#include <vector>

#include "hexforge/kernel/delta.hpp"
#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::kernel {

struct TransactionOptions {
  // Inverted elements accepted from the start (raw kernel use: tests of deltas).
  bool mayInvertElements = false;
  // The operator's declaration says it may invert elements (free projection, a transform
  // with allow-inverted=true): it may then call allowInvertedElements() for this run, and
  // only a run that did records it in its event.
  bool mayAllowInvertedElements = false;
  // Kind of the DAG operation node that commit() adds for changes no explicit
  // addOperation() accounted for (born hexes without producer, removed hexes without
  // consumer). Empty: no automatic node (plain kernel use without a DAG).
  std::string operationKind;
  // Refuse two distinct vertices at one place on a non-conforming interface (a crack).
  // The document always checks; only raw kernel use (tests of adjacency and deltas with
  // geometry-blind edits) may turn it off.
  bool rejectCoincidentVertices = true;
};

class Transaction {
 public:
  // `state`: the document state beyond the mesh this transaction may change (groups, …)
  // and keeps up to date with the mesh (group_upkeep.hpp); nullptr: none (raw mesh use).
  explicit Transaction(Mesh& mesh, TransactionOptions options = {}, DocumentState* state = nullptr);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  const Mesh& mesh() const { return mesh_; }
  // What is recorded so far; until commit() its moves may name a vertex more than once.
  const Delta& pending() const { return delta_; }
  const TransactionOptions& options() const { return options_; }

  // Announces roughly how many vertices and hexes this transaction will create.
  void reserve(std::size_t vertices, std::size_t hexes);
  VertexId addVertex(Vec3 position);  // by value: callers pass references into the mesh
  void moveVertex(VertexId vertex, Vec3 position);
  // Announces roughly how many more moveVertex calls will come (one big reallocation).
  void reserveMoves(std::size_t moves);
  HexId addHex(HexVertices vertices);
  void removeHex(HexId hex);
  // Records a DAG operation node: `inputs` are hexes that existed before it (in the mesh
  // before the transaction, or produced by an earlier node of this transaction),
  // `outputs` hexes born in this transaction and not yet produced by another node.
  void addOperation(std::string kind, std::vector<HexId> inputs, std::vector<HexId> outputs);
  // ---- document state (KernelError when the transaction has none) ----
  const DocumentState& state() const;
  bool hasState() const { return state_ != nullptr; }
  // "" removes the record.
  void setRecord(const std::string& key, std::string value);
  void addToSet(SetId set, std::uint32_t element);       // no-op when already there
  void removeFromSet(SetId set, std::uint32_t element);  // no-op when absent
  // Brings a blob into the state for the records that will refer to it (no-op when this
  // transaction already brought it).
  void addBlob(BlobPtr blob);
  // A side set's face that a new hex covers moves to the face the new hex shows outwards
  // (an extrusion's cap, a layer's outside); false: the face just leaves its side sets.
  void carryCoveredFaceGroups(bool carry) { carryCoveredFaces_ = carry; }
  bool carriesCoveredFaceGroups() const { return carryCoveredFaces_; }

  // Skips the orientation check at commit; KernelError unless the options permit it.
  void allowInvertedElements();
  bool invertedElementsAllowed() const { return options_.mayInvertElements || invertedAllowed_; }

  // Validates and closes the transaction; throws InvariantViolation after rollback.
  Delta commit();
  void rollback();
  bool open() const { return open_; }

 private:
  void requireOpen() const;
  void checkTouched() const;

  Mesh& mesh_;
  TransactionOptions options_;
  DocumentState* state_ = nullptr;
  bool carryCoveredFaces_ = true;
  Delta delta_;
  void addAutomaticOperation();

  // Moves are appended as they come (no lookup per move: a transform of 100K vertices
  // makes 100K); commit() merges repeated moves of one vertex, which only happens when
  // they did not come in ascending vertex order.
  void mergeRepeatedMoves();
  bool movesAscending_ = true;
  std::vector<std::uint8_t> produced_;  // per born hex: a node of this transaction produced it
  std::unordered_map<HexId, bool> consumed_;  // hexes some node of this transaction consumed
  bool open_ = true;
  bool invertedAllowed_ = false;
};

}  // namespace hexforge::kernel
