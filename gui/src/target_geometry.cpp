#include "hexforge/gui/target_geometry.hpp"

namespace hexforge::gui {

TargetVertexData targetVertexData(const kernel::Target& target) {
  TargetVertexData out;
  if (!target.surface) return out;
  const kernel::TriangleSurface& s = *target.surface;
  out.positions.reserve(s.points.size() * 3);
  for (const kernel::Vec3& p : s.points) {
    const kernel::Vec3 q = target.placement.apply(p);
    out.positions.push_back(float(q.x()));
    out.positions.push_back(float(q.y()));
    out.positions.push_back(float(q.z()));
  }
  out.indices.reserve(s.triangles.size() * 3);
  for (const auto& t : s.triangles) out.indices.insert(out.indices.end(), t.begin(), t.end());
  return out;
}

TargetBufferBook::Changes TargetBufferBook::sync(const std::vector<kernel::Target>& targets) {
  Changes changes;
  std::map<std::uint32_t, TargetBufferKey> now;
  for (const kernel::Target& t : targets) {
    const TargetBufferKey key{t.surfaceDigest, t.placement};
    auto it = held_.find(t.id);
    if (it == held_.end() || !(it->second == key)) changes.rebuild.push_back(&t);
    now.emplace(t.id, key);
  }
  for (const auto& [id, key] : held_)
    if (!now.count(id)) changes.drop.push_back(id);
  held_ = std::move(now);
  return changes;
}

void TargetBounds::grow(const std::vector<kernel::Target>& targets, kernel::Vec3& lo, kernel::Vec3& hi) {
  std::map<std::uint32_t, Box> now;
  for (const kernel::Target& t : targets) {
    if (!t.surface || t.surface->points.empty()) continue;
    const TargetBufferKey key{t.surfaceDigest, t.placement};
    auto it = boxes_.find(t.id);
    Box box;
    if (it != boxes_.end() && it->second.key == key) {
      box = it->second;
    } else {
      box.key = key;
      box.lo = box.hi = t.placement.apply(t.surface->points.front());
      for (const kernel::Vec3& p : t.surface->points) {
        const kernel::Vec3 q = t.placement.apply(p);
        box.lo = box.lo.cwiseMin(q);
        box.hi = box.hi.cwiseMax(q);
      }
    }
    lo = lo.cwiseMin(box.lo);
    hi = hi.cwiseMax(box.hi);
    now.emplace(t.id, box);
  }
  boxes_ = std::move(now);
}

}  // namespace hexforge::gui
