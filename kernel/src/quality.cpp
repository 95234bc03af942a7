#include "hexforge/kernel/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::kernel {

namespace {

// Determinant of three vectors, each normalised; 0 when one of them has no length
// (a collapsed edge is as degenerate as a flat corner).
double normalisedDeterminant(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  if (la == 0 || lb == 0 || lc == 0) return 0;
  return a.dot(b.cross(c)) / (la * lb * lc);
}

// The edges of each corner's frame (kCornerFrame), as indices into kEdgeCorners.
constexpr auto kFrameEdges = [] {
  std::array<std::array<int, 3>, 8> out{};
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 3; ++k) out[c][k] = hex::kEdgeIndex[c][hex::kCornerFrame[c][k]];
  return out;
}();

// normalisedDeterminant(a, b, c) >= floor && > 0, deciding without the square roots when
// the sample is clearly on one side (see scaledJacobianAtLeast).
[[gnu::always_inline]] inline bool normalisedAtLeast(const Vec3& a, const Vec3& b, const Vec3& c, double floor) {
  const double det = a.dot(b.cross(c));
  // Not positive (a zero-length vector gives 0): the normalised value is not positive either.
  if (!(det > 0)) return false;
  constexpr double kMargin = 1e-9;
  const double l2 = a.squaredNorm() * b.squaredNorm() * c.squaredNorm();
  const double d2 = det * det;
  // Far from underflow and overflow: the normalised value is at least 1e-100, and the
  // floor is 0 or not tiny, so the products below carry only a few roundings.
  if (std::isnormal(l2) && std::isfinite(d2) && d2 >= 1e-200 * l2 && (floor == 0 || floor >= 1e-50)) {
    const double f2l2 = floor * floor * l2;
    if (d2 >= f2l2 * (1 + kMargin)) return true;
    if (d2 <= f2l2 * (1 - kMargin)) return false;
  }
  const double value = normalisedDeterminant(a, b, c);
  return value >= floor && value > 0;
}

[[gnu::always_inline]] inline bool cornerAtLeast(const std::array<Vec3, 8>& p, int c, double floor) {
  const auto& n = hex::kCornerFrame[c];
  return normalisedAtLeast(p[n[0]] - p[c], p[n[1]] - p[c], p[n[2]] - p[c], floor);
}

[[gnu::always_inline]] inline bool centreAtLeast(const std::array<Vec3, 8>& p, double floor) {
  const Vec3 xi = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  const Vec3 eta = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  const Vec3 zeta = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  return normalisedAtLeast(xi, eta, zeta, floor);
}

}  // namespace

bool scaledJacobianAtLeast(const std::array<Vec3, 8>& p, double floor) {
  if (!centreAtLeast(p, floor)) return false;
  for (int c = 0; c < 8; ++c)
    if (!cornerAtLeast(p, c, floor)) return false;
  return true;
}

bool samplesAtCornerAtLeast(const std::array<Vec3, 8>& p, int corner, double floor) {
  if (!cornerAtLeast(p, corner, floor)) return false;
  for (int n : hex::kCornerFrame[corner])
    if (!cornerAtLeast(p, n, floor)) return false;
  return centreAtLeast(p, floor);
}

std::array<double, 8> cornerDeterminants(const std::array<Vec3, 8>& p) {
  std::array<double, 8> det;
  for (int c = 0; c < 8; ++c) {
    const auto& n = hex::kCornerFrame[c];
    det[c] = (p[n[0]] - p[c]).dot((p[n[1]] - p[c]).cross(p[n[2]] - p[c]));
  }
  return det;
}

bool cornersPositive(const std::array<Vec3, 8>& p) {
  const auto det = cornerDeterminants(p);
  return std::all_of(det.begin(), det.end(), [](double d) { return d > 0; });
}

double scaledJacobian(const std::array<Vec3, 8>& p) {
  // Centre sample: the principal axes of the trilinear map (Verdict's efg vectors).
  const Vec3 xi = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  const Vec3 eta = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  const Vec3 zeta = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  double sj = normalisedDeterminant(xi, eta, zeta);
  // Each edge's length once (two corner frames share it): 12 square roots, not 24. The
  // same bits as normalising each frame's vectors, since |b - a| and |a - b| are equal.
  std::array<double, hex::kEdges> length;
  for (int e = 0; e < hex::kEdges; ++e) length[e] = (p[hex::kEdgeCorners[e][1]] - p[hex::kEdgeCorners[e][0]]).norm();
  for (int c = 0; c < 8; ++c) {
    const auto& n = hex::kCornerFrame[c];
    const auto& e = kFrameEdges[c];
    const double la = length[e[0]], lb = length[e[1]], lc = length[e[2]];
    const double d = (la == 0 || lb == 0 || lc == 0)
                         ? 0.0
                         : (p[n[0]] - p[c]).dot((p[n[1]] - p[c]).cross(p[n[2]] - p[c])) / (la * lb * lc);
    sj = std::min(sj, d);
  }
  return sj;
}

double scaledJacobian(const Mesh& mesh, HexId hex) { return scaledJacobian(mesh.cornerPositions(hex)); }

}  // namespace hexforge::kernel
