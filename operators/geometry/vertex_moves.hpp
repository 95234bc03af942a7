#pragma once
// The one way the geometry operators commit vertex moves: refuse a move that would crack
// a non-conforming interface, make the moves, then refuse any hex they invert unless the
// run was told to accept that (then the transaction, and so the event, records it).

#include <string>
#include <utility>
#include <vector>

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/transaction.hpp"

namespace hexforge::operators {

// The `allow-inverted` parameter every vertex-moving operator declares, and what its
// estimate says (nothing new is made).
inline const kernel::ParamDeclaration kAllowInvertedParameter{
    .name = "allow-inverted",
    .type = kernel::ParamType::Bool,
    .defaultValue = false,
    .help = "accept hexes the move inverts (recorded in the event)"};
inline kernel::WorkEstimate vertexMovesEstimate(const kernel::Mesh& mesh) {
  return {.newHexes = 0, .newVertices = 0, .liveHexesAfter = mesh.liveHexCount()};
}

struct VertexMove {
  kernel::VertexId vertex;
  kernel::Vec3 to;
};

// `moves` name distinct vertices. Throws KernelError prefixed with `operatorId`, with the
// transaction's changes left for its rollback. Returns the live hexes around the moves.
std::vector<kernel::HexId> commitVertexMoves(kernel::Transaction& tx, const std::vector<VertexMove>& moves,
                                             bool allowInverted, const std::string& operatorId);

// Throws when a boundary face around `moved` has vertices hanging on it and the move
// takes some but not all of its corners and hanging vertices (one affine map for all of
// them keeps the hanging points on the face).
void refuseCrackingMoves(const kernel::Mesh& mesh, const std::vector<kernel::VertexId>& moved,
                         const std::vector<kernel::HexId>& around, const std::string& operatorId);

}  // namespace hexforge::operators
