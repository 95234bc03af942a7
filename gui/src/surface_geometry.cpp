#include "hexforge/gui/surface_geometry.hpp"

#include <algorithm>

#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/quality.hpp"

namespace hexforge::gui {

void SurfaceGeometry::reset(const spatial::BoundarySurface& surface) {
  data_.assign(surface.slotCount() * kFloatsPerSlot, 0.0f);
  for (std::uint32_t s = 0; s < surface.slotCount(); ++s) writeSlot(surface, s);
  dirty_.clear();
  resized_ = true;
}

void SurfaceGeometry::writeSlot(const spatial::BoundarySurface& surface, std::uint32_t slot) {
  float* out = data_.data() + std::size_t(slot) * kFloatsPerSlot;
  const spatial::FaceRef f = surface.face(slot);
  if (!f.valid()) {  // a free slot: four coincident vertices draw nothing
    std::fill(out, out + kFloatsPerSlot, 0.0f);
    return;
  }
  const kernel::Mesh& mesh = surface.mesh();
  const auto corners = mesh.faceVertices(f);
  const kernel::Vec3 n = kernel::faceNormal(mesh, f);
  const float sj = float(kernel::scaledJacobian(mesh, f.hex));
  const float flags = out[7];
  for (int k = 0; k < 4; ++k) {
    const kernel::Vec3& p = mesh.position(corners[k]);
    float* v = out + k * kFloatsPerVertex;
    v[0] = float(p.x()), v[1] = float(p.y()), v[2] = float(p.z());
    v[3] = float(n.x()), v[4] = float(n.y()), v[5] = float(n.z());
    v[6] = sj;
    v[7] = flags;
  }
}

void SurfaceGeometry::markDirty(std::uint32_t slot) { dirty_.push_back(slot); }

void SurfaceGeometry::update(const spatial::BoundarySurface& surface, const std::vector<std::uint32_t>& changed) {
  if (surface.slotCount() * kFloatsPerSlot > data_.size()) {
    // Grow geometrically so that a run of small edits does not reallocate every time.
    const std::size_t want = std::max(surface.slotCount(), slotCount() + slotCount() / 2);
    data_.resize(want * kFloatsPerSlot, 0.0f);
    resized_ = true;
  }
  for (std::uint32_t s : changed) {
    float* out = data_.data() + std::size_t(s) * kFloatsPerSlot;
    if (!surface.face(s).valid()) out[7] = 0;  // a freed slot forgets its selection and tint
    writeSlot(surface, s);
    markDirty(s);
  }
}

namespace {

void writeFlags(float* out, std::uint32_t flags) {
  for (int k = 0; k < 4; ++k) out[k * kFloatsPerVertex + 7] = float(flags);
}

}  // namespace

void SurfaceGeometry::setSelected(std::uint32_t slot, bool selected) {
  float* out = data_.data() + std::size_t(slot) * kFloatsPerSlot;
  const std::uint32_t old = std::uint32_t(out[7]);
  const std::uint32_t now = selected ? old | kFlagSelected : old & ~kFlagSelected;
  if (now == old) return;
  writeFlags(out, now);
  markDirty(slot);
}

void SurfaceGeometry::setTint(std::uint32_t slot, std::uint32_t groupId) {
  float* out = data_.data() + std::size_t(slot) * kFloatsPerSlot;
  const std::uint32_t old = std::uint32_t(out[7]);
  const std::uint32_t now = (old & kFlagSelected) | (groupId << kTintShift);
  if (now == old) return;
  writeFlags(out, now);
  markDirty(slot);
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> SurfaceGeometry::takeDirtyRuns(bool* resized) {
  *resized = resized_;
  resized_ = false;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> runs;
  std::sort(dirty_.begin(), dirty_.end());
  for (std::uint32_t s : dirty_) {
    if (!runs.empty() && s <= runs.back().second) runs.back().second = std::max(runs.back().second, s + 1);
    else runs.push_back({s, s + 1});
  }
  dirty_.clear();
  return runs;
}

}  // namespace hexforge::gui
