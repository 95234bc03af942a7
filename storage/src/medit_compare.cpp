#include <bit>
#include <cstdint>

#include "hexforge/storage/medit.hpp"

namespace hexforge::storage {

bool identicalRecords(const MeditMesh& a, const MeditMesh& b) {
  if (a.vertices.size() != b.vertices.size()) return false;
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (std::bit_cast<std::uint64_t>(a.vertices[i][k]) !=
          std::bit_cast<std::uint64_t>(b.vertices[i][k]))
        return false;
  return a.vertexRefs == b.vertexRefs && a.hexes == b.hexes && a.hexRefs == b.hexRefs &&
         a.quads == b.quads && a.quadRefs == b.quadRefs;
}

}  // namespace hexforge::storage
