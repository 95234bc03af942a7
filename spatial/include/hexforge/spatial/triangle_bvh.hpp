#pragma once
// An Embree BVH over a fixed set of triangles (a target surface): closest-point queries
// (Embree's rtcPointQuery) and rays. Built once from the points and triangles it is given
// (copied), in double precision for the answers: Embree traverses float copies, every
// candidate it reports is measured again in double, and the float radius it prunes with
// is widened so that no triangle closer in double is ever skipped.
//
// Determinism: a closest-point query returns the triangle with the smallest distance, and
// among equally distant ones the smallest index — exactly what a brute-force loop over all
// triangles returns, whatever the BVH's shape. Batched queries are independent and their
// results are stored by index, so they do not depend on the thread count either.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::spatial {

inline constexpr std::uint32_t kNoTriangle = 0xFFFFFFFFu;

struct ClosestTrianglePoint {
  kernel::Vec3 point = kernel::Vec3::Zero();
  std::uint32_t triangle = kNoTriangle;     // kNoTriangle: nothing within the query's reach
  std::array<double, 3> barycentric{};      // of the triangle's corners, in their order
  double distance = std::numeric_limits<double>::infinity();
};

struct TriangleRayHit {
  std::uint32_t triangle = kNoTriangle;
  double distance = 0;  // along the ray, in units of the direction's length
  kernel::Vec3 point = kernel::Vec3::Zero();
  std::array<double, 3> barycentric{};
};

class TriangleBvh {
 public:
  TriangleBvh(std::span<const kernel::Vec3> points, std::span<const std::array<std::uint32_t, 3>> triangles);
  ~TriangleBvh();
  TriangleBvh(const TriangleBvh&) = delete;
  TriangleBvh& operator=(const TriangleBvh&) = delete;

  std::size_t triangleCount() const { return triangles_.size(); }

  // The closest point of the surface to p, no farther than maxDistance.
  ClosestTrianglePoint closestPoint(const kernel::Vec3& p,
                                    double maxDistance = std::numeric_limits<double>::infinity()) const;
  // One closestPoint per query, in parallel (TBB); result i belongs to queries[i].
  std::vector<ClosestTrianglePoint> closestPoints(std::span<const kernel::Vec3> queries,
                                                  double maxDistance = std::numeric_limits<double>::infinity()) const;

  // The first triangle along origin + t * direction, t > 0 (Embree's float intersection;
  // the point is recomputed in double from the barycentric coordinates).
  std::optional<TriangleRayHit> intersect(const kernel::Vec3& origin, const kernel::Vec3& direction) const;

 private:
  struct Embree;
  friend struct TriangleQuery;
  std::vector<kernel::Vec3> points_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<float> floatPoints_;  // xyz per point, + 1 spare float Embree may read
  double coordinateScale_ = 0;      // largest |coordinate|, for the widened radius
  std::unique_ptr<Embree> embree_;
};

}  // namespace hexforge::spatial
