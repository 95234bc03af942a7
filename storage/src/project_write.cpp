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
      insertHeadMove_(db.get(), "INSERT INTO head_moves(event, kind, time_ms) VALUES(?1, ?2, ?3)") {}

void ProjectWriter::writeEvent(const kernel::Event& e) {
  insertEvent_.bind(1, e.id);
  if (e.parent == kernel::kNone) insertEvent_.bindNull(2);
  else insertEvent_.bind(2, e.parent);
  insertEvent_.bindText(3, e.operatorId)
      .bindText(4, e.label)
      .bindText(5, kernel::toJson(e.parameters))
      .bindText(6, kernel::toJson(e.selection))
      .bindText(7, e.plugin)
      .bind(8, e.timeMs)
      .bind(9, e.invertsElements ? 1 : 0)
      .bindBlob(10, encodeDelta(e.delta))
      .run();
  for (std::size_t i = 0; i < e.delta.operations.size(); ++i) {
    const auto& op = e.delta.operations[i];
    insertOperation_.bind(1, e.id)
        .bind(2, std::int64_t(i))
        .bindText(3, op.kind)
        .bindBlob(4, encodeIds(op.inputs))
        .bindBlob(5, encodeIds(op.outputs))
        .run();
  }
}

void ProjectWriter::writeCheckpoint(kernel::EventId event, const kernel::Mesh& mesh, const kernel::Dag& dag) {
  insertCheckpoint_.bind(1, event).bindBlob(2, encodeMeshCheckpoint(mesh)).bindBlob(3, encodeDagCheckpoint(dag)).run();
}

void ProjectWriter::writeHeadMove(kernel::EventId event, const char* kind, std::int64_t timeMs) {
  insertHeadMove_.bind(1, event).bindText(2, kind).bind(3, timeMs).run();
}

}  // namespace hexforge::storage
