#include "hexforge/spatial/surface_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <embree3/rtcore.h>

namespace hexforge::spatial {

using kernel::Vec3;

struct SurfaceBvh::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  RTCGeometry geometry = nullptr;
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (geometry) rtcReleaseGeometry(geometry);
    if (device) rtcReleaseDevice(device);
  }
};

SurfaceBvh::SurfaceBvh(const BoundarySurface& surface) : surface_(surface), embree_(std::make_unique<Embree>()) {
  embree_->device = rtcNewDevice(nullptr);
  if (!embree_->device) throw std::runtime_error("Embree: cannot create a device");
  embree_->scene = rtcNewScene(embree_->device);
  embree_->geometry = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_QUAD);
  rtcAttachGeometry(embree_->scene, embree_->geometry);
  reset();
}

SurfaceBvh::~SurfaceBvh() = default;

// Free slots get NaN corners: Embree's builders skip primitives with invalid vertices,
// so a removed face can never be hit.
void SurfaceBvh::writeSlot(std::uint32_t slot) {
  float* out = vertices_.data() + std::size_t(slot) * 12;
  const FaceRef f = slot < surface_.slotCount() ? surface_.face(slot) : FaceRef{};
  if (!f.valid()) {
    for (int i = 0; i < 12; ++i) out[i] = std::numeric_limits<float>::quiet_NaN();
    return;
  }
  const auto corners = surface_.mesh().faceVertices(f);
  for (int k = 0; k < 4; ++k) {
    const Vec3& p = surface_.mesh().position(corners[k]);
    for (int c = 0; c < 3; ++c) out[k * 3 + c] = float(p[c]);
  }
}

// (Re)attaches the arrays to the geometry when their capacity changed.
void SurfaceBvh::share() {
  const std::size_t want = std::max<std::size_t>(surface_.slotCount(), 1);
  if (want <= sharedSlots_) return;
  std::size_t capacity = std::max<std::size_t>(sharedSlots_ * 2, want);
  const std::size_t old = sharedSlots_;
  vertices_.resize(capacity * 12 + 1);  // Embree reads 16 bytes at the last vertex
  indices_.resize(capacity * 4);
  for (std::size_t s = old; s < capacity; ++s) {
    for (int k = 0; k < 4; ++k) indices_[s * 4 + k] = std::uint32_t(s * 4 + k);
    writeSlot(std::uint32_t(s));
  }
  rtcSetSharedGeometryBuffer(embree_->geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(), 0,
                             3 * sizeof(float), capacity * 4);
  rtcSetSharedGeometryBuffer(embree_->geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, indices_.data(), 0,
                             4 * sizeof(std::uint32_t), capacity);
  sharedSlots_ = capacity;
  dirty_ = true;
}

void SurfaceBvh::reset() {
  share();
  for (std::size_t s = 0; s < sharedSlots_; ++s) writeSlot(std::uint32_t(s));
  dirty_ = true;
}

void SurfaceBvh::update(const std::vector<std::uint32_t>& changed) {
  if (changed.empty()) return;
  share();
  for (std::uint32_t s : changed) writeSlot(s);
  dirty_ = true;
}

void SurfaceBvh::commit() const {
  if (!dirty_) return;
  rtcUpdateGeometryBuffer(embree_->geometry, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcUpdateGeometryBuffer(embree_->geometry, RTC_BUFFER_TYPE_INDEX, 0);
  rtcCommitGeometry(embree_->geometry);
  rtcCommitScene(embree_->scene);
  dirty_ = false;
}

namespace {

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

std::optional<SurfaceHit> SurfaceBvh::intersect(const Vec3& origin, const Vec3& direction) const {
  commit();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = float(origin.x());
  rh.ray.org_y = float(origin.y());
  rh.ray.org_z = float(origin.z());
  rh.ray.dir_x = float(direction.x());
  rh.ray.dir_y = float(direction.y());
  rh.ray.dir_z = float(direction.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || rh.hit.primID >= surface_.slotCount()) return std::nullopt;
  const FaceRef f = surface_.face(rh.hit.primID);
  if (!f.valid()) return std::nullopt;

  SurfaceHit hit;
  hit.slot = rh.hit.primID;
  hit.face = f;
  hit.distance = rh.ray.tfar;
  hit.point = origin + double(rh.ray.tfar) * direction;
  const auto corners = surface_.mesh().faceVertices(f);
  double bestEdge = std::numeric_limits<double>::infinity(), bestVertex = bestEdge;
  for (int k = 0; k < 4; ++k) {
    const Vec3& a = surface_.mesh().position(corners[k]);
    const Vec3& b = surface_.mesh().position(corners[(k + 1) % 4]);
    if (const double d = segmentDistance(hit.point, a, b); d < bestEdge) {
      bestEdge = d;
      hit.edge = {corners[k], corners[(k + 1) % 4]};
    }
    if (const double d = (a - hit.point).norm(); d < bestVertex) {
      bestVertex = d;
      hit.vertex = corners[k];
    }
  }
  return hit;
}

bool SurfaceBvh::occluded(const Vec3& from, const Vec3& to) const {
  commit();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  const Vec3 d = to - from;
  ray.org_x = float(from.x());
  ray.org_y = float(from.y());
  ray.org_z = float(from.z());
  ray.dir_x = float(d.x());
  ray.dir_y = float(d.y());
  ray.dir_z = float(d.z());
  ray.tnear = 1e-4f;
  ray.tfar = 1.0f - 1e-4f;
  ray.mask = 0xFFFFFFFFu;
  rtcOccluded1(embree_->scene, &context, &ray);
  return ray.tfar < 0;  // Embree sets tfar to -inf on a hit
}

}  // namespace hexforge::spatial
