#pragma once
// Private to spatial/: one Embree ray cast, shared by the BVH over the shown quads and the
// one over target triangles (both single-ray, first hit).

#include <limits>

#include <embree3/rtcore.h>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::spatial::detail {

// The first hit along origin + t * direction, t in [tnear, tfar]; hit.geomID is
// RTC_INVALID_GEOMETRY_ID when there is none.
inline RTCRayHit castRay(RTCScene scene, const kernel::Vec3& origin, const kernel::Vec3& direction, float tnear = 0.0f,
                         float tfar = std::numeric_limits<float>::infinity()) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = float(origin.x());
  rh.ray.org_y = float(origin.y());
  rh.ray.org_z = float(origin.z());
  rh.ray.dir_x = float(direction.x());
  rh.ray.dir_y = float(direction.y());
  rh.ray.dir_z = float(direction.z());
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  return rh;
}

}  // namespace hexforge::spatial::detail
