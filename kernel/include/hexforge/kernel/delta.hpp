#pragma once
// A Delta is the only way a mesh changes. It is self-contained: applied to the state it
// was recorded on it produces the new state, and revert() restores the old one bit for
// bit. Application order: new vertices, moves, kills of pre-existing hexes, new hexes;
// then the document state beyond the mesh (blobs, records, then set edits).

#include <cstdint>
#include <string>
#include <vector>

#include "hexforge/kernel/blob.hpp"
#include "hexforge/kernel/dag.hpp"
#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

struct VertexMove {
  VertexId vertex = kNone;
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::Zero();
  friend bool operator==(const VertexMove&, const VertexMove&) = default;
};

// Document state beyond the mesh (document_state.hpp) changes by these. A record is a
// small value under a key ("group/3" → a group's kind and name); "" means absent.
struct RecordEdit {
  std::string key;
  std::string before;
  std::string after;
  friend bool operator==(const RecordEdit&, const RecordEdit&) = default;
};

// An element set (a group's members) gains or loses one element: a hex id, a packed face
// (hex * 6 + local face) or a vertex id, by the set's kind.
using SetId = std::uint32_t;
struct SetEdit {
  SetId set = 0;
  std::uint32_t element = 0;
  bool added = true;  // false: removed
  friend bool operator==(const SetEdit&, const SetEdit&) = default;
};

struct Delta {
  VertexId firstVertex = 0;          // id of addedVertices[0] (= vertex count before)
  std::vector<Vec3> addedVertices;   // final positions of the vertices created
  std::vector<VertexMove> moves;     // pre-existing vertices, at most one entry each
  std::vector<HexId> killedHexes;    // pre-existing hexes removed
  HexId firstHex = 0;                // id of bornHexes[0] (= hex count before)
  std::vector<HexVertices> bornHexes;
  // A hex created and removed inside one transaction is born dead: it keeps its id
  // (the DAG can name it) but never enters the adjacency.
  std::vector<std::uint8_t> bornLive;
  // DAG operation nodes this change adds (the mesh ignores them; the Dag applies them).
  std::vector<DagOperation> operations;
  // Document state: applied in order after the mesh changes, reverted in reverse order.
  std::vector<RecordEdit> records;
  std::vector<SetEdit> setEdits;
  // Blobs the records refer to (a target's triangles): the state holds each while some
  // delta on the path to it brought it. A project stores the bytes once, by digest.
  std::vector<BlobRef> blobs;

  bool empty() const {
    return addedVertices.empty() && moves.empty() && killedHexes.empty() && bornHexes.empty() && operations.empty() &&
           records.empty() && setEdits.empty() && blobs.empty();
  }
  bool changesState() const { return !records.empty() || !setEdits.empty() || !blobs.empty(); }
  friend bool operator==(const Delta&, const Delta&) = default;
};

}  // namespace hexforge::kernel
