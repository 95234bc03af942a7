#pragma once
// The CPU side of the viewport's vertex buffer: 4 vertices per surface slot, each
// position, face normal, scaled Jacobian of the owning hex and state flags. Only the
// slots a change touched are rewritten, and the renderer uploads only the runs of
// slots that changed (the incremental "GPU buffers from deltas" of the issue).

#include <cstdint>
#include <utility>
#include <vector>

#include "hexforge/spatial/boundary_surface.hpp"

namespace hexforge::gui {

inline constexpr int kFloatsPerVertex = 8;  // x y z, nx ny nz, sj, flags
inline constexpr int kFloatsPerSlot = 4 * kFloatsPerVertex;
inline constexpr std::uint32_t kFlagSelected = 1;
// Above the flags (bit 1 is the shader's hover): the id of the group whose colour the
// slot shows, 0 for none (exact in a float up to 2^22 groups).
inline constexpr int kTintShift = 2;

class SurfaceGeometry {
 public:
  // All slots (after the surface was rebuilt).
  void reset(const spatial::BoundarySurface& surface);
  // These slots changed (their flags are kept).
  void update(const spatial::BoundarySurface& surface, const std::vector<std::uint32_t>& changed);
  void setSelected(std::uint32_t slot, bool selected);  // the tint stays
  void setTint(std::uint32_t slot, std::uint32_t groupId);  // the selection stays
  std::uint32_t flags(std::uint32_t slot) const { return std::uint32_t(data_[std::size_t(slot) * kFloatsPerSlot + 7]); }

  const std::vector<float>& data() const { return data_; }
  std::size_t slotCount() const { return data_.size() / kFloatsPerSlot; }

  // Runs [first, last) of slots changed since the last call, merged and ascending; and
  // whether the whole buffer must be reallocated (it grew, or was reset).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> takeDirtyRuns(bool* resized);

 private:
  void writeSlot(const spatial::BoundarySurface& surface, std::uint32_t slot);
  void markDirty(std::uint32_t slot);

  std::vector<float> data_;
  std::vector<std::uint32_t> dirty_;
  bool resized_ = true;
};

}  // namespace hexforge::gui
