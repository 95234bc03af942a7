#include "hexforge/spatial/triangle_bvh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "closest_point_on_triangle.hpp"
#include "coherent_queries.hpp"
#include "embree_ray.hpp"
#include "hexforge/kernel/huge_pages.hpp"

namespace hexforge::spatial {

using kernel::Vec3;

struct TriangleBvh::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

// What a point query carries through Embree's traversal: the query in double and the
// best candidate so far.
struct TriangleQuery {
  const TriangleBvh* bvh;
  Vec3 p;
  double scale;
  ClosestTrianglePoint best;

  static bool visit(RTCPointQueryFunctionArguments* args) {
    auto* q = static_cast<TriangleQuery*>(args->userPtr);
    const std::uint32_t t = args->primID;
    const auto& corners = q->bvh->triangles_[t];
    const auto& pts = q->bvh->points_;
    const detail::PointOnTriangle on = detail::closestPointOnTriangle(q->p, pts[corners[0]], pts[corners[1]], pts[corners[2]]);
    const double d = (on.point - q->p).norm();
    // Ties go to the smaller index, so the answer does not depend on the visiting order.
    if (!(d < q->best.distance || (d == q->best.distance && t < q->best.triangle))) return false;
    q->best = {.point = on.point, .triangle = t, .barycentric = on.barycentric, .distance = d};
    args->query->radius = detail::widenedRadius(d, q->scale);
    return true;
  }
};

TriangleBvh::TriangleBvh(std::span<const Vec3> points, std::span<const std::array<std::uint32_t, 3>> triangles)
    : embree_(std::make_unique<Embree>()) {
  // Large arrays written once: huge pages spare most of their first-touch page faults.
  auto copy = [](auto& to, const auto& from) {
    to.reserve(from.size());
    kernel::adviseHugePages(to.data(), to.capacity() * sizeof(to[0]));
    to.assign(from.begin(), from.end());
  };
  copy(points_, points);
  copy(triangles_, triangles);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (std::uint32_t v : triangles_[t])
      if (v >= points_.size())
        throw std::invalid_argument("TriangleBvh: triangle " + std::to_string(t) + " names point " + std::to_string(v) +
                                    " of " + std::to_string(points_.size()));
  floatPoints_.reserve(points_.size() * 3 + 1);
  kernel::adviseHugePages(floatPoints_.data(), floatPoints_.capacity() * sizeof(float));
  floatPoints_.resize(points_.size() * 3 + 1);
  for (std::size_t i = 0; i < points_.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      floatPoints_[i * 3 + c] = float(points_[i][c]);
      coordinateScale_ = std::max(coordinateScale_, std::fabs(points_[i][c]));
    }
  embree_->device = rtcNewDevice(nullptr);
  if (!embree_->device) throw std::runtime_error("Embree: cannot create a device");
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_MEDIUM);
  if (!triangles_.empty()) {
    RTCGeometry g = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, floatPoints_.data(), 0, 3 * sizeof(float),
                               points_.size());
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, triangles_.data(), 0,
                               3 * sizeof(std::uint32_t), triangles_.size());
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(embree_->scene, g, 0);
    rtcReleaseGeometry(g);  // the scene holds it
  }
  rtcCommitScene(embree_->scene);
}

TriangleBvh::~TriangleBvh() = default;

ClosestTrianglePoint TriangleBvh::closestPoint(const Vec3& p, double maxDistance) const {
  TriangleQuery q{.bvh = this, .p = p, .scale = std::max(coordinateScale_, p.cwiseAbs().maxCoeff()), .best = {}};
  q.best.distance = maxDistance;
  RTCPointQuery query{};
  query.x = float(p.x());
  query.y = float(p.y());
  query.z = float(p.z());
  query.time = 0;
  query.radius = std::isinf(maxDistance) ? std::numeric_limits<float>::infinity() : detail::widenedRadius(maxDistance, q.scale);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(embree_->scene, &query, &context, &TriangleQuery::visit, &q);
  if (q.best.triangle == kNoTriangle) return {};
  return q.best;
}

std::vector<ClosestTrianglePoint> TriangleBvh::closestPoints(std::span<const Vec3> queries, double maxDistance) const {
  return detail::coherentClosestPoints<ClosestTrianglePoint>(
      queries, maxDistance, [&](const Vec3& p, double bound) { return closestPoint(p, bound); },
      [](const ClosestTrianglePoint& c) { return c.triangle != kNoTriangle; },
      [](const ClosestTrianglePoint& c) { return c.distance; });
}

std::optional<TriangleRayHit> TriangleBvh::intersect(const Vec3& origin, const Vec3& direction) const {
  const RTCRayHit rh = detail::castRay(embree_->scene, origin, direction);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  const auto& c = triangles_[rh.hit.primID];
  // Embree's u, v weigh the second and third corners.
  const std::array<double, 3> bary{1.0 - rh.hit.u - rh.hit.v, rh.hit.u, rh.hit.v};
  return TriangleRayHit{.triangle = rh.hit.primID,
                        .distance = rh.ray.tfar,
                        .point = bary[0] * points_[c[0]] + bary[1] * points_[c[1]] + bary[2] * points_[c[2]],
                        .barycentric = bary};
}

}  // namespace hexforge::spatial
