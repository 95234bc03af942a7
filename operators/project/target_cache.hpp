#pragma once
// What the projection builds from a target and nothing else — its BVH (from the surface
// and its placement) and its sharp curves (from the surface and an angle) — kept for the
// next run: a user projects onto one target again and again, and a 1M-triangle BVH costs
// about 0.2 s to build. Keyed by the surface's digest (its bytes are immutable) and the
// placement or angle, so an entry is never stale; the few newest are kept. The answers
// of a BVH do not depend on how it was built (ties go to the smaller index), so a cached
// one gives the same bits as a new one.

#include <memory>
#include <vector>

#include "hexforge/kernel/targets.hpp"
#include "hexforge/spatial/sharp_features.hpp"
#include "hexforge/spatial/triangle_bvh.hpp"

namespace hexforge::operators {

// `placedPoints` is target.placedPoints() (the caller has them already).
std::shared_ptr<const spatial::TriangleBvh> targetBvh(const kernel::Target& target,
                                                      const std::vector<kernel::Vec3>& placedPoints);
std::shared_ptr<const spatial::SharpFeatures> targetFeatures(const kernel::Target& target, double angle);

}  // namespace hexforge::operators
