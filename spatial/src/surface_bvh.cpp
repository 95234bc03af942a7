#include "hexforge/spatial/surface_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "closest_point_on_triangle.hpp"
#include "coherent_queries.hpp"
#include "embree_ray.hpp"

namespace hexforge::spatial {

using kernel::Vec3;

struct SurfaceBvh::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<RTCGeometry> chunks;  // geometry id = chunk index
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    for (RTCGeometry g : chunks) rtcReleaseGeometry(g);
    if (device) rtcReleaseDevice(device);
  }
};

SurfaceBvh::SurfaceBvh(const BoundarySurface& surface) : surface_(surface), embree_(std::make_unique<Embree>()) {
  embree_->device = rtcNewDevice(nullptr);
  if (!embree_->device) throw std::runtime_error("Embree: cannot create a device");
  embree_->scene = rtcNewScene(embree_->device);
  // Dynamic: a two-level hierarchy, so recommitting rebuilds only the changed chunks.
  rtcSetSceneFlags(embree_->scene, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_LOW);
  indices_.resize(kChunkSlots * 4);
  for (std::size_t i = 0; i < indices_.size(); ++i) indices_[i] = std::uint32_t(i);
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
    coordinateScale_ = std::max(coordinateScale_, p.cwiseAbs().maxCoeff());
  }
}

// Grows the vertex array to whole chunks and (re)attaches every chunk to its part of it
// when the array moved.
void SurfaceBvh::share() {
  const std::size_t want = std::max<std::size_t>(surface_.slotCount(), 1);
  if (want <= sharedSlots_) return;
  const std::size_t chunks = std::max((want + kChunkSlots - 1) / kChunkSlots, 2 * (sharedSlots_ / kChunkSlots));
  const std::size_t capacity = chunks * kChunkSlots;
  const std::size_t old = sharedSlots_;
  vertices_.resize(capacity * 12 + 1);  // Embree reads 16 bytes at the last vertex
  for (std::size_t s = old; s < capacity; ++s) writeSlot(std::uint32_t(s));
  while (embree_->chunks.size() < chunks) {
    RTCGeometry g = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_QUAD);
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_MEDIUM);
    rtcAttachGeometryByID(embree_->scene, g, unsigned(embree_->chunks.size()));
    embree_->chunks.push_back(g);
  }
  for (std::size_t c = 0; c < chunks; ++c) {
    rtcSetSharedGeometryBuffer(embree_->chunks[c], RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(),
                               c * kChunkSlots * 12 * sizeof(float), 3 * sizeof(float), kChunkSlots * 4);
    rtcSetSharedGeometryBuffer(embree_->chunks[c], RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, indices_.data(), 0,
                               4 * sizeof(std::uint32_t), kChunkSlots);
  }
  dirtyChunks_.assign(chunks, 1);
  sharedSlots_ = capacity;
  dirty_ = true;
}

void SurfaceBvh::reset() {
  share();
  for (std::size_t s = 0; s < sharedSlots_; ++s) writeSlot(std::uint32_t(s));
  std::fill(dirtyChunks_.begin(), dirtyChunks_.end(), 1);
  dirty_ = true;
}

void SurfaceBvh::update(const std::vector<std::uint32_t>& changed) {
  if (changed.empty()) return;
  share();
  for (std::uint32_t s : changed) {
    writeSlot(s);
    dirtyChunks_[s / kChunkSlots] = 1;
  }
  dirty_ = true;
}

void SurfaceBvh::commit() const {
  if (!dirty_) return;
  for (std::size_t c = 0; c < dirtyChunks_.size(); ++c) {
    if (!dirtyChunks_[c]) continue;
    rtcUpdateGeometryBuffer(embree_->chunks[c], RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(embree_->chunks[c]);
    dirtyChunks_[c] = 0;
  }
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
  const RTCRayHit rh = detail::castRay(embree_->scene, origin, direction);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  const std::size_t slot = std::size_t(rh.hit.geomID) * kChunkSlots + rh.hit.primID;
  if (slot >= surface_.slotCount()) return std::nullopt;
  const FaceRef f = surface_.face(std::uint32_t(slot));
  if (!f.valid()) return std::nullopt;

  SurfaceHit hit;
  hit.slot = std::uint32_t(slot);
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

// What a point query carries through Embree's traversal (see TriangleBvh's TriangleQuery).
struct SurfaceQuery {
  const SurfaceBvh* bvh;
  Vec3 p;
  double scale;
  SurfaceClosestPoint best;

  static bool visit(RTCPointQueryFunctionArguments* args) {
    auto* q = static_cast<SurfaceQuery*>(args->userPtr);
    const std::size_t slot = std::size_t(args->geomID) * SurfaceBvh::kChunkSlots + args->primID;
    const BoundarySurface& surface = q->bvh->surface_;
    if (slot >= surface.slotCount()) return false;
    const FaceRef f = surface.face(std::uint32_t(slot));
    if (!f.valid()) return false;
    const auto c = surface.mesh().faceVertices(f);
    auto at = [&](int k) -> const Vec3& { return surface.mesh().position(c[k]); };
    // Embree's split of a quad, so rays and closest points see one surface.
    const auto first = detail::closestPointOnTriangle(q->p, at(0), at(1), at(3));
    const auto second = detail::closestPointOnTriangle(q->p, at(2), at(3), at(1));
    const double d1 = (first.point - q->p).norm(), d2 = (second.point - q->p).norm();
    const double d = std::min(d1, d2);
    if (!(d < q->best.distance || (d == q->best.distance && slot < q->best.slot))) return false;
    q->best = {.slot = std::uint32_t(slot), .face = f, .point = d1 <= d2 ? first.point : second.point, .distance = d};
    args->query->radius = detail::widenedRadius(d, q->scale);
    return true;
  }
};

std::optional<SurfaceClosestPoint> SurfaceBvh::closestPoint(const Vec3& p, double maxDistance) const {
  commit();
  SurfaceQuery q{.bvh = this, .p = p, .scale = std::max(coordinateScale_, p.cwiseAbs().maxCoeff()), .best = {}};
  q.best.distance = maxDistance;
  RTCPointQuery query{};
  query.x = float(p.x());
  query.y = float(p.y());
  query.z = float(p.z());
  query.time = 0;
  query.radius = std::isinf(maxDistance) ? std::numeric_limits<float>::infinity() : detail::widenedRadius(maxDistance, q.scale);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(embree_->scene, &query, &context, &SurfaceQuery::visit, &q);
  if (q.best.slot == kernel::kNone) return std::nullopt;
  return q.best;
}

std::vector<std::optional<SurfaceClosestPoint>> SurfaceBvh::closestPoints(std::span<const Vec3> queries,
                                                                          double maxDistance) const {
  commit();  // once, before the threads: commit() changes the BVH
  return detail::coherentClosestPoints<std::optional<SurfaceClosestPoint>>(
      queries, maxDistance, [&](const Vec3& p, double bound) { return closestPoint(p, bound); },
      [](const std::optional<SurfaceClosestPoint>& c) { return c.has_value(); },
      [](const std::optional<SurfaceClosestPoint>& c) { return c->distance; });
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
