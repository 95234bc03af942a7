#pragma once
// Appending to a project file: prepared once per connection, reused for every event
// (re-preparing would cost more than the insert itself).

#include <cstdint>

#include "hexforge/kernel/document.hpp"
#include "event_digest.hpp"
#include "sqlite_db.hpp"

namespace hexforge::storage {

class ProjectWriter {
 public:
  explicit ProjectWriter(sql::Database& db);

  // The checksum chain continues from the file's newest event (meta.chain_head); a new
  // file's writer starts before the root.
  void continueChain();

  sql::Database& db() { return db_; }

  // The event row and its DAG operations.
  void writeEvent(const kernel::Event& event);
  void writeCheckpoint(kernel::EventId event, const kernel::Mesh& mesh, const kernel::Dag& dag);
  void writeHeadMove(kernel::EventId event, const char* kind, std::int64_t timeMs);

 private:
  sql::Database& db_;
  sql::Statement insertEvent_;
  sql::Statement insertOperation_;
  sql::Statement insertCheckpoint_;
  sql::Statement insertHeadMove_;
  sql::Statement insertDigest_;
  sql::Statement setChainHead_;
  sql::Statement insertBlob_;
  Digest chain_ = kNoDigest;
};

}  // namespace hexforge::storage
