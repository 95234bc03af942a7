#include "common/labels.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "common/refine_hexes.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

const OperatorDeclaration& Subdivide2::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.subdivide2",
      .label = "Subdivide 2×2×2",
      .description =
          "Global refinement: splits every hex into 2×2×2 hexes. New vertices sit at edge, face and cell midpoints "
          "(trilinear interpolation of the hex corners); neighbours share them, so a conforming mesh stays "
          "conforming.",
      .accepts = kSelectNothing,
      .selectionRequired = false,
      .shortcut = "Ctrl+0",
  };
  return d;
}

OperatorResult Subdivide2::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  std::vector<RefineJob> jobs;
  jobs.reserve(mesh.liveHexCount());
  for (HexId h = 0; h < mesh.hexCount(); ++h)
    if (mesh.isLive(h)) jobs.push_back({h, &kHexRotations[0]});
  refineHexes(tx, input.progress, kSubdivide2Template, jobs, declaration().id);
  return {"Subdivide " + count(jobs.size(), "hex", "hexes") + " 2×2×2"};
}

std::optional<WorkEstimate> Subdivide2::estimate(const OperatorInput&, const Mesh& mesh) const {
  return refinementEstimate(mesh, mesh.liveHexCount(), kSubdivide2Template);
}

}  // namespace hexforge::operators
