#include "hexforge/kernel/dag.hpp"

#include <algorithm>
#include <string>

#include "hexforge/kernel/delta.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::kernel {

std::vector<OperationId> Dag::consumersOf(HexId h) const {
  std::vector<OperationId> out;
  if (h >= firstConsumer_.size()) return out;
  for (std::uint32_t l = firstConsumer_[h]; l != kNone; l = links_[l].next) out.push_back(links_[l].operation);
  std::reverse(out.begin(), out.end());  // lists are newest first
  return out;
}

std::vector<HexId> Dag::childrenOf(HexId h) const {
  std::vector<HexId> out;
  for (OperationId op : consumersOf(h))
    for (HexId c : operations_[op].outputs) out.push_back(c);
  return out;
}

std::vector<HexId> Dag::descendantsOf(HexId h) const {
  std::vector<std::uint8_t> seen(producer_.size(), 0);
  std::vector<HexId> stack{h}, out;
  while (!stack.empty()) {
    const HexId x = stack.back();
    stack.pop_back();
    for (HexId c : childrenOf(x))
      if (!seen[c]) {
        seen[c] = 1;
        out.push_back(c);
        stack.push_back(c);
      }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<OperationId> Dag::operationsOfEvent(EventId e) const {
  // Operations are appended event by event, so one event's nodes are contiguous; the
  // newest events are at the end, which is where callers usually look.
  std::vector<OperationId> out;
  for (std::size_t i = operations_.size(); i-- > 0;) {
    if (operationEvent_[i] == e) out.push_back(OperationId(i));
    else if (!out.empty()) break;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

namespace {
std::string opName(const DagOperation& op) { return "DAG operation '" + op.kind + "'"; }
}  // namespace

void Dag::popOperation() {
  const DagOperation& op = operations_.back();
  for (HexId h : op.outputs) producer_[h] = kNone;
  // This operation's links are the newest, at the front of each input's list and at the
  // end of links_.
  for (std::size_t k = op.inputs.size(); k-- > 0;) {
    const HexId h = op.inputs[k];
    firstConsumer_[h] = links_[firstConsumer_[h]].next;
    links_.pop_back();
  }
  operations_.pop_back();
  operationEvent_.pop_back();
}

void Dag::apply(const Delta& delta, EventId event, std::size_t hexCountAfter) {
  const std::size_t before = producer_.size();
  if (delta.firstHex != before || before + delta.bornHexes.size() != hexCountAfter)
    throw DeltaMismatch("DAG holds " + std::to_string(before) + " elements, the delta starts at hex " +
                        std::to_string(delta.firstHex));
  const std::size_t opsBefore = operations_.size();
  producer_.resize(hexCountAfter, kNone);
  firstConsumer_.resize(hexCountAfter, kNone);
  try {
    for (const DagOperation& op : delta.operations) {
      for (HexId h : op.inputs)
        if (h >= hexCountAfter || producer_[h] == kNone)
          throw DeltaMismatch(opName(op) + " consumes hex " + std::to_string(h) + ", which does not exist yet");
      for (HexId h : op.outputs)
        if (h < before || h >= hexCountAfter || producer_[h] != kNone)
          throw DeltaMismatch(opName(op) + " produces hex " + std::to_string(h) + ", which this event did not create");
      const OperationId id = OperationId(operations_.size());
      for (HexId h : op.inputs) {
        links_.push_back({id, firstConsumer_[h]});
        firstConsumer_[h] = std::uint32_t(links_.size() - 1);
      }
      for (HexId h : op.outputs) producer_[h] = id;
      operations_.push_back(op);
      operationEvent_.push_back(event);
    }
    for (std::size_t h = before; h < hexCountAfter; ++h)
      if (producer_[h] == kNone)
        throw DeltaMismatch("hex " + std::to_string(h) + " was created without a DAG operation");
  } catch (...) {
    while (operations_.size() > opsBefore) popOperation();
    producer_.resize(before);
    firstConsumer_.resize(before);
    throw;
  }
}

void Dag::revert(const Delta& delta) {
  if (operations_.size() < delta.operations.size() || producer_.size() != delta.firstHex + delta.bornHexes.size())
    throw DeltaMismatch("DAG does not end with this delta's operations");
  for (std::size_t i = delta.operations.size(); i-- > 0;) popOperation();
  producer_.resize(delta.firstHex);
  firstConsumer_.resize(delta.firstHex);
}

Dag Dag::rebuild(const std::vector<std::pair<EventId, DagOperation>>& operations, std::size_t hexCount) {
  Dag dag;
  dag.producer_.assign(hexCount, kNone);
  dag.firstConsumer_.assign(hexCount, kNone);
  for (const auto& [event, op] : operations) {
    const OperationId id = OperationId(dag.operations_.size());
    for (HexId h : op.inputs) {
      if (h >= hexCount || dag.producer_[h] == kNone)
        throw DeltaMismatch(opName(op) + " of event " + std::to_string(event) + " consumes hex " + std::to_string(h) +
                            " before it exists");
      dag.links_.push_back({id, dag.firstConsumer_[h]});
      dag.firstConsumer_[h] = std::uint32_t(dag.links_.size() - 1);
    }
    for (HexId h : op.outputs) {
      if (h >= hexCount || dag.producer_[h] != kNone)
        throw DeltaMismatch(opName(op) + " of event " + std::to_string(event) + " produces hex " + std::to_string(h) +
                            " twice or out of range");
      dag.producer_[h] = id;
    }
    dag.operations_.push_back(op);
    dag.operationEvent_.push_back(event);
  }
  for (std::size_t h = 0; h < hexCount; ++h)
    if (dag.producer_[h] == kNone) throw DeltaMismatch("hex " + std::to_string(h) + " has no DAG operation");
  return dag;
}

std::vector<std::string> Dag::checkConsistency(const Mesh& mesh) const {
  std::vector<std::string> out;
  if (producer_.size() != mesh.hexCount()) {
    out.push_back("DAG has " + std::to_string(producer_.size()) + " elements, the mesh " +
                  std::to_string(mesh.hexCount()) + " hexes");
    return out;
  }
  for (OperationId op = 0; op < operations_.size(); ++op)
    for (HexId h : operations_[op].outputs)
      if (producer_[h] != op) out.push_back("hex " + std::to_string(h) + ": producer disagrees with operation " +
                                            std::to_string(op));
  for (HexId h = 0; h < mesh.hexCount(); ++h) {
    if (producer_[h] == kNone) out.push_back("hex " + std::to_string(h) + " has no producing operation");
    if (!mesh.isLive(h) && firstConsumer_[h] == kNone)
      out.push_back("hex " + std::to_string(h) + " is dead but no operation consumed it");
  }
  return out;
}

}  // namespace hexforge::kernel
