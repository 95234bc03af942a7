#include "hexforge/spatial/boundary_surface.hpp"

#include <algorithm>

#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::spatial {

using kernel::kNone;

BoundarySurface::BoundarySurface(const kernel::Mesh& mesh, Clip clip) : mesh_(mesh), clip_(clip) { rebuild(); }

bool BoundarySurface::kept(HexId h) const {
  if (!mesh_.isLive(h)) return false;
  if (clip_.axis < 0) return true;
  double c = 0;
  for (VertexId v : mesh_.vertices(h)) c += mesh_.position(v)[clip_.axis];
  return c / 8.0 <= clip_.offset;
}

bool BoundarySurface::shown(FaceRef f) const {
  if (!kept(f.hex)) return false;
  const FaceRef other = mesh_.neighbor(f);
  return !other.valid() || !kept(other.hex);
}

std::uint32_t BoundarySurface::slotOf(FaceRef f) const {
  const std::size_t key = kernel::packFace(f.hex, f.face);
  return key < faceSlot_.size() ? faceSlot_[key] : kNone;
}

std::size_t BoundarySurface::rebuild() {
  slotFace_.clear();
  freeSlots_.clear();
  // Room for an eighth more hexes: the first edits after opening a big mesh then extend
  // the table in place instead of copying and filling one twice its size (tens of ms at
  // 1M hexes, on the keystroke).
  const std::size_t entries = mesh_.hexCount() * 6;
  faceSlot_.clear();
  faceSlot_.reserve(entries + entries / 8 + 6);
  faceSlot_.assign(entries, kNone);
  for (HexId h = 0; h < mesh_.hexCount(); ++h) {
    if (!kept(h)) continue;
    for (int f = 0; f < 6; ++f) {
      const FaceRef face{h, std::uint8_t(f)};
      if (!shown(face)) continue;
      faceSlot_[kernel::packFace(h, f)] = std::uint32_t(slotFace_.size());
      slotFace_.push_back(face);
    }
  }
  mark_.assign(slotFace_.size(), 0);
  return slotFace_.size();
}

void BoundarySurface::setClip(Clip clip) {
  if (clip == clip_) return;
  clip_ = clip;
  rebuild();
}

void BoundarySurface::addSlot(FaceRef f, std::vector<std::uint32_t>& changed) {
  const std::size_t key = kernel::packFace(f.hex, f.face);
  // Grows by an eighth (still amortised O(1) per face): doubling would fill millions of
  // entries on one edit of a big mesh.
  if (faceSlot_.size() <= key) faceSlot_.resize(std::max(faceSlot_.size() + faceSlot_.size() / 8, key + 6), kNone);
  std::uint32_t slot;
  if (!freeSlots_.empty()) {
    slot = freeSlots_.back();
    freeSlots_.pop_back();
    slotFace_[slot] = f;
  } else {
    slot = std::uint32_t(slotFace_.size());
    slotFace_.push_back(f);
    mark_.push_back(0);
  }
  faceSlot_[kernel::packFace(f.hex, f.face)] = slot;
  if (mark_[slot] != stamp_) {
    mark_[slot] = stamp_;
    changed.push_back(slot);
  }
}

void BoundarySurface::freeSlot(std::uint32_t slot, std::vector<std::uint32_t>& changed) {
  const FaceRef f = slotFace_[slot];
  faceSlot_[kernel::packFace(f.hex, f.face)] = kNone;
  slotFace_[slot] = FaceRef{};
  freeSlots_.push_back(slot);
  if (mark_[slot] != stamp_) {
    mark_[slot] = stamp_;
    changed.push_back(slot);
  }
}

void BoundarySurface::refreshFace(FaceRef face, std::vector<std::uint32_t>& changed) {
  const std::uint32_t slot = slotOf(face);
  const bool want = mesh_.hasHex(face.hex) && shown(face);
  if (want && slot == kNone) addSlot(face, changed);
  else if (!want && slot != kNone) freeSlot(slot, changed);
  else if (want && mark_[slot] != stamp_) {  // stays shown: its corners may have moved
    mark_[slot] = stamp_;
    changed.push_back(slot);
  }
}

// The six faces of h and, for a live hex, the faces across them (a hex entering or
// leaving the clip changes what its neighbours show).
void BoundarySurface::refreshHex(HexId h, std::vector<std::uint32_t>& changed) {
  const bool live = mesh_.isLive(h);
  for (int f = 0; f < 6; ++f) {
    const FaceRef face{h, std::uint8_t(f)};
    refreshFace(face, changed);
    if (live) {
      const FaceRef other = mesh_.neighbor(face);
      if (other.valid()) refreshFace(other, changed);
    }
  }
}

void BoundarySurface::touchVertex(VertexId v, std::vector<std::uint32_t>& changed) {
  if (!mesh_.hasVertex(v) || !mesh_.isVertexLive(v)) return;
  mesh_.forEachCorner(v, [&](HexId h, int) { refreshHex(h, changed); });
}

std::vector<std::uint32_t> BoundarySurface::update(const std::vector<const kernel::Delta*>& deltas) {
  std::vector<std::uint32_t> changed;
  if (++stamp_ == 0) {  // wrapped: clear the marks once every 4G updates
    std::fill(mark_.begin(), mark_.end(), 0);
    stamp_ = 1;
  }
  // The hexes born or killed, and every live hex sharing a vertex with them (their
  // faces may have become or stopped being boundary, or moved in or out of the clip).
  auto touchHexVertices = [&](const kernel::HexVertices& vs) {
    for (VertexId v : vs) touchVertex(v, changed);
  };
  // Moves alone change no face's "shown" without a clip (boundary faces stay boundary):
  // only the slots of faces at a moved corner get new content. That is 3 lookups per
  // corner instead of re-deciding 12 faces per hex, what a drag of 100K vertices needs.
  const bool movesOnly = clip_.axis < 0 && std::all_of(deltas.begin(), deltas.end(), [](const kernel::Delta* d) {
    return d->addedVertices.empty() && d->killedHexes.empty() && d->bornHexes.empty();
  });
  if (movesOnly) {
    std::size_t moves = 0;
    for (const kernel::Delta* d : deltas) moves += d->moves.size();
    if (moves * 8 > slotFace_.size()) {
      // More corners to visit than there are slots: one pass over the slots with the
      // moved vertices marked is cheaper (a big drag moves mostly interior vertices).
      std::vector<std::uint64_t> moved((mesh_.vertexCount() + 63) / 64, 0);
      for (const kernel::Delta* d : deltas)
        for (const auto& m : d->moves)
          if (m.vertex < mesh_.vertexCount()) moved[m.vertex >> 6] |= std::uint64_t(1) << (m.vertex & 63);
      auto isMoved = [&](VertexId v) { return (moved[v >> 6] >> (v & 63)) & 1; };
      for (std::uint32_t slot = 0; slot < slotFace_.size(); ++slot) {
        const FaceRef f = slotFace_[slot];
        if (!f.valid() || mark_[slot] == stamp_) continue;
        const auto q = mesh_.faceVertices(f);
        if (isMoved(q[0]) || isMoved(q[1]) || isMoved(q[2]) || isMoved(q[3])) {
          mark_[slot] = stamp_;
          changed.push_back(slot);
        }
      }
      return changed;
    }
    for (const kernel::Delta* d : deltas)
      for (const auto& m : d->moves) {
        if (!mesh_.hasVertex(m.vertex)) continue;
        mesh_.forEachCorner(m.vertex, [&](HexId h, int corner) {
          for (int f : kernel::hex::kCornerFaces[corner]) {
            const std::uint32_t slot = slotOf({h, std::uint8_t(f)});
            if (slot != kNone && mark_[slot] != stamp_) {
              mark_[slot] = stamp_;
              changed.push_back(slot);
            }
          }
        });
      }
    return changed;
  }
  for (const kernel::Delta* d : deltas) {
    for (HexId h : d->killedHexes) {
      refreshHex(h, changed);
      touchHexVertices(mesh_.vertices(h));
    }
    for (std::size_t i = 0; i < d->bornHexes.size(); ++i) {
      refreshHex(HexId(d->firstHex + i), changed);
      touchHexVertices(d->bornHexes[i]);
    }
    for (const auto& m : d->moves) touchVertex(m.vertex, changed);
  }
  // A moved vertex can move hexes across the clip plane: their neighbours were touched
  // through the shared vertices above.
  return changed;
}

}  // namespace hexforge::spatial
