#pragma once
// Target surfaces and hex meshes made in the tests (no data files): an icosphere, a torus
// and a structured hex ring.

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "hexforge/kernel/hex_soup.hpp"
#include "hexforge/kernel/triangle_surface.hpp"

namespace hexforge::test {

using kernel::HexSoup;
using kernel::TriangleSurface;
using kernel::Vec3;

inline constexpr double kPi = 3.14159265358979323846;

inline TriangleSurface icosphere(double radius, int subdivisions, const Vec3& centre = Vec3::Zero()) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  TriangleSurface s;
  s.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : s.points) p.normalize();
  s.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      if (const auto it = middle.find(key); it != middle.end()) return it->second;
      s.points.push_back((s.points[a] + s.points[b]).normalized());
      return middle[key] = std::uint32_t(s.points.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    for (const auto& [a, b, c] : s.triangles) {
      const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    s.triangles = std::move(next);
  }
  for (Vec3& p : s.points) p = centre + radius * p;
  return s;
}

// Major radius R about the z axis, minor radius r; nu × nv quads split in two.
inline TriangleSurface torus(double R, double r, int nu, int nv) {
  TriangleSurface s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      s.points.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return std::uint32_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

// A closed cylinder about the z axis, radius r, z in [0, h]: n around, m along the side,
// each cap a fan of rings (k rings) — its two rims are sharp (90°) circles of n points.
inline TriangleSurface cylinder(double r, double h, int n, int m, int k) {
  TriangleSurface s;
  auto ring = [&](double radius, double z) {
    const auto first = std::uint32_t(s.points.size());
    for (int i = 0; i < n; ++i)
      s.points.push_back({radius * std::cos(2 * kPi * i / n), radius * std::sin(2 * kPi * i / n), z});
    return first;
  };
  std::vector<std::uint32_t> side;
  for (int j = 0; j <= m; ++j) side.push_back(ring(r, h * j / m));
  auto quad = [&](std::uint32_t a0, std::uint32_t b0, bool flip) {
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = a0 + i, b = a0 + (i + 1) % n, c = b0 + (i + 1) % n, d = b0 + i;
      if (flip) s.triangles.push_back({a, c, b}), s.triangles.push_back({a, d, c});
      else s.triangles.push_back({a, b, c}), s.triangles.push_back({a, c, d});
    }
  };
  for (int j = 0; j < m; ++j) quad(side[j], side[j + 1], false);
  for (int cap = 0; cap < 2; ++cap) {
    const double z = cap == 0 ? 0 : h;
    std::uint32_t outer = cap == 0 ? side.front() : side.back();
    for (int ringIndex = k - 1; ringIndex >= 1; --ringIndex) {
      const std::uint32_t inner = ring(r * ringIndex / k, z);
      quad(outer, inner, cap == 0);
      outer = inner;
    }
    const auto centre = std::uint32_t(s.points.size());
    s.points.push_back({0, 0, z});
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = outer + i, b = outer + (i + 1) % n;
      if (cap == 0) s.triangles.push_back({a, centre, b});
      else s.triangles.push_back({a, b, centre});
    }
  }
  return s;
}

// A structured ring of hexes around the z axis: radii [r0, r1], heights [z0, z1],
// n around, m across (radial and vertical alike).
inline HexSoup hexRing(double r0, double r1, double z0, double z1, int n, int m) {
  HexSoup soup;
  auto id = [&](int a, int i, int k) { return std::uint32_t(((a % n) * (m + 1) + i) * (m + 1) + k); };
  for (int a = 0; a < n; ++a)
    for (int i = 0; i <= m; ++i)
      for (int k = 0; k <= m; ++k) {
        const double angle = 2 * kPi * a / n, r = r0 + (r1 - r0) * i / m, z = z0 + (z1 - z0) * k / m;
        soup.points.push_back({r * std::cos(angle), r * std::sin(angle), z});
      }
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < m; ++k)
        // Bottom face counter-clockwise seen from below... corners ordered for positive
        // Jacobians: radial (x), around (y), up (z) is a right-handed frame.
        soup.hexes.push_back({id(a, i, k), id(a, i + 1, k), id(a + 1, i + 1, k), id(a + 1, i, k), id(a, i, k + 1),
                              id(a, i + 1, k + 1), id(a + 1, i + 1, k + 1), id(a + 1, i, k + 1)});
  return soup;
}

inline double boundingDiagonal(const TriangleSurface& s) {
  Vec3 lo = s.points.front(), hi = lo;
  for (const Vec3& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

}  // namespace hexforge::test
