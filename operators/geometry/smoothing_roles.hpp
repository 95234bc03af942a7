#pragma once
// What smoothing may do with each vertex: move freely (interior), slide in the surface's
// tangent plane, slide along a crease (two sharp boundary edges), or stay (a corner of
// the sharp features, a vertex of a non-conforming interface). Decided once, from the mesh
// before smoothing, so the result does not depend on the order vertices are visited.
//
// Flat arrays (the surface vertices' neighbours as one CSR list), built in parallel blocks
// and joined in candidate order: a 1M-vertex mesh costs no per-vertex allocation, and the
// result does not depend on the number of threads.

#include <cstdint>
#include <span>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

enum class SmoothingRole : std::uint8_t { Fixed, Interior, Surface, Crease };

// The vertices that may move (Fixed ones are left out), ascending as the candidates were.
// An interior vertex moves towards its edge neighbours (edgeNeighbours: found when it is
// visited, nothing stored); a surface or crease vertex has its direction and neighbours in
// the `surface` arrays.
struct SmoothingRoles {
  static constexpr std::uint32_t kInterior = 0xffffffffu;
  std::vector<kernel::VertexId> vertices;
  std::vector<std::uint32_t> slots;  // per vertex: kInterior, or its index in the surface arrays

  // Surface and crease vertices, by slot.
  std::vector<SmoothingRole> surfaceRoles;
  std::vector<kernel::Vec3> directions;       // Surface: normal (removed); Crease: the crease's tangent
  // 1 when moving along `direction` keeps the vertex on the surface (a planar star of
  // faces, a straight crease); 0 when each step is put back onto the star's faces or the
  // crease's two edges as they were before smoothing.
  std::vector<std::uint8_t> flat;
  std::vector<std::uint32_t> neighbourStart;  // size surfaceRoles.size() + 1
  std::vector<kernel::VertexId> neighbourIds;  // whose mean each moves towards, ascending per vertex

  std::size_t size() const { return vertices.size(); }
  bool empty() const { return vertices.empty(); }
  SmoothingRole role(std::size_t i) const {
    return slots[i] == kInterior ? SmoothingRole::Interior : surfaceRoles[slots[i]];
  }
  std::span<const kernel::VertexId> surfaceNeighbours(std::uint32_t slot) const {
    return {neighbourIds.data() + neighbourStart[slot], neighbourIds.data() + neighbourStart[slot + 1]};
  }
};

// The vertices joined to v by an edge, ascending, each once (into `out`, cleared first).
void edgeNeighbours(const kernel::Mesh& mesh, kernel::VertexId v, std::vector<kernel::VertexId>& out);

struct SmoothingRolesOptions {
  double sharpAngleDegrees = 30;
  bool surface = true, interior = true;  // which parts may move
};

// Roles of `candidates` (ascending, distinct); vertices that may not move are left out.
SmoothingRoles smoothingRoles(const kernel::Mesh& mesh, const std::vector<kernel::VertexId>& candidates,
                              const SmoothingRolesOptions& options);

}  // namespace hexforge::operators
