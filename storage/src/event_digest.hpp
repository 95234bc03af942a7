#pragma once
// Tamper evidence for the events of a project (schema 3). Each event's stored row — every
// column, its delta blob, its DAG operations — is hashed (SHA-256) together with the
// digest of the event before it, so that changing a byte of an event, deleting or
// reordering events, breaks the chain from there on; meta.chain_head holds the newest
// event's digest, so deleting the last event shows too. Not a signature (anyone can
// recompute a chain): it catches damage and careless edits, never lets them pass quietly.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/blob.hpp"

namespace hexforge::storage {

using Digest = kernel::BlobDigest;

// The fields of one stored event, as the project holds them.
struct StoredEventRow {
  std::int64_t id = 0;
  bool hasParent = false;
  std::int64_t parent = 0;
  std::string_view operatorId, label, parameters, selection, plugin;
  std::int64_t timeMs = 0;
  std::int64_t inverts = 0;
  std::string_view delta;
  struct Operation {
    std::int64_t ordinal;
    std::string_view kind, inputs, outputs;
  };
  std::vector<Operation> operations;
};

Digest digestOf(const Digest& previous, const StoredEventRow& row);
inline constexpr Digest kNoDigest{};  // before the root

using kernel::toHex;
// False when `text` is not 64 hex digits.
inline bool fromHex(std::string_view text, Digest& out) { return kernel::parseDigest(text, out); }

}  // namespace hexforge::storage
