#pragma once
// The quads a viewer shows and a picker hits: the boundary faces of the live hexes or,
// with an axis-aligned clip, the faces of the kept hexes that no other kept hex covers
// (so the clip reveals interior hexes as a closed surface).
//
// Each shown quad lives in a *slot* (a dense index that consumers use for their own
// arrays: GPU vertex buffers, the BVH's quad buffer). update() follows a change from
// the touched elements of its deltas, so its cost is proportional to the edit, never to
// the mesh; it returns the slots whose content changed (added, removed, moved).

#include <array>
#include <cstdint>
#include <vector>

#include "hexforge/kernel/delta.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::spatial {

using kernel::FaceRef;
using kernel::HexId;
using kernel::VertexId;

struct Clip {
  int axis = -1;        // -1: no clip; 0, 1, 2: keep hexes whose centroid has coordinate <= offset
  double offset = 0.0;
  friend bool operator==(const Clip&, const Clip&) = default;
};

class BoundarySurface {
 public:
  explicit BoundarySurface(const kernel::Mesh& mesh, Clip clip = {});

  // Everything from scratch (a new mesh of the same object, a new clip). Every slot
  // index may change; returns the number of slots.
  std::size_t rebuild();
  void setClip(Clip clip);  // rebuilds when it differs
  const Clip& clip() const { return clip_; }

  // Call after the mesh applied (or reverted) these deltas, with the mesh in its new
  // state. Several deltas of one change may be passed at once.
  std::vector<std::uint32_t> update(const std::vector<const kernel::Delta*>& deltas);

  std::size_t slotCount() const { return slotFace_.size(); }  // including free slots
  std::size_t quadCount() const { return slotFace_.size() - freeSlots_.size(); }
  // The face in a slot; invalid for a free slot.
  FaceRef face(std::uint32_t slot) const { return slotFace_[slot]; }
  // The slot of a face, or kernel::kNone when the face is not shown.
  std::uint32_t slotOf(FaceRef f) const;
  const kernel::Mesh& mesh() const { return mesh_; }

  // Is this live hex kept by the clip (always true without a clip)?
  bool kept(HexId h) const;

 private:
  bool shown(FaceRef f) const;
  void refreshFace(FaceRef f, std::vector<std::uint32_t>& changed);
  void refreshHex(HexId h, std::vector<std::uint32_t>& changed);
  void touchVertex(VertexId v, std::vector<std::uint32_t>& changed);
  void addSlot(FaceRef f, std::vector<std::uint32_t>& changed);
  void freeSlot(std::uint32_t slot, std::vector<std::uint32_t>& changed);

  const kernel::Mesh& mesh_;
  Clip clip_;
  std::vector<FaceRef> slotFace_;
  std::vector<std::uint32_t> freeSlots_;  // LIFO: deterministic reuse
  std::vector<std::uint32_t> faceSlot_;   // by packFace(hex, face)
  std::vector<std::uint32_t> mark_;       // per slot: last update stamp, to dedupe `changed`
  std::uint32_t stamp_ = 0;
};

}  // namespace hexforge::spatial
