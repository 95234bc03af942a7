#include <algorithm>

#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

const OperatorDeclaration& Remove::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.remove",
      .label = "Remove",
      .description =
          "Removes the selected hexes; with vertices or edges selected, every hex incident to them. The result may "
          "have holes, cavities or several components; at least one hex must remain.",
      .accepts = kSelectHexes | kSelectEdges | kSelectVertices,
      .selectionRequired = true,
      .shortcut = "Del",
  };
  return d;
}

OperatorResult Remove::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  const Selection& s = input.selection;
  std::vector<HexId> doomed = s.hexes;
  for (VertexId v : s.vertices) mesh.forEachCorner(v, [&](HexId h, int) { doomed.push_back(h); });
  for (const auto& [a, b] : s.edges)
    for (HexId h : mesh.hexesAroundEdge(a, b)) doomed.push_back(h);
  std::sort(doomed.begin(), doomed.end());
  doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
  if (doomed.size() >= mesh.liveHexCount())
    throw KernelError("core.remove: cannot remove all hexes; at least one must remain (the selection covers all " +
                      count(mesh.liveHexCount(), "hex", "hexes") + ")");
  for (HexId h : doomed) tx.removeHex(h);
  const std::size_t n = doomed.size();
  tx.addOperation(declaration().id, std::move(doomed), {});
  return {"Remove " + count(n, "hex", "hexes")};
}

std::optional<WorkEstimate> Remove::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.newHexes = 0, .newVertices = 0, .liveHexesAfter = mesh.liveHexCount()};  // an upper bound
}

}  // namespace hexforge::operators
