#include "hexforge/spatial/sharp_features.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace hexforge::spatial {

using kernel::Vec3;

namespace {

struct Edge {
  std::uint32_t a, b;  // a < b
  std::uint32_t triangle;
  friend bool operator<(const Edge& x, const Edge& y) {
    return std::tie(x.a, x.b, x.triangle) < std::tie(y.a, y.b, y.triangle);
  }
};

Vec3 normalOf(const kernel::TriangleSurface& s, std::uint32_t t) {
  const auto& [a, b, c] = s.triangles[t];
  return (s.points[b] - s.points[a]).cross(s.points[c] - s.points[a]);
}

}  // namespace

SharpFeatures sharpFeatures(const kernel::TriangleSurface& s, double angleDegrees) {
  // The triangles' edges grouped by their smaller point (a counting sort: a 1M-triangle
  // target has 3M of them, and a comparison sort of those cost ~0.6 s), then each group
  // sorted by its other point — small groups.
  std::vector<std::uint32_t> start(s.points.size() + 1, 0);
  for (const auto& t : s.triangles)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t u = t[i], v = t[(i + 1) % 3];
      if (u != v) ++start[std::min(u, v) + 1];
    }
  for (std::size_t p = 0; p < s.points.size(); ++p) start[p + 1] += start[p];
  std::vector<Edge> edges(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t t = 0; t < s.triangles.size(); ++t)
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t u = s.triangles[t][i], v = s.triangles[t][(i + 1) % 3];
        if (u != v) edges[fill[std::min(u, v)]++] = {std::min(u, v), std::max(u, v), t};
      }
  }
  for (std::size_t p = 0; p < s.points.size(); ++p)
    if (start[p + 1] - start[p] > 1) std::sort(edges.begin() + start[p], edges.begin() + start[p + 1]);
  const double cosLimit = std::cos(angleDegrees * 3.14159265358979323846 / 180.0);
  // The sharp edges as an adjacency: (point, other end), both directions.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> sharp;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
    bool isSharp = j - i != 2;  // a hole's rim, or non-manifold
    if (!isSharp) {
      const Vec3 n0 = normalOf(s, edges[i].triangle), n1 = normalOf(s, edges[i + 1].triangle);
      const double l = n0.norm() * n1.norm();
      isSharp = l > 0 && n0.dot(n1) < cosLimit * l;
    }
    if (isSharp) {
      sharp.push_back({edges[i].a, edges[i].b});
      sharp.push_back({edges[i].b, edges[i].a});
    }
    i = j;
  }
  std::sort(sharp.begin(), sharp.end());
  SharpFeatures out;
  out.sharpEdges = sharp.size() / 2;
  if (sharp.empty()) return out;
  // CSR over the points that have sharp edges.
  auto first = [&](std::uint32_t p) {
    return std::lower_bound(sharp.begin(), sharp.end(), std::make_pair(p, std::uint32_t(0))) - sharp.begin();
  };
  auto degree = [&](std::uint32_t p) {
    return std::size_t(std::upper_bound(sharp.begin(), sharp.end(), std::make_pair(p, 0xFFFFFFFFu)) - sharp.begin()) -
           std::size_t(first(p));
  };
  std::vector<std::uint8_t> used(sharp.size(), 0);
  auto markUsed = [&](std::uint32_t p, std::uint32_t q) {
    used[std::lower_bound(sharp.begin(), sharp.end(), std::make_pair(p, q)) - sharp.begin()] = 1;
    used[std::lower_bound(sharp.begin(), sharp.end(), std::make_pair(q, p)) - sharp.begin()] = 1;
  };
  for (std::size_t i = 0; i < sharp.size(); ++i)
    if ((i == 0 || sharp[i].first != sharp[i - 1].first) && degree(sharp[i].first) != 2)
      out.corners.push_back(sharp[i].first);
  auto corner = [&](std::uint32_t p) { return std::binary_search(out.corners.begin(), out.corners.end(), p); };
  // From `p` along the unused sharp edge to `q`, until a corner or back at the start.
  auto walk = [&](std::uint32_t p, std::uint32_t q) {
    FeatureCurve c;
    c.points.push_back(p);
    const std::uint32_t start = p;
    while (true) {
      markUsed(p, q);
      if (q == start) {
        c.closed = true;
        return c;
      }
      c.points.push_back(q);
      if (corner(q)) return c;
      std::uint32_t next = 0xFFFFFFFFu;
      for (std::size_t k = std::size_t(first(q)); k < sharp.size() && sharp[k].first == q; ++k)
        if (!used[k]) {
          next = sharp[k].second;
          break;
        }
      if (next == 0xFFFFFFFFu) return c;
      p = q;
      q = next;
    }
  };
  for (std::uint32_t p : out.corners)
    for (std::size_t k = std::size_t(first(p)); k < sharp.size() && sharp[k].first == p; ++k)
      if (!used[k]) out.curves.push_back(walk(p, sharp[k].second));
  for (std::size_t k = 0; k < sharp.size(); ++k)
    if (!used[k]) out.curves.push_back(walk(sharp[k].first, sharp[k].second));
  return out;
}

CurvePoint closestPointOnCurve(std::span<const Vec3> points, const FeatureCurve& curve, const Vec3& p) {
  CurvePoint best{.point = points[curve.points.front()], .distance = (points[curve.points.front()] - p).norm()};
  const std::size_t n = curve.points.size();
  const std::size_t segments = curve.closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec3& a = points[curve.points[i]];
    const Vec3& b = points[curve.points[(i + 1) % n]];
    const Vec3 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    const Vec3 q = a + t * ab;
    const double d = (q - p).norm();
    if (d < best.distance) best = {.point = q, .distance = d};
  }
  return best;
}

double curveLength(std::span<const Vec3> points, const FeatureCurve& curve) {
  double length = 0;
  const std::size_t n = curve.points.size();
  const std::size_t segments = curve.closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i)
    length += (points[curve.points[(i + 1) % n]] - points[curve.points[i]]).norm();
  return length;
}

}  // namespace hexforge::spatial
