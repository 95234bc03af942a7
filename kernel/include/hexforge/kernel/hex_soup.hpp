#pragma once
// Plain vertex + hex arrays: how meshes enter and leave the kernel in bulk (file import,
// export, generators). No adjacency, no invariants.

#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

struct HexSoup {
  std::vector<Vec3> points;
  std::vector<HexVertices> hexes;
};

}  // namespace hexforge::kernel
