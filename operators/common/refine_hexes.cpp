#include "common/refine_hexes.hpp"

#include <algorithm>
#include <stdexcept>

#include "common/lattice_vertices.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

using kernel::HexId;
using kernel::HexVertices;

namespace {
constexpr std::size_t kCheckpointEvery = 4096;  // jobs between cancellation checks
}

kernel::WorkEstimate refinementEstimate(const kernel::Mesh& mesh, std::size_t jobs, const RefinementTemplate& tpl) {
  // New points per refined hex when its neighbours are refined too: its own interior
  // lattice points, half of each face's (shared by two hexes) and a quarter of each
  // edge's (shared by about four), plus 10% for boundaries.
  const double m = tpl.resolution - 1;
  const double pointsPerHex = 1.1 * (m * m * m + 3 * m * m + 3 * m);
  kernel::WorkEstimate e;
  e.newHexes = jobs * tpl.children.size();
  e.newVertices = std::size_t(double(jobs) * pointsPerHex);
  e.liveHexesAfter = mesh.liveHexCount() - std::min(jobs, mesh.liveHexCount()) + e.newHexes;
  return e;
}

std::vector<std::vector<HexId>> refineHexes(kernel::Transaction& tx, const kernel::Progress& progress,
                                            const RefinementTemplate& tpl, const std::vector<RefineJob>& jobs,
                                            const std::string& kind, const PointIndex* known) {
  const auto patternOf = [&](const RefineJob& j) -> const RefinementTemplate& { return j.pattern ? *j.pattern : tpl; };
  for (const RefineJob& j : jobs)
    if (patternOf(j).resolution != tpl.resolution) throw std::logic_error("refineHexes: templates of different resolution");
  std::vector<HexId> hexes;
  hexes.reserve(jobs.size());
  for (const RefineJob& j : jobs) hexes.push_back(j.hex);
  // Only a reservation.
  const kernel::WorkEstimate expected = refinementEstimate(tx.mesh(), jobs.size(), tpl);
  tx.reserve(expected.newVertices, expected.newHexes);
  LatticeVertices lattice(tx, tpl.resolution, std::move(hexes), known);
  const int n = tpl.resolution;

  // 1. Every point the children need, while the adjacency is still the parents'.
  for (std::uint32_t slot = 0; slot < jobs.size(); ++slot) {
    if (slot % kCheckpointEvery == 0) {
      progress.checkpoint();
      progress.report(0.5 * double(slot) / double(jobs.size()), "placing vertices");
    }
    for (const ChildCorners& child : patternOf(jobs[slot]).children)
      for (const LatticePoint& p : child) lattice.at(slot, jobs[slot].rotation->apply(p, n));
  }
  // 2. Parents out before the children take their faces.
  for (const RefineJob& j : jobs) tx.removeHex(j.hex);
  // 3. Children in, one DAG node per parent.
  std::vector<std::vector<HexId>> out(jobs.size());
  for (std::uint32_t slot = 0; slot < jobs.size(); ++slot) {
    if (slot % kCheckpointEvery == 0) {
      progress.checkpoint();
      progress.report(0.5 + 0.5 * double(slot) / double(jobs.size()), "adding hexes");
    }
    std::vector<HexId> children;
    children.reserve(patternOf(jobs[slot]).children.size());
    for (const ChildCorners& child : patternOf(jobs[slot]).children) {
      HexVertices hv;
      for (int c = 0; c < 8; ++c) hv[c] = lattice.known(slot, jobs[slot].rotation->apply(child[c], n));
      children.push_back(tx.addHex(hv));
    }
    out[slot] = children;
    tx.addOperation(kind, {jobs[slot].hex}, std::move(children));
  }
  return out;
}

}  // namespace hexforge::operators
