#pragma once
// The boundary of the hex mesh as the projection sees it: its quads (corner vertex ids in
// the face's winding), its vertices ascending, and each vertex's neighbours along quad
// edges (CSR). Rebuilt per iteration from the mesh as it then is: cheap next to the
// queries, and never out of step with moves made in between.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

struct HexSurface {
  std::vector<kernel::FaceRef> faces;                     // ascending (hex, face)
  std::vector<std::array<kernel::VertexId, 4>> quads;     // by face
  std::vector<kernel::VertexId> vertices;                 // ascending
  std::vector<std::uint32_t> slotOf;                      // by vertex id: index into `vertices`, or kNone
  std::vector<std::uint32_t> neighbourStart;              // size vertices.size() + 1
  std::vector<std::uint32_t> neighbours;                  // slots, ascending per vertex

  std::span<const std::uint32_t> neighboursOf(std::uint32_t slot) const {
    return {neighbours.data() + neighbourStart[slot], neighbours.data() + neighbourStart[slot + 1]};
  }
};

HexSurface hexSurface(const kernel::Mesh& mesh);

}  // namespace hexforge::operators
