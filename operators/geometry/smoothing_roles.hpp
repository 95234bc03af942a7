#pragma once
// What smoothing may do with each vertex: move freely (interior), slide in the surface's
// tangent plane, slide along a crease (two sharp boundary edges), or stay (a corner of
// the sharp features, a vertex of a non-conforming interface). Decided once, from the mesh
// before smoothing, so the result does not depend on the order vertices are visited.

#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

enum class SmoothingRole { Fixed, Interior, Surface, Crease };

struct SmoothingVertex {
  kernel::VertexId vertex;
  SmoothingRole role;
  std::vector<kernel::VertexId> neighbours;  // whose mean it moves towards
  kernel::Vec3 direction = kernel::Vec3::Zero();  // Surface: normal (removed); Crease: the crease's tangent
};

struct SmoothingRolesOptions {
  double sharpAngleDegrees = 30;
  bool surface = true, interior = true;  // which parts may move
};

// Roles of `candidates` (ascending, distinct); vertices that may not move come back Fixed.
std::vector<SmoothingVertex> smoothingRoles(const kernel::Mesh& mesh, const std::vector<kernel::VertexId>& candidates,
                                            const SmoothingRolesOptions& options);

}  // namespace hexforge::operators
