#include "common/labels.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "common/refine_hexes.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

const OperatorDeclaration& Refine3::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.refine3",
      .label = "Refine 3×3×3",
      .description =
          "Local refinement: splits the selected hexes (every hex when nothing is selected) into 3×3×3 hexes. "
          "Selected neighbours share their new vertices; next to hexes that stay coarse the new vertices hang (Make "
          "conforming removes them).",
      .accepts = kSelectHexes,
      .selectionRequired = false,
      .shortcut = "H",
  };
  return d;
}

OperatorResult Refine3::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  std::vector<HexId> hexes = input.selection.hexes;
  if (hexes.empty())
    for (HexId h = 0; h < mesh.hexCount(); ++h)
      if (mesh.isLive(h)) hexes.push_back(h);
  std::vector<RefineJob> jobs;
  for (HexId h : sortedUnique(std::move(hexes))) jobs.push_back({h, &kHexRotations[0]});
  refineHexes(tx, input.progress, kRefine3Template, jobs, declaration().id);
  return {"Refine " + count(jobs.size(), "hex", "hexes") + " 3×3×3"};
}

std::optional<WorkEstimate> Refine3::estimate(const OperatorInput& input, const Mesh& mesh) const {
  const std::size_t jobs = input.selection.hexes.empty() ? mesh.liveHexCount() : sortedUnique(input.selection.hexes).size();
  return refinementEstimate(mesh, jobs, kRefine3Template);
}

}  // namespace hexforge::operators
