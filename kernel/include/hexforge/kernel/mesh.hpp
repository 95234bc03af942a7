#pragma once
// The hex mesh with incremental adjacency.
//
// Storage is a handful of flat arrays indexed by id (about 120 bytes per hex for a
// grid-like mesh), so that a 1M-hex mesh with full adjacency stays small and a local
// change touches only the entries of the elements involved:
//  - every (hex, local face) knows the (hex, local face) on the other side, or kNone;
//  - every vertex knows the hex corners that use it, as a singly linked list threaded
//    through a per-corner "next" array and kept sorted by corner handle, so iteration
//    order depends only on the set of live hexes (undo/redo cannot perturb operators).
// A vertex is live exactly when some live hex uses it.
//
// The mesh is changed only through Delta (apply/revert) and Transaction.

#include <cstddef>
#include <cstdint>
#include <string>
#include <span>
#include <vector>

#include "hexforge/kernel/hex_soup.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

struct Delta;
class Transaction;

// What a lenient bulk build had to leave out (used for diagnostics of foreign files).
struct BuildReport {
  std::vector<FaceRef> overfullFaces;  // faces of a quad already shared by two other hexes
  std::size_t overfullQuads = 0;       // distinct quads shared by more than two hexes
};

enum class BuildPolicy {
  Strict,   // a quad shared by more than two hexes is an error
  Lenient,  // such faces stay unpaired and are listed in the BuildReport
};

class Mesh {
 public:
  Mesh() = default;

  // Bulk construction: adjacency built in one pass (much faster than adding hexes one
  // by one). Throws InvariantViolation (Strict) or fills `report` (Lenient).
  static Mesh fromSoup(HexSoup soup, BuildPolicy policy = BuildPolicy::Strict, BuildReport* report = nullptr);

  // A stored state: every hex ever created in the lineage, with its liveness (adjacency
  // is built over the live ones). Throws InvariantViolation on a topological violation.
  static Mesh fromState(HexSoup allHexes, const std::vector<std::uint8_t>& live);

  // Raw arrays, for serialising a state (checkpoints) without copying.
  const std::vector<Vec3>& positions() const { return positions_; }
  const std::vector<HexVertices>& allHexVertices() const { return hexVertices_; }
  const std::vector<std::uint8_t>& liveFlags() const { return hexLive_; }

  // ---- elements -------------------------------------------------------------------
  // Number of ids allocated in this lineage (live or not).
  std::size_t vertexCount() const { return positions_.size(); }
  std::size_t hexCount() const { return hexVertices_.size(); }
  std::size_t liveHexCount() const { return liveHexes_; }
  std::size_t liveVertexCount() const { return usedVertices_; }

  bool hasVertex(VertexId v) const { return v < positions_.size(); }
  bool hasHex(HexId h) const { return h < hexVertices_.size(); }
  bool isLive(HexId h) const { return h < hexLive_.size() && hexLive_[h] != 0; }
  bool isVertexLive(VertexId v) const { return v < starHead_.size() && starHead_[v] != kNone; }

  const Vec3& position(VertexId v) const { return positions_[v]; }
  const HexVertices& vertices(HexId h) const { return hexVertices_[h]; }
  std::array<Vec3, 8> cornerPositions(HexId h) const;
  std::array<VertexId, 4> faceVertices(FaceRef f) const;

  // ---- adjacency ------------------------------------------------------------------
  // The face on the other side of (hex, face), or an invalid FaceRef on the boundary.
  FaceRef neighbor(FaceRef f) const { return unpackFace(faceNeighbor_[f.hex][f.face]); }
  bool isBoundaryFace(FaceRef f) const { return faceNeighbor_[f.hex][f.face] == kNone; }
  std::vector<FaceRef> boundaryFaces() const;  // of live hexes, ascending (hex, face)

  // Calls fn(hex, corner) for every live hex corner at v, ascending by hex id.
  template <class Fn>
  void forEachCorner(VertexId v, Fn&& fn) const {
    for (std::uint32_t c = starHead_[v]; c != kNone; c = cornerNext_[c >> 3][c & 7]) fn(HexId(c >> 3), int(c & 7));
  }
  std::vector<HexId> hexesAroundVertex(VertexId v) const;
  // The live hexes with a corner at any of `vertices`, ascending, each once. Cost in
  // proportion to the corners visited (a bitmap over the hexes for big inputs, a sort
  // for small ones): the one way to gather the hexes a vertex move affects.
  std::vector<HexId> hexesAroundVertices(std::span<const VertexId> vertices) const;
  std::vector<HexId> hexesAroundEdge(VertexId a, VertexId b) const;
  // Local corner index of v in hex h, or -1.
  int cornerOf(HexId h, VertexId v) const;

  // ---- whole-state comparison (for tests and verification) --------------------------
  // Same ids, same bits of every coordinate, same hexes and the same liveness.
  friend bool operator==(const Mesh& a, const Mesh& b);
  // Fingerprint of that same state (FNV-1a over ids, coordinate bits, liveness).
  std::uint64_t stateHash() const;

  // Rough heap footprint of the mesh arrays, for benchmarks.
  std::size_t memoryBytes() const;

  // ---- change (used by Delta and Transaction) --------------------------------------
  void apply(const Delta& delta);   // throws DeltaMismatch / InvariantViolation, mesh unchanged
  void revert(const Delta& delta);  // exact inverse of apply

  bool inTransaction() const { return openTransaction_ != nullptr; }
  // Room for this many vertices and hexes in total (huge pages): a big operator that
  // says how much it will create avoids repeated array doubling and page faults.
  void reserve(std::size_t vertices, std::size_t hexes);

 private:
  friend class Transaction;

  static Mesh build(HexSoup soup, const std::vector<std::uint8_t>* live, BuildPolicy policy, BuildReport* report);

  // Primitive steps; each is undone exactly by its partner.
  VertexId pushVertex(Vec3 p);  // by value: p may live in positions_
  void popVertex();
  void setPosition(VertexId v, const Vec3& p) { positions_[v] = p; }
  HexId pushHex(HexVertices verts, bool live);  // by value: verts may live in hexVertices_
  void popHex();
  void killHex(HexId h);    // unlink a live hex
  void reviveHex(HexId h);  // relink a dead one

  void link(HexId h);
  void unlink(HexId h);
  void insertCorner(VertexId v, std::uint32_t cornerHandle);
  void eraseCorner(VertexId v, std::uint32_t cornerHandle);
  // The free (unpaired) face of another live hex with the same vertex set as (h, f),
  // kNone if there is none. Throws InvariantViolation when the quad is already shared.
  FaceHandle findPartner(HexId h, int f, bool* overfull) const;

  void applySteps(const Delta& delta);
  void revertSteps(const Delta& delta);

  std::vector<Vec3> positions_;
  std::vector<std::uint32_t> starHead_;                 // per vertex: first corner handle
  std::vector<HexVertices> hexVertices_;
  std::vector<std::array<std::uint32_t, 8>> cornerNext_;  // per corner: next corner at that vertex
  std::vector<std::array<FaceHandle, 6>> faceNeighbor_;
  std::vector<std::uint8_t> hexLive_;
  std::size_t liveHexes_ = 0;
  std::size_t usedVertices_ = 0;
  const Transaction* openTransaction_ = nullptr;
};

}  // namespace hexforge::kernel
