#include "hexforge/gui/scene.hpp"

#include <limits>

namespace hexforge::gui {

std::uint32_t groupTint(const kernel::DocumentState& state, kernel::FaceRef f) {
  for (const kernel::Group& g : state.groups())
    if (g.kind == kernel::GroupKind::Faces && state.contains(g.id, kernel::packFace(f.hex, f.face))) return g.id;
  for (const kernel::Group& g : state.groups())
    if (g.kind == kernel::GroupKind::Hexes && state.contains(g.id, f.hex)) return g.id;
  return 0;
}

Scene::Scene(const kernel::Mesh& mesh, spatial::Clip clip) : surface_(mesh, clip), bvh_(surface_) {
  geometry_.reset(surface_);
}

bool Scene::wantsRebuild(const kernel::Mesh& mesh, const std::vector<const kernel::Delta*>& deltas) {
  // A move costs the surface a few slot lookups (BoundarySurface's moves-only path), far
  // less than a born or killed hex, which re-decides the faces around it.
  std::size_t touched = 0;
  for (const kernel::Delta* d : deltas)
    touched += d->addedVertices.size() + d->moves.size() / 4 + d->killedHexes.size() + d->bornHexes.size();
  return touched * kRebuildFraction > mesh.liveHexCount() + mesh.liveVertexCount();
}

void Scene::rebuild() {
  surface_.rebuild();
  bvh_.reset();
  geometry_.reset(surface_);
  flaggedSlots_.clear();
  retint();
  reapplySelection();
  ++rebuilds_;
}

void Scene::update(const std::vector<const kernel::Delta*>& deltas) {
  if (wantsRebuild(mesh(), deltas)) {
    rebuild();
    return;
  }
  const std::vector<std::uint32_t> changed = surface_.update(deltas);
  bvh_.update(changed);
  geometry_.update(surface_, changed);
  tint(changed);
  reapplySelection();
}

void Scene::update(const kernel::Change& change) {
  std::vector<const kernel::Delta*> deltas;
  for (const auto& step : change.steps) deltas.push_back(&step.event->delta);
  update(deltas);
}

void Scene::setClip(spatial::Clip clip) {
  if (clip == surface_.clip()) return;
  surface_.setClip(clip);
  bvh_.reset();
  geometry_.reset(surface_);
  flaggedSlots_.clear();
  retint();
  reapplySelection();
}

void Scene::setTint(FaceTint tint) {
  tint_ = std::move(tint);
  retint();
}

void Scene::retint() {
  std::vector<std::uint32_t> all(surface_.slotCount());
  for (std::uint32_t s = 0; s < all.size(); ++s) all[s] = s;
  tint(all);
}

void Scene::tint(const std::vector<std::uint32_t>& slots) {
  for (std::uint32_t s : slots) {
    if (s >= geometry_.slotCount()) continue;
    const kernel::FaceRef f = surface_.face(s);
    geometry_.setTint(s, tint_ && f.valid() ? tint_(f) : 0);
  }
}

void Scene::setSelectedFaces(const std::vector<kernel::FaceRef>& faces, const std::vector<kernel::HexId>& hexes) {
  selectedFaces_ = faces;
  selectedHexes_ = hexes;
  reapplySelection();
}

void Scene::reapplySelection() {
  for (std::uint32_t s : flaggedSlots_)
    if (s < geometry_.slotCount()) geometry_.setSelected(s, false);
  flaggedSlots_.clear();
  auto flag = [&](kernel::FaceRef f) {
    const std::uint32_t s = surface_.slotOf(f);
    if (s == kernel::kNone) return;
    geometry_.setSelected(s, true);
    flaggedSlots_.push_back(s);
  };
  for (const auto& f : selectedFaces_) flag(f);
  for (kernel::HexId h : selectedHexes_)
    for (int f = 0; f < 6; ++f) flag({h, std::uint8_t(f)});
}

void Scene::bounds(Vec3& lo, Vec3& hi) const {
  const kernel::Mesh& m = mesh();
  lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (kernel::VertexId v = 0; v < m.vertexCount(); ++v) {
    if (!m.isVertexLive(v)) continue;
    lo = lo.cwiseMin(m.position(v));
    hi = hi.cwiseMax(m.position(v));
  }
  if (lo.x() > hi.x()) lo = Vec3::Zero(), hi = Vec3::Ones();
}

}  // namespace hexforge::gui
