#pragma once
// What smoothing may do with each vertex: move freely (interior), slide in the surface's
// tangent plane, slide along a crease (two sharp boundary edges), or stay (a corner of
// the sharp features, a vertex of a non-conforming interface). Decided once, from the mesh
// before smoothing, so the result does not depend on the order vertices are visited.
//
// Flat arrays (the neighbours as one CSR list), built in parallel blocks and joined in
// candidate order: a 1M-vertex mesh costs no per-vertex allocation, and the result does
// not depend on the number of threads.

#include <cstdint>
#include <span>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

enum class SmoothingRole : std::uint8_t { Fixed, Interior, Surface, Crease };

// The vertices that may move (Fixed ones are left out), ascending as the candidates were.
struct SmoothingRoles {
  std::vector<kernel::VertexId> vertices;
  std::vector<SmoothingRole> roles;
  std::vector<kernel::Vec3> directions;       // Surface: normal (removed); Crease: the crease's tangent; else 0
  std::vector<std::uint32_t> neighbourStart;  // size vertices.size() + 1
  std::vector<kernel::VertexId> neighbourIds;  // whose mean each moves towards, ascending per vertex

  std::size_t size() const { return vertices.size(); }
  bool empty() const { return vertices.empty(); }
  std::span<const kernel::VertexId> neighbours(std::size_t i) const {
    return {neighbourIds.data() + neighbourStart[i], neighbourIds.data() + neighbourStart[i + 1]};
  }
};

struct SmoothingRolesOptions {
  double sharpAngleDegrees = 30;
  bool surface = true, interior = true;  // which parts may move
};

// Roles of `candidates` (ascending, distinct); vertices that may not move are left out.
SmoothingRoles smoothingRoles(const kernel::Mesh& mesh, const std::vector<kernel::VertexId>& candidates,
                              const SmoothingRolesOptions& options);

}  // namespace hexforge::operators
