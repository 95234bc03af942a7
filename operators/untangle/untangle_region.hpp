#pragma once
// What core.untangle works on: the hexes that must end valid and the vertices that may
// move to make them so.
//  - No selection: every live hex; the free vertices are the interior ones (on no
//    boundary face), with boundary=free or target the boundary ones too.
//  - Hexes selected: those hexes; the free vertices are their vertices that lie on no face
//    of the region's boundary — a face of a selected hex whose neighbour is not selected.
//    A face on the mesh's boundary counts as the region's boundary with boundary=fixed.
// Either way the vertices of a non-conforming interface (what hangs on a face and that
// face's corners) never move: moving them would open a crack.

#include <cstdint>
#include <vector>

#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/parameters.hpp"

namespace hexforge::operators {

struct UntangleRegion {
  std::vector<kernel::HexId> hexes;     // ascending
  std::vector<kernel::VertexId> free;   // ascending
};

UntangleRegion untangleRegion(const kernel::Mesh& mesh, const kernel::Selection& selection, bool freeBoundary);

// The vertices marked in `isFree` within `rings` rings of `hexes` — ring 0 their own
// vertices, ring r + 1 the vertices of the hexes around ring r — ascending. core.untangle
// first mends a tangle with the free vertices near it only, so that the edit (and its cost)
// follows the tangle, not the mesh.
std::vector<kernel::VertexId> freeVerticesNear(const kernel::Mesh& mesh, const std::vector<kernel::HexId>& hexes,
                                               const std::vector<std::uint8_t>& isFree, int rings);

}  // namespace hexforge::operators
