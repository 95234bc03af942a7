// Builds a TriangleBvh from the installed SDK and asks it one closest point.
#include <cstdio>

#include "hexforge/spatial/triangle_bvh.hpp"

int main() {
  const std::vector<hexforge::kernel::Vec3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<std::array<std::uint32_t, 3>> triangles{{0, 1, 2}};
  const hexforge::spatial::TriangleBvh bvh(points, triangles);
  const auto c = bvh.closestPoint({0.25, 0.25, 2});
  if (c.triangle != 0 || c.distance != 2) {
    std::fprintf(stderr, "unexpected closest point: triangle %u, distance %g\n", c.triangle, c.distance);
    return 1;
  }
  std::puts("spatial consumer: OK");
  return 0;
}
