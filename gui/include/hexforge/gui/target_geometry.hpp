#pragma once
// What the viewport draws of the document's target surfaces, without Qt or GL: each
// target's triangles as float vertex data in model coordinates (placement applied), and
// the bookkeeping that says which targets' buffers are out of date. A target's buffer
// depends only on its triangles (the digest) and its placement, so a mesh edit, an undo
// of one, or any other event that leaves the targets alone rebuilds nothing: a
// 1M-triangle target costs its build once, not on every edit.

#include <cstdint>
#include <map>
#include <vector>

#include "hexforge/kernel/targets.hpp"

namespace hexforge::gui {

// One target's triangles for the GPU: its placed points (xyz floats, the surface's order)
// and three indices per triangle into them.
struct TargetVertexData {
  std::vector<float> positions;
  std::vector<std::uint32_t> indices;
};
// The placement is applied in double, then rounded to float: a target far from the
// origin keeps its shape.
TargetVertexData targetVertexData(const kernel::Target& target);

// What a target's buffer was built from.
struct TargetBufferKey {
  kernel::BlobDigest digest{};
  kernel::Placement placement;
  friend bool operator==(const TargetBufferKey&, const TargetBufferKey&) = default;
};

// The buffers held (by target id) against the targets of a state.
class TargetBufferBook {
 public:
  struct Changes {
    std::vector<const kernel::Target*> rebuild;  // new, or their triangles or placement changed
    std::vector<std::uint32_t> drop;             // ids no longer among the targets
    bool empty() const { return rebuild.empty() && drop.empty(); }
  };
  // Compares with what is held and records `targets` as held: O(targets), no geometry.
  Changes sync(const std::vector<kernel::Target>& targets);
  void clear() { held_.clear(); }
  std::size_t size() const { return held_.size(); }

 private:
  std::map<std::uint32_t, TargetBufferKey> held_;
};

// The bounding box of the targets' placed points, grown into lo/hi (fit all shows them
// too). Each target's box is kept by its buffer key, so fitting again after a resize or
// a mesh edit does not walk a big target's points again.
class TargetBounds {
 public:
  void grow(const std::vector<kernel::Target>& targets, kernel::Vec3& lo, kernel::Vec3& hi);

 private:
  struct Box {
    TargetBufferKey key;
    kernel::Vec3 lo, hi;
  };
  std::map<std::uint32_t, Box> boxes_;
};

}  // namespace hexforge::gui
