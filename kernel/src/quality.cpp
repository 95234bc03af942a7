#include "hexforge/kernel/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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

namespace {

bool samplesAtCornerAtLeastScalar(const std::array<Vec3, 8>& p, int corner, double floor) {
  if (!cornerAtLeast(p, corner, floor)) return false;
  for (int n : hex::kCornerFrame[corner])
    if (!cornerAtLeast(p, n, floor)) return false;
  return centreAtLeast(p, floor);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define HEXFORGE_AVX2_SAMPLES 1
// The four corner samples at once, one per lane (AVX2). The lane arithmetic need not give
// normalisedAtLeast's bits: a lane decides only where its value is clearly on one side
// (at least 1e-10 from zero, the floor 0 or at least 1e-4, the margin 1e-9 far above the
// rounding of either way to compute it); any other lane is decided by normalisedAtLeast.
__attribute__((target("avx2"))) bool samplesAtCornerAtLeastAvx2(const std::array<Vec3, 8>& p, int corner,
                                                                 double floor) {
  const auto& nb = hex::kCornerFrame[corner];
  const int samples[4] = {corner, nb[0], nb[1], nb[2]};
  alignas(32) double sx[4], sy[4], sz[4], ax[4], ay[4], az[4], bx[4], by[4], bz[4], cx[4], cy[4], cz[4];
  for (int k = 0; k < 4; ++k) {
    const int s = samples[k];
    const auto& f = hex::kCornerFrame[s];
    sx[k] = p[s].x(), sy[k] = p[s].y(), sz[k] = p[s].z();
    ax[k] = p[f[0]].x(), ay[k] = p[f[0]].y(), az[k] = p[f[0]].z();
    bx[k] = p[f[1]].x(), by[k] = p[f[1]].y(), bz[k] = p[f[1]].z();
    cx[k] = p[f[2]].x(), cy[k] = p[f[2]].y(), cz[k] = p[f[2]].z();
  }
  const __m256d SX = _mm256_load_pd(sx), SY = _mm256_load_pd(sy), SZ = _mm256_load_pd(sz);
  const __m256d AX = _mm256_sub_pd(_mm256_load_pd(ax), SX), AY = _mm256_sub_pd(_mm256_load_pd(ay), SY),
                AZ = _mm256_sub_pd(_mm256_load_pd(az), SZ);
  const __m256d BX = _mm256_sub_pd(_mm256_load_pd(bx), SX), BY = _mm256_sub_pd(_mm256_load_pd(by), SY),
                BZ = _mm256_sub_pd(_mm256_load_pd(bz), SZ);
  const __m256d CX = _mm256_sub_pd(_mm256_load_pd(cx), SX), CY = _mm256_sub_pd(_mm256_load_pd(cy), SY),
                CZ = _mm256_sub_pd(_mm256_load_pd(cz), SZ);
  const __m256d KX = _mm256_sub_pd(_mm256_mul_pd(BY, CZ), _mm256_mul_pd(BZ, CY));
  const __m256d KY = _mm256_sub_pd(_mm256_mul_pd(BZ, CX), _mm256_mul_pd(BX, CZ));
  const __m256d KZ = _mm256_sub_pd(_mm256_mul_pd(BX, CY), _mm256_mul_pd(BY, CX));
  const __m256d det =
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(AX, KX), _mm256_mul_pd(AY, KY)), _mm256_mul_pd(AZ, KZ));
#define HEXFORGE_NORM2(x, y, z) _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(y, y)), _mm256_mul_pd(z, z))
  const __m256d l2 = _mm256_mul_pd(_mm256_mul_pd(HEXFORGE_NORM2(AX, AY, AZ), HEXFORGE_NORM2(BX, BY, BZ)),
                                   HEXFORGE_NORM2(CX, CY, CZ));
#undef HEXFORGE_NORM2
  const __m256d d2 = _mm256_mul_pd(det, det);
  // Normal, finite range: l2 in [1e-250, 1e250] and d2 at most 1e250.
  const __m256d inRange = _mm256_and_pd(
      _mm256_and_pd(_mm256_cmp_pd(l2, _mm256_set1_pd(1e-250), _CMP_GE_OQ), _mm256_cmp_pd(l2, _mm256_set1_pd(1e250), _CMP_LE_OQ)),
      _mm256_cmp_pd(d2, _mm256_set1_pd(1e250), _CMP_LE_OQ));
  // |value| >= 1e-10: its sign is not in doubt.
  const __m256d farFromZero = _mm256_cmp_pd(d2, _mm256_mul_pd(_mm256_set1_pd(1e-20), l2), _CMP_GE_OQ);
  const __m256d sure = _mm256_and_pd(inRange, farFromZero);
  const __m256d positive = _mm256_cmp_pd(det, _mm256_setzero_pd(), _CMP_GT_OQ);
  __m256d pass, fail;
  if (floor == 0) {
    pass = _mm256_and_pd(sure, positive);
    fail = _mm256_andnot_pd(positive, sure);
  } else {
    const __m256d f2l2 = _mm256_mul_pd(_mm256_set1_pd(floor * floor), l2);
    const __m256d above = _mm256_cmp_pd(d2, _mm256_mul_pd(f2l2, _mm256_set1_pd(1 + 1e-9)), _CMP_GE_OQ);
    const __m256d below = _mm256_cmp_pd(d2, _mm256_mul_pd(f2l2, _mm256_set1_pd(1 - 1e-9)), _CMP_LE_OQ);
    pass = _mm256_and_pd(sure, _mm256_and_pd(positive, above));
    // Non-positive, or clearly below the floor.
    fail = _mm256_and_pd(sure, _mm256_or_pd(_mm256_cmp_pd(det, _mm256_setzero_pd(), _CMP_LE_OQ), below));
  }
  const int passMask = _mm256_movemask_pd(pass), failMask = _mm256_movemask_pd(fail);
  if (failMask) return false;
  for (int k = 0; k < 4; ++k)
    if (!(passMask >> k & 1) && !cornerAtLeast(p, samples[k], floor)) return false;
  return centreAtLeast(p, floor);
}
#endif

}  // namespace

bool samplesAtCornerAtLeast(const std::array<Vec3, 8>& p, int corner, double floor) {
#ifdef HEXFORGE_AVX2_SAMPLES
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2 && (floor == 0 || (floor >= 1e-4 && floor <= 1e100))) return samplesAtCornerAtLeastAvx2(p, corner, floor);
#endif
  return samplesAtCornerAtLeastScalar(p, corner, floor);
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
