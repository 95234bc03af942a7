#pragma once
// Private to spatial/: the closest point of a triangle to a point, in double precision,
// with its barycentric coordinates (Ericson, Real-Time Collision Detection, 5.1.5: the
// Voronoi region of the point decides vertex, edge or face). Shared by TriangleBvh and
// SurfaceBvh so that both answer with the same arithmetic.

#include <algorithm>
#include <array>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::spatial::detail {

struct PointOnTriangle {
  kernel::Vec3 point;
  std::array<double, 3> barycentric;  // of a, b, c; sums to 1
};

inline PointOnTriangle closestPointOnTriangle(const kernel::Vec3& p, const kernel::Vec3& a, const kernel::Vec3& b,
                                              const kernel::Vec3& c) {
  const kernel::Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, {1, 0, 0}};
  const kernel::Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, {0, 1, 0}};
  const double vc = d1 * d4 - d3 * d2;
  // Each edge branch also needs its edge to have a length (d1 - d3 = |ab|², …): a
  // zero-length edge would divide 0 by 0; such triangles end in the degenerate case below.
  if (vc <= 0 && d1 >= 0 && d3 <= 0 && d1 - d3 > 0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, {1 - v, v, 0}};
  }
  const kernel::Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, {0, 0, 1}};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0 && d2 - d6 > 0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, {1 - w, 0, w}};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0 && (d4 - d3) + (d5 - d6) > 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), {0, 1 - w, w}};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // A degenerate (zero-area) triangle that no test above placed: its closest point is
    // on one of its edges; take the best of the three, each exact.
    auto onSegment = [&](const kernel::Vec3& s, const kernel::Vec3& e) {
      const kernel::Vec3 d = e - s;
      const double len2 = d.squaredNorm();
      const double t = len2 > 0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
      return t;
    };
    const double tab = onSegment(a, b), tbc = onSegment(b, c), tca = onSegment(c, a);
    const PointOnTriangle options[3] = {{a + tab * (b - a), {1 - tab, tab, 0}},
                                        {b + tbc * (c - b), {0, 1 - tbc, tbc}},
                                        {c + tca * (a - c), {tca, 0, 1 - tca}}};
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if ((options[i].point - p).squaredNorm() < (options[best].point - p).squaredNorm()) best = i;
    return options[best];
  }
  const double v = vb / sum, w = vc / sum;
  return {a + v * ab + w * ac, {1 - v - w, v, w}};
}

// Embree's BVH holds float copies of the corners, which may lie an ulp from the double
// corners. A query radius handed back to Embree is widened by this much so that a box
// its float bounds place just outside the radius, but that holds a closer double
// triangle, is still visited: the double comparison in the callback then decides.
inline float widenedRadius(double distance, double coordinateScale) {
  const double margin = 1e-6 * distance + 4e-7 * coordinateScale;
  return float(distance + margin) * (1.0f + 1e-6f);
}

}  // namespace hexforge::spatial::detail
