#pragma once
// Lattice points of hexes being refined, turned into vertex ids.
//
// All hexes refined by one operation use one resolution n. A lattice point is
//  - a corner: the parent's vertex;
//  - on an edge or a face: shared with every other hex of the operation that has the same
//    edge or face, found through the mesh adjacency (the face neighbour; the ring of hexes
//    around the edge) and a canonical frame computed from the vertex ids alone, so both
//    sides name the same point; failing that, on an edge or face that is not shared with
//    a hex (a boundary, or the interface to an earlier refinement), a vertex already there
//    is reused — this is what makes refining next to refined hexes conforming;
//  - interior: new.
// New positions are the trilinear interpolation of the parent corners, evaluated over
// only the vertices that carry weight, in ascending id order, so the bits of a shared
// point do not depend on which hex created it (and match a vertex an earlier refinement
// of the neighbour created there).
//
// Vertices are created through the transaction immediately; the caller removes the
// parents and adds the children afterwards (the mesh adjacency must stay that of the
// parents while points are looked up).

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "common/lattice.hpp"
#include "hexforge/kernel/transaction.hpp"

namespace hexforge::operators {

class LatticeVertices {
 public:
  // `hexes`: the live hexes being refined, ascending, without duplicates.
  LatticeVertices(kernel::Transaction& tx, int resolution, std::vector<kernel::HexId> hexes);

  // The vertex at lattice point p of the slot-th hex, created on first use.
  kernel::VertexId at(std::uint32_t slot, const LatticePoint& p);
  // A point at() already produced (kNone if it never did).
  kernel::VertexId known(std::uint32_t slot, const LatticePoint& p) const {
    return points_[std::size_t(slot) * cube_ + lattice::index(p, n_)];
  }

 private:
  // Index of h among the hexes being refined, or kNone.
  std::uint32_t slotOf(kernel::HexId h) const;
  kernel::VertexId edgePoint(std::uint32_t slot, const LatticePoint& p, int axis);
  kernel::VertexId facePoint(std::uint32_t slot, const LatticePoint& p, int axis);
  kernel::VertexId interiorPoint(std::uint32_t slot, const LatticePoint& p);

  // Shared edge point: the same point as seen from the other hexes of the operation
  // around edge (lo, hi), `t` lattice steps from lo. Sets `exposed` when some face at the
  // edge has no neighbour (so an earlier refinement may have left a vertex there).
  kernel::VertexId sharedEdgePoint(kernel::HexId h, int edge, kernel::VertexId lo, kernel::VertexId hi, int t,
                                   bool& exposed) const;
  kernel::VertexId fromOtherHex(kernel::HexId other, kernel::VertexId lo, kernel::VertexId hi, int t) const;
  // A live vertex at exactly `position` among the hexes around `near`, or kNone.
  kernel::VertexId existingVertexAt(const kernel::Vec3& position, std::span<const kernel::VertexId> near) const;

  kernel::Transaction& tx_;
  const kernel::Mesh& mesh_;
  int n_;
  std::size_t cube_;  // (n+1)^3 points per hex
  std::vector<kernel::HexId> hexes_;
  // Slot lookup: dense by hex id when most of the mesh is refined, else a local hash.
  std::vector<std::uint32_t> denseSlot_;
  std::unordered_map<kernel::HexId, std::uint32_t> sparseSlot_;
  std::vector<kernel::VertexId> points_;  // slot * cube_ + lattice index
};

}  // namespace hexforge::operators
