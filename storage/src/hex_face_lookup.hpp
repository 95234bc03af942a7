#pragma once
// Private to storage/: finds the hex face a file's quadrilateral stands for, by its vertex
// set, for formats whose side sets are lists of quads (Gmsh physical surfaces).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "hexforge/kernel/hex_soup.hpp"

namespace hexforge::storage::detail {

class HexFaceLookup {
 public:
  explicit HexFaceLookup(const kernel::HexSoup& soup);
  // hex * 6 + local face of a face with the quad's four vertices. Of two hexes sharing the
  // face, the one the quad's winding points out of (counter-clockwise seen from outside),
  // else the first. nullopt when no hex has such a face.
  std::optional<std::uint32_t> find(const std::array<std::uint32_t, 4>& quad) const;

 private:
  const kernel::HexSoup& soup_;
  // The hexes around each vertex (compressed rows): a quad is looked up among the hexes
  // of one of its vertices, so a lookup costs that vertex's valence, and building the
  // table a pass over the hexes (side sets are small next to the mesh).
  std::vector<std::uint32_t> start_;  // per vertex, into hexes_; one more at the end
  std::vector<std::uint32_t> hexes_;
};

}  // namespace hexforge::storage::detail
