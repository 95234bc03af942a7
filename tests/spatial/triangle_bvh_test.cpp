// TriangleBvh: closest points against analytic surfaces (to the triangulation's own
// tolerance), exact agreement with brute force on random input (ties included), rays, and
// bit-for-bit repeatability. No display needed.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "closest_point_on_triangle.hpp"
#include "hexforge/spatial/triangle_bvh.hpp"

namespace hexforge::spatial {
namespace {

using kernel::Vec3;
using Triangle = std::array<std::uint32_t, 3>;

struct Soup {
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
};

// A (u, v) grid over a closed parametric surface, periodic in both directions.
template <class Surface>
Soup periodicGrid(int nu, int nv, Surface at) {
  Soup s;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) s.points.push_back(at(2 * std::numbers::pi * i / nu, 2 * std::numbers::pi * j / nv));
  auto id = [&](int i, int j) { return std::uint32_t((j % nv) * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

// A UV sphere of radius 1: rings of latitude between the poles, every vertex on the sphere.
Soup unitSphere(int slices, int stacks) {
  Soup s;
  s.points.push_back({0, 0, -1});
  for (int k = 1; k < stacks; ++k) {
    const double theta = std::numbers::pi * k / stacks - std::numbers::pi / 2;
    for (int i = 0; i < slices; ++i) {
      const double phi = 2 * std::numbers::pi * i / slices;
      s.points.push_back({std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta)});
    }
  }
  s.points.push_back({0, 0, 1});
  const auto top = std::uint32_t(s.points.size() - 1);
  auto ring = [&](int k, int i) { return std::uint32_t(1 + (k - 1) * slices + (i % slices)); };
  for (int i = 0; i < slices; ++i) {
    s.triangles.push_back({0, ring(1, i + 1), ring(1, i)});
    s.triangles.push_back({top, ring(stacks - 1, i), ring(stacks - 1, i + 1)});
    for (int k = 1; k + 1 < stacks; ++k) {
      s.triangles.push_back({ring(k, i), ring(k, i + 1), ring(k + 1, i + 1)});
      s.triangles.push_back({ring(k, i), ring(k + 1, i + 1), ring(k + 1, i)});
    }
  }
  return s;
}

// The farthest the triangulation is from the sphere: every vertex is on it, so the gap
// is largest where a triangle's plane is closest to the centre.
double sphereGap(const Soup& s) {
  double gap = 0;
  for (const Triangle& t : s.triangles) {
    const Vec3 n = (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]).normalized();
    gap = std::max(gap, 1 - std::fabs(n.dot(s.points[t[0]])));
  }
  return gap;
}

ClosestTrianglePoint bruteForce(const Soup& s, const Vec3& p) {
  ClosestTrianglePoint best;
  for (std::uint32_t t = 0; t < s.triangles.size(); ++t) {
    const auto& c = s.triangles[t];
    const auto on = detail::closestPointOnTriangle(p, s.points[c[0]], s.points[c[1]], s.points[c[2]]);
    const double d = (on.point - p).norm();
    if (d < best.distance) best = {.point = on.point, .triangle = t, .barycentric = on.barycentric, .distance = d};
  }
  return best;
}

TEST(TriangleBvh, ClosestPointOnASphereIsTheRadialProjectionWithinTheTriangulationGap) {
  const Soup sphere = unitSphere(64, 32);
  const double gap = sphereGap(sphere);
  ASSERT_LT(gap, 0.01);
  const TriangleBvh bvh(sphere.points, sphere.triangles);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-2, 2);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(coord(rng), coord(rng), coord(rng));
    if (p.norm() < 0.2) continue;  // near the centre every direction is almost as close
    const ClosestTrianglePoint c = bvh.closestPoint(p);
    ASSERT_NE(c.triangle, kNoTriangle);
    const double analytic = std::fabs(p.norm() - 1);
    EXPECT_NEAR(c.distance, analytic, gap) << p.transpose();
    EXPECT_NEAR(c.point.norm(), 1 - gap / 2, gap / 2 + 1e-12);  // on the triangulation, inside the sphere
    EXPECT_LT((c.point.normalized() - p.normalized()).norm(), 0.2) << p.transpose();
    EXPECT_NEAR((c.point - p).norm(), c.distance, 1e-12);
    const auto& t = sphere.triangles[c.triangle];
    const Vec3 fromBary = c.barycentric[0] * sphere.points[t[0]] + c.barycentric[1] * sphere.points[t[1]] +
                          c.barycentric[2] * sphere.points[t[2]];
    EXPECT_LT((fromBary - c.point).norm(), 1e-12);
  }
}

TEST(TriangleBvh, ClosestPointOnATorusMatchesTheAnalyticOneWithinTheTriangulationGap) {
  const double R = 2, r = 0.5;
  auto torus = [&](double u, double v) {
    return Vec3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  };
  const Soup s = periodicGrid(128, 48, torus);
  auto analytic = [&](const Vec3& p) {
    const Vec3 ring = R * Vec3(p.x(), p.y(), 0).normalized();
    return Vec3(ring + r * (p - ring).normalized());
  };
  // The gap is largest inside the triangles; their centroids bound it well (twice, for margin).
  double gap = 0;
  for (const Triangle& t : s.triangles) {
    const Vec3 c = (s.points[t[0]] + s.points[t[1]] + s.points[t[2]]) / 3;
    gap = std::max(gap, (analytic(c) - c).norm());
  }
  gap *= 2;
  ASSERT_LT(gap, 0.02);
  // Along the surface the closest points may drift further: up to about half an edge.
  double longestEdge = 0;
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) longestEdge = std::max(longestEdge, (s.points[t[k]] - s.points[t[(k + 1) % 3]]).norm());
  const TriangleBvh bvh(s.points, s.triangles);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), offset(-0.35, 0.6);
  for (int i = 0; i < 2000; ++i) {
    // Points around the tube, off the ring (where the closest point would be ambiguous).
    const double u = angle(rng), v = angle(rng), d = offset(rng);
    const Vec3 p = torus(u, v) + d * (torus(u, v) - R * Vec3(std::cos(u), std::sin(u), 0)).normalized();
    const ClosestTrianglePoint c = bvh.closestPoint(p);
    ASSERT_NE(c.triangle, kNoTriangle);
    EXPECT_NEAR(c.distance, std::fabs(d), gap) << p.transpose();
    EXPECT_LT((c.point - analytic(p)).norm(), longestEdge / 2) << p.transpose();
  }
}

TEST(TriangleBvh, AgreesWithBruteForceOnARandomMeshExactlyIncludingTies) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1), wide(-0.5, 1.5);
  Soup s;
  for (int i = 0; i < 120; ++i) s.points.push_back({unit(rng), unit(rng), unit(rng)});
  std::uniform_int_distribution<std::uint32_t> pick(0, 119);
  for (int t = 0; t < 200; ++t) s.triangles.push_back({pick(rng), pick(rng), pick(rng)});
  s.triangles.push_back(s.triangles[5]);                        // a duplicate: a tie for every query near it
  s.triangles.push_back({s.triangles[9][0], s.triangles[9][0], s.triangles[9][1]});  // a degenerate one
  const TriangleBvh bvh(s.points, s.triangles);
  std::vector<Vec3> queries;
  for (int i = 0; i < 3000; ++i) queries.push_back({wide(rng), wide(rng), wide(rng)});
  for (const Vec3& corner : s.points) queries.push_back(corner);  // distance 0, several triangles tie
  const auto batched = bvh.closestPoints(queries);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const ClosestTrianglePoint expected = bruteForce(s, queries[i]);
    const ClosestTrianglePoint got = bvh.closestPoint(queries[i]);
    EXPECT_NEAR(got.distance, expected.distance, 1e-12) << i;
    EXPECT_EQ(got.distance, expected.distance) << i;
    EXPECT_EQ(got.triangle, expected.triangle) << i;
    EXPECT_EQ(got.point, expected.point) << i;
    EXPECT_EQ(batched[i].triangle, got.triangle) << i;
    EXPECT_EQ(batched[i].distance, got.distance) << i;
  }
}

TEST(TriangleBvh, MaxDistanceLimitsTheSearch) {
  const Soup sphere = unitSphere(16, 8);
  const TriangleBvh bvh(sphere.points, sphere.triangles);
  EXPECT_EQ(bvh.closestPoint({0, 0, 3}, 1.5).triangle, kNoTriangle);
  const auto near = bvh.closestPoint({0, 0, 3}, 2.5);
  ASSERT_NE(near.triangle, kNoTriangle);
  EXPECT_NEAR(near.distance, 2, 1e-12);  // the pole is a vertex
}

TEST(TriangleBvh, RaysHitTheSphereAtTheExpectedDistance) {
  const Soup sphere = unitSphere(64, 32);
  const TriangleBvh bvh(sphere.points, sphere.triangles);
  const auto hit = bvh.intersect({0.1, 0.05, -5}, {0, 0, 1});
  ASSERT_TRUE(hit);
  const double sphereZ = -std::sqrt(1 - 0.1 * 0.1 - 0.05 * 0.05);
  EXPECT_NEAR(hit->distance, 5 + sphereZ, sphereGap(sphere) + 1e-5);
  EXPECT_NEAR(hit->point.z(), sphereZ, sphereGap(sphere) + 1e-5);
  EXPECT_FALSE(bvh.intersect({3, 0, -5}, {0, 0, 1}));
}

TEST(TriangleBvh, SameInputGivesTheSameAnswersBitForBit) {
  const Soup sphere = unitSphere(48, 24);
  std::vector<Vec3> queries;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-1.5, 1.5);
  for (int i = 0; i < 5000; ++i) queries.push_back({coord(rng), coord(rng), coord(rng)});
  const auto first = TriangleBvh(sphere.points, sphere.triangles).closestPoints(queries);
  const auto second = TriangleBvh(sphere.points, sphere.triangles).closestPoints(queries);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    EXPECT_EQ(first[i].triangle, second[i].triangle);
    EXPECT_EQ(first[i].point, second[i].point);
    EXPECT_EQ(first[i].barycentric, second[i].barycentric);
  }
}

TEST(TriangleBvh, RefusesTrianglesNamingMissingPoints) {
  const std::vector<Vec3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<Triangle> bad{{0, 1, 3}};
  EXPECT_THROW(TriangleBvh(points, bad), std::invalid_argument);
}

}  // namespace
}  // namespace hexforge::spatial
