#pragma once
// Checks that keep an extrusion on the outside of the solid, beyond what the kernel's
// commit can see (it checks topology and orientation, not where the solid is).

#include <vector>

#include "hexforge/kernel/mesh.hpp"
#include "topology/extrude_plan.hpp"

namespace hexforge::operators {

// A face without neighbour is not always on the surface: at the interface left by a local
// refinement the coarse face and the fine faces lying on it are all unpaired, and each
// covers the other. Refuses such a face, recognised locally: some nearby vertex lies
// inside it (the coarse side), or one of its vertices lies inside a nearby unpaired face
// (the fine side; "nearby" = hexes within two vertex rings, which covers one level of
// refinement).
void refuseInterfaceFace(const kernel::Mesh& mesh, kernel::FaceRef face);

// A planned hex one of whose faces is already shared by two hexes would overlap them
// (e.g. its corners snapped onto the far side of hexes that fill the space).
void refuseOverlap(const kernel::Mesh& mesh, const ExtrudePlan& plan);

}  // namespace hexforge::operators
