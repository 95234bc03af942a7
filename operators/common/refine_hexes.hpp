#pragma once
// The one loop behind every refinement operator: each job replaces a hex by the children
// of a template (carried onto the hex by a rotation), sharing new vertices with the other
// jobs and with earlier refinements of its neighbours (see lattice_vertices.hpp).

#include <string>
#include <vector>

#include "common/sorted_unique.hpp"
#include "common/hex_rotations.hpp"
#include "common/lattice_vertices.hpp"
#include "common/refinement_templates.hpp"
#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/progress.hpp"
#include "hexforge/kernel/transaction.hpp"

namespace hexforge::operators {

struct RefineJob {
  kernel::HexId hex;
  const HexRotation* rotation;        // template frame -> hex frame
  const RefinementTemplate* pattern = nullptr;  // nullptr: the call's template
};

// `jobs`: distinct live hexes in ascending id order (ids of new elements follow that
// order, so the result depends only on the state and the selection). Records one DAG
// node of kind `kind` per job: the parent in, its children out. Jobs may carry their own
// template (make-conforming mixes them); all must share `tpl`'s resolution. `known`:
// vertices already in the mesh, by exact position, that new lattice points reuse (see
// lattice_vertices.hpp). Returns the children of each job, in job order.
std::vector<std::vector<kernel::HexId>> refineHexes(kernel::Transaction& tx, const kernel::Progress& progress,
                                                    const RefinementTemplate& tpl, const std::vector<RefineJob>& jobs,
                                                    const std::string& kind, const PointIndex* known = nullptr);

// What refining `jobs` live hexes of `mesh` with `tpl` makes (new points: a hex's own
// interior points, half of each face's and a quarter of each edge's, plus 10%).
kernel::WorkEstimate refinementEstimate(const kernel::Mesh& mesh, std::size_t jobs, const RefinementTemplate& tpl);

}  // namespace hexforge::operators
