#include "common/face_geometry.hpp"

namespace hexforge::operators {

using kernel::Vec3;

bool liesInsideQuad(const std::array<Vec3, 4>& q, const Vec3& p, double tolerance) {
  Vec3 lo = q[0], hi = q[0];
  for (const Vec3& c : q) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  if ((p.array() < lo.array() - tolerance).any() || (p.array() > hi.array() + tolerance).any()) return false;
  const auto uv = kernel::closestBilinearParameters(q, p);
  if (!uv) return false;
  const auto [u, v] = *uv;
  constexpr double kMargin = 1e-6;  // in parameter space: points on the edges do not count
  if (u < kMargin || u > 1 - kMargin || v < kMargin || v > 1 - kMargin) return false;
  return (kernel::bilinearPoint(q, u, v) - p).norm() <= tolerance;
}

}  // namespace hexforge::operators
