#include "geometry/vertex_moves.hpp"

#include <algorithm>
#include <cstdio>

#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/kernel/statistics.hpp"

namespace hexforge::operators {

using namespace kernel;

void refuseCrackingMoves(const Mesh& mesh, const std::vector<VertexId>& moved, const std::vector<HexId>& around,
                         const std::string& operatorId) {
  auto isMoved = [&](VertexId v) { return std::binary_search(moved.begin(), moved.end(), v); };
  for (HexId h : around)
    for (std::uint8_t f = 0; f < 6; ++f) {
      const FaceRef face{h, f};
      if (!mesh.isBoundaryFace(face)) continue;
      const auto q = mesh.faceVertices(face);
      if (std::none_of(q.begin(), q.end(), isMoved)) continue;
      const auto hanging = verticesHangingOn(mesh, face);
      if (hanging.empty()) continue;
      if (std::all_of(q.begin(), q.end(), isMoved) && std::all_of(hanging.begin(), hanging.end(), isMoved)) continue;
      throw KernelError(operatorId + ": face " + faceName(face) + " has " + count(hanging.size(), "vertex", "vertices") +
                        " hanging on it (vertex " + std::to_string(hanging.front()) +
                        "): moving only part of a non-conforming interface would open a crack. Run make-conforming "
                        "first, or select both sides of the interface");
    }
}

std::vector<HexId> commitVertexMoves(Transaction& tx, const std::vector<VertexMove>& moves, bool allowInverted,
                                     const std::string& operatorId) {
  const Mesh& mesh = tx.mesh();
  std::vector<VertexId> moved;
  moved.reserve(moves.size());
  for (const VertexMove& m : moves) {
    if (!m.to.allFinite())
      throw KernelError(operatorId + ": vertex " + std::to_string(m.vertex) + " would move to a non-finite position");
    moved.push_back(m.vertex);
  }
  if (!std::is_sorted(moved.begin(), moved.end())) std::sort(moved.begin(), moved.end());
  const std::vector<HexId> around = mesh.hexesAroundVertices(moved);
  refuseCrackingMoves(mesh, moved, around, operatorId);
  for (const VertexMove& m : moves) tx.moveVertex(m.vertex, m.to);
  if (allowInverted) {
    tx.allowInvertedElements();
    return around;
  }
  for (HexId h : around)
    if (!cornersPositive(mesh.cornerPositions(h))) {
      throw KernelError(operatorId + ": the move would invert hex " + std::to_string(h) + " (scaled Jacobian " +
                        number(scaledJacobian(mesh, h), "%.3g") +
                        "); move less, or pass allow-inverted=true to accept inverted hexes");
    }
  return around;
}

}  // namespace hexforge::operators
