#include "hexforge/kernel/transaction.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "group_upkeep.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/kernel/invariants.hpp"

namespace hexforge::kernel {

Transaction::Transaction(Mesh& mesh, TransactionOptions options, DocumentState* state)
    : mesh_(mesh), options_(options), state_(state) {
  if (mesh_.openTransaction_) throw KernelError("a transaction is already open on this mesh");
  mesh_.openTransaction_ = this;
  delta_.firstVertex = VertexId(mesh_.vertexCount());
  delta_.firstHex = HexId(mesh_.hexCount());
}

Transaction::~Transaction() {
  if (open_) rollback();
}

void Transaction::requireOpen() const {
  if (!open_) throw KernelError("transaction is already closed");
}

void Transaction::reserve(std::size_t vertices, std::size_t hexes) {
  requireOpen();
  mesh_.reserve(mesh_.vertexCount() + vertices, mesh_.hexCount() + hexes);
  reserveGrowing(delta_.addedVertices, delta_.addedVertices.size() + vertices);
  reserveGrowing(delta_.bornHexes, delta_.bornHexes.size() + hexes);
  reserveGrowing(delta_.bornLive, delta_.bornLive.size() + hexes);
  reserveGrowing(produced_, produced_.size() + hexes);
}

void Transaction::reserveMoves(std::size_t moves) {
  requireOpen();
  reserveHuge(delta_.moves, delta_.moves.size() + moves);
}

VertexId Transaction::addVertex(Vec3 p) {
  requireOpen();
  if (!p.allFinite()) throw InvariantViolation("new vertex has a non-finite coordinate");
  const VertexId v = mesh_.pushVertex(p);
  delta_.addedVertices.push_back(p);
  return v;
}

void Transaction::moveVertex(VertexId v, Vec3 p) {
  requireOpen();
  if (!mesh_.hasVertex(v)) throw InvariantViolation("cannot move vertex " + std::to_string(v) + ": it does not exist");
  if (!p.allFinite())
    throw InvariantViolation("cannot move vertex " + std::to_string(v) + " to a non-finite position");
  if (v >= delta_.firstVertex) {
    // A vertex born in this transaction just gets a different birth position.
    delta_.addedVertices[v - delta_.firstVertex] = p;
  } else {
    if (!delta_.moves.empty() && delta_.moves.back().vertex >= v) movesAscending_ = false;
    delta_.moves.push_back({v, mesh_.position(v), p});
  }
  mesh_.setPosition(v, p);
}

HexId Transaction::addHex(HexVertices verts) {
  requireOpen();
  const HexId h = mesh_.pushHex(verts, true);
  delta_.bornHexes.push_back(verts);
  delta_.bornLive.push_back(1);
  produced_.push_back(0);
  return h;
}

void Transaction::removeHex(HexId h) {
  requireOpen();
  if (!mesh_.isLive(h)) throw InvariantViolation("cannot remove hex " + std::to_string(h) + ": it is not live");
  mesh_.killHex(h);
  if (h >= delta_.firstHex) {
    delta_.bornLive[h - delta_.firstHex] = 0;
  } else {
    delta_.killedHexes.push_back(h);
  }
}

const DocumentState& Transaction::state() const {
  if (!state_) throw KernelError("this transaction has no document state (groups) to read or change");
  return *state_;
}

void Transaction::setRecord(const std::string& key, std::string value) {
  requireOpen();
  const DocumentState& current = state();
  RecordEdit edit{.key = key, .before = std::string(current.record(key)), .after = std::move(value)};
  if (edit.before == edit.after) return;
  state_->apply(edit);
  delta_.records.push_back(std::move(edit));
}

void Transaction::addToSet(SetId set, std::uint32_t element) {
  requireOpen();
  if (state().contains(set, element)) return;
  const SetEdit edit{.set = set, .element = element, .added = true};
  state_->apply(edit);
  delta_.setEdits.push_back(edit);
}

void Transaction::removeFromSet(SetId set, std::uint32_t element) {
  requireOpen();
  if (!state().contains(set, element)) return;
  const SetEdit edit{.set = set, .element = element, .added = false};
  state_->apply(edit);
  delta_.setEdits.push_back(edit);
}

void Transaction::addBlob(BlobPtr blob) {
  requireOpen();
  state();
  if (!blob) throw KernelError("no blob to add");
  for (const BlobRef& held : delta_.blobs)
    if (held.digest() == blob->digest) return;
  BlobRef ref{.blob = std::move(blob)};
  state_->apply(ref);
  delta_.blobs.push_back(std::move(ref));
}

void Transaction::checkTouched() const {
  InvariantOptions opts;
  opts.requirePositiveJacobian = !invertedElementsAllowed();
  opts.rejectCoincidentVertices = options_.rejectCoincidentVertices;
  auto problems = checkDelta(mesh_, delta_, opts);
  if (problems.empty()) return;
  std::string message = problems.front();
  if (problems.size() > 1) message += " (and " + std::to_string(problems.size() - 1) + " more problems)";
  throw InvariantViolation(message);
}

void Transaction::allowInvertedElements() {
  requireOpen();
  if (!options_.mayInvertElements && !options_.mayAllowInvertedElements)
    throw KernelError("inverted elements are only allowed for an operator whose declaration says mayInvertElements");
  invertedAllowed_ = true;
}

void Transaction::addOperation(std::string kind, std::vector<HexId> inputs, std::vector<HexId> outputs) {
  requireOpen();
  for (HexId h : inputs) {
    const bool preExisting = h < delta_.firstHex;
    const bool producedEarlier = !preExisting && h < mesh_.hexCount() && produced_[h - delta_.firstHex];
    if (!preExisting && !producedEarlier)
      throw KernelError("DAG operation '" + kind + "' consumes hex " + std::to_string(h) +
                        ", which no earlier operation produced");
  }
  for (HexId h : outputs) {
    if (h < delta_.firstHex || h >= mesh_.hexCount())
      throw KernelError("DAG operation '" + kind + "' produces hex " + std::to_string(h) +
                        ", which this transaction did not create");
    if (produced_[h - delta_.firstHex])
      throw KernelError("DAG operation '" + kind + "' produces hex " + std::to_string(h) + " a second time");
  }
  for (HexId h : outputs) produced_[h - delta_.firstHex] = 1;
  for (HexId h : inputs) consumed_[h] = true;
  delta_.operations.push_back({std::move(kind), std::move(inputs), std::move(outputs)});
}

void Transaction::addAutomaticOperation() {
  if (options_.operationKind.empty()) return;
  DagOperation produce{options_.operationKind, {}, {}}, discard{options_.operationKind, {}, {}};
  for (HexId h : delta_.killedHexes)
    if (!consumed_.count(h)) produce.inputs.push_back(h);
  for (std::size_t i = 0; i < delta_.bornHexes.size(); ++i) {
    const HexId h = HexId(delta_.firstHex + i);
    if (!produced_[i]) produce.outputs.push_back(h);
    // Intermediate hexes the operator created and removed again: consumed by a second
    // node, after the one that produced them.
    if (!delta_.bornLive[i] && !consumed_.count(h)) discard.inputs.push_back(h);
  }
  if (!produce.inputs.empty() || !produce.outputs.empty()) delta_.operations.push_back(std::move(produce));
  if (!discard.inputs.empty()) delta_.operations.push_back(std::move(discard));
}

void Transaction::mergeRepeatedMoves() {
  if (movesAscending_) return;
  auto& moves = delta_.moves;
  std::vector<std::uint32_t> order(moves.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return moves[a].vertex < moves[b].vertex; });
  // One move per vertex: from its first position to its last, kept where the vertex
  // first moved (the order the delta always had).
  std::vector<std::uint32_t> firsts;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && moves[order[j + 1]].vertex == moves[order[i]].vertex) ++j;
    moves[order[i]].to = moves[order[j]].to;
    firsts.push_back(order[i]);
    i = j + 1;
  }
  std::sort(firsts.begin(), firsts.end());
  std::vector<VertexMove> merged;
  merged.reserve(firsts.size());
  for (std::uint32_t i : firsts) merged.push_back(moves[i]);
  moves = std::move(merged);
  movesAscending_ = true;
}

Delta Transaction::commit() {
  requireOpen();
  try {
    mergeRepeatedMoves();
    checkTouched();
    addAutomaticOperation();
    if (state_ && state_->anySets()) keepGroupsUpToDate(*this, mesh_, *state_, delta_);
  } catch (...) {
    rollback();
    throw;
  }
  open_ = false;
  mesh_.openTransaction_ = nullptr;
  return std::move(delta_);
}

void Transaction::rollback() {
  if (!open_) return;
  // Kills and births may have interleaved while the transaction ran; undoing them in
  // delta order is still exact, because the state before the transaction was valid.
  if (state_) state_->revert(delta_);
  mesh_.revertSteps(delta_);
  open_ = false;
  mesh_.openTransaction_ = nullptr;
}

}  // namespace hexforge::kernel
