#pragma once
// Private to storage/: the binary STL reader (target_stl_binary.cpp says why it is not
// OpenMesh's).

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/ids.hpp"
#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage::detail {

struct BinaryStl {
  std::vector<kernel::Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t droppedTriangles = 0;  // two coincident corners
  std::size_t mergedCorners = 0;     // corners that became an existing point
};

// The size rule OpenMesh and most readers use: 84 + 50 × (declared count) bytes exactly.
bool looksLikeBinaryStl(std::string_view bytes);
BinaryStl readBinaryStl(std::string_view bytes, const std::string& source);

}  // namespace hexforge::storage::detail
