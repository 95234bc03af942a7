#pragma once
// An Embree BVH over the quads of a BoundarySurface: ray picking (which face, and its
// closest edge and vertex) and visibility tests. Kept in step with the surface by
// passing it the slots each update changed; the BVH is recommitted lazily, on the first
// query after a change. Slots are grouped in chunks of kChunkSlots, one Embree geometry
// each, in a dynamic (two-level) scene: a local edit rebuilds the BVHs of the chunks it
// touched and the small top level, not the whole surface.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "hexforge/spatial/boundary_surface.hpp"

namespace hexforge::spatial {

struct SurfaceHit {
  std::uint32_t slot = kernel::kNone;
  FaceRef face;
  double distance = 0;  // along the ray (in units of the direction's length)
  kernel::Vec3 point;
  std::pair<VertexId, VertexId> edge;  // the face edge closest to the hit point
  VertexId vertex = kernel::kNone;     // the face corner closest to the hit point
};

// The closest point of the shown quads to a query point. A quad is taken as Embree's two
// triangles (corners 0 1 3 and 2 3 1), the same surface its rays hit.
struct SurfaceClosestPoint {
  std::uint32_t slot = kernel::kNone;
  FaceRef face;
  kernel::Vec3 point = kernel::Vec3::Zero();
  double distance = std::numeric_limits<double>::infinity();
};

class SurfaceBvh {
 public:
  explicit SurfaceBvh(const BoundarySurface& surface);
  ~SurfaceBvh();
  SurfaceBvh(const SurfaceBvh&) = delete;
  SurfaceBvh& operator=(const SurfaceBvh&) = delete;

  // All slots from the surface (after BoundarySurface::rebuild).
  void reset();
  // These slots changed (BoundarySurface::update's result).
  void update(const std::vector<std::uint32_t>& changed);

  // Nearest quad along origin + t * direction, t > 0.
  std::optional<SurfaceHit> intersect(const kernel::Vec3& origin, const kernel::Vec3& direction) const;
  // Is some quad strictly between `from` and `to` (ends excluded by a small margin)?
  bool occluded(const kernel::Vec3& from, const kernel::Vec3& to) const;

  // The closest point of the shown quads to p, no farther than maxDistance (Embree's
  // rtcPointQuery over the same BVH; distances in double from the mesh's positions). Among
  // equally close quads the smallest slot wins, as a brute-force loop over the slots would.
  std::optional<SurfaceClosestPoint> closestPoint(const kernel::Vec3& p,
                                                  double maxDistance = std::numeric_limits<double>::infinity()) const;
  // One closestPoint per query, in parallel (TBB); result i belongs to queries[i].
  std::vector<std::optional<SurfaceClosestPoint>> closestPoints(
      std::span<const kernel::Vec3> queries, double maxDistance = std::numeric_limits<double>::infinity()) const;

  // Brings the BVH up to date now (queries do it on demand); for benchmarks.
  void commit() const;

 private:
  static constexpr std::size_t kChunkSlots = 2048;
  void writeSlot(std::uint32_t slot);
  void share();

  struct Embree;
  friend struct SurfaceQuery;
  const BoundarySurface& surface_;
  std::unique_ptr<Embree> embree_;
  std::vector<float> vertices_;        // 4 corners per slot, xyz (+1 spare float for Embree)
  std::vector<std::uint32_t> indices_;  // one chunk's quads: 0 1 2 3, 4 5 6 7, ... (shared by all)
  std::size_t sharedSlots_ = 0;         // slot capacity the Embree buffers were shared with
  double coordinateScale_ = 0;          // largest |coordinate| ever written, for point queries' margin
  mutable std::vector<std::uint8_t> dirtyChunks_;
  mutable bool dirty_ = true;
};

}  // namespace hexforge::spatial
