#include "project_write.hpp"

#include "hexforge/storage/blob_codec.hpp"

namespace hexforge::storage {

ProjectWriter::ProjectWriter(sql::Database& db)
    : db_(db),
      insertEvent_(db.get(),
                   "INSERT INTO events(id, parent, operator, label, parameters, selection, plugin, time_ms, inverts, "
                   "delta) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)"),
      insertOperation_(db.get(),
                       "INSERT INTO dag_operations(event, ordinal, kind, inputs, outputs) VALUES(?1, ?2, ?3, ?4, ?5)"),
      insertCheckpoint_(db.get(), "INSERT INTO checkpoints(event, mesh, dag) VALUES(?1, ?2, ?3)"),
      insertHeadMove_(db.get(), "INSERT INTO head_moves(event, kind, time_ms) VALUES(?1, ?2, ?3)"),
      insertDigest_(db.get(), "INSERT INTO event_digests(event, digest) VALUES(?1, ?2)"),
      setChainHead_(db.get(), "INSERT OR REPLACE INTO meta(key, value) VALUES('chain_head', ?1)"),
      insertBlob_(db.get(), "INSERT OR IGNORE INTO blobs(digest, kind, data) VALUES(?1, ?2, ?3)") {}

void ProjectWriter::continueChain() {
  sql::Statement s(db_.get(), "SELECT value FROM meta WHERE key = 'chain_head'");
  if (!s.step() || !fromHex(s.text(0), chain_)) throw sql::Error("the project has no checksum chain to continue", SQLITE_CORRUPT);
}

void ProjectWriter::writeEvent(const kernel::Event& e) {
  // The stored values, kept: the checksum covers exactly what the file holds.
  const std::string parameters = kernel::toJson(e.parameters), selection = kernel::toJson(e.selection);
  const std::string delta = encodeDelta(e.delta);
  insertEvent_.bind(1, e.id);
  if (e.parent == kernel::kNone) insertEvent_.bindNull(2);
  else insertEvent_.bind(2, e.parent);
  insertEvent_.bindText(3, e.operatorId)
      .bindText(4, e.label)
      .bindText(5, parameters)
      .bindText(6, selection)
      .bindText(7, e.plugin)
      .bind(8, e.timeMs)
      .bind(9, e.invertsElements ? 1 : 0)
      .bindBlob(10, delta)
      .run();
  StoredEventRow row{.id = e.id,
                     .hasParent = e.parent != kernel::kNone,
                     .parent = e.parent == kernel::kNone ? 0 : std::int64_t(e.parent),
                     .operatorId = e.operatorId,
                     .label = e.label,
                     .parameters = parameters,
                     .selection = selection,
                     .plugin = e.plugin,
                     .timeMs = e.timeMs,
                     .inverts = e.invertsElements ? 1 : 0,
                     .delta = delta,
                     .operations = {}};
  std::vector<std::pair<std::string, std::string>> blobs(e.delta.operations.size());
  for (std::size_t i = 0; i < e.delta.operations.size(); ++i) {
    const auto& op = e.delta.operations[i];
    blobs[i] = {encodeIds(op.inputs), encodeIds(op.outputs)};
    insertOperation_.bind(1, e.id).bind(2, std::int64_t(i)).bindText(3, op.kind).bindBlob(4, blobs[i].first).bindBlob(5, blobs[i].second).run();
    row.operations.push_back({std::int64_t(i), op.kind, blobs[i].first, blobs[i].second});
  }
  // Content-addressed: a blob already stored (an earlier event brought it) is not again.
  for (const kernel::BlobRef& ref : e.delta.blobs)
    insertBlob_
        .bindBlob(1, std::string_view(reinterpret_cast<const char*>(ref.digest().data()), ref.digest().size()))
        .bindText(2, ref.blob->kind)
        .bindBlob(3, ref.blob->bytes)
        .run();
  const Digest next = digestOf(chain_, row);
  insertDigest_.bind(1, e.id).bindBlob(2, std::string_view(reinterpret_cast<const char*>(next.data()), next.size())).run();
  setChainHead_.bindText(1, toHex(next)).run();
  chain_ = next;  // only now: a failed write (rolled back) leaves the chain where the file has it
}

void ProjectWriter::writeCheckpoint(kernel::EventId event, const kernel::Mesh& mesh, const kernel::Dag& dag) {
  insertCheckpoint_.bind(1, event).bindBlob(2, encodeMeshCheckpoint(mesh)).bindBlob(3, encodeDagCheckpoint(dag)).run();
}

void ProjectWriter::writeHeadMove(kernel::EventId event, const char* kind, std::int64_t timeMs) {
  insertHeadMove_.bind(1, event).bindText(2, kind).bind(3, timeMs).run();
}

}  // namespace hexforge::storage
