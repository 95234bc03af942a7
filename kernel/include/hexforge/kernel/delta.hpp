#pragma once
// A Delta is the only way a mesh changes. It is self-contained: applied to the state it
// was recorded on it produces the new state, and revert() restores the old one bit for
// bit. Application order: new vertices, moves, kills of pre-existing hexes, new hexes.

#include <cstdint>
#include <vector>

#include "hexforge/kernel/dag.hpp"
#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

struct VertexMove {
  VertexId vertex = kNone;
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::Zero();
  friend bool operator==(const VertexMove&, const VertexMove&) = default;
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

  bool empty() const {
    return addedVertices.empty() && moves.empty() && killedHexes.empty() && bornHexes.empty() && operations.empty();
  }
  friend bool operator==(const Delta&, const Delta&) = default;
};

}  // namespace hexforge::kernel
