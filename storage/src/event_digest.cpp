#include "event_digest.hpp"

#include "sha256.hpp"

namespace hexforge::storage {


Digest digestOf(const Digest& previous, const StoredEventRow& row) {
  Sha256 h;
  h.bytes("hexforge-event-1", 16);
  h.bytes(previous.data(), previous.size());
  h.integer(row.id);
  h.integer(row.hasParent ? 1 : 0);
  h.integer(row.parent);
  h.text(row.operatorId);
  h.text(row.label);
  h.text(row.parameters);
  h.text(row.selection);
  h.text(row.plugin);
  h.integer(row.timeMs);
  h.integer(row.inverts);
  h.text(row.delta);
  h.integer(std::int64_t(row.operations.size()));
  for (const auto& op : row.operations) {
    h.integer(op.ordinal);
    h.text(op.kind);
    h.text(op.inputs);
    h.text(op.outputs);
  }
  return h.finish();
}

}  // namespace hexforge::storage
