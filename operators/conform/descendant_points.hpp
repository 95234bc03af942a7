#pragma once
// Existing points a refinement of this pass must reuse: the vertices of every live
// descendant of a refined parent lying on its face or edge shared with a hex being
// decided, recursing through children refined again. Refining a coarse hex next to a
// region several levels deeper then finds, by exact position, the points the deeper
// refinements created on its faces (they are not in the star of its corners). Only the
// faces and edges shared with live hexes are visited, never the refined volume.

#include <vector>

#include "common/flat_hash_map.hpp"
#include "common/lattice_vertices.hpp"
#include "conform/refined_region.hpp"

namespace hexforge::operators::conform {

class DescendantPoints {
 public:
  DescendantPoints(const kernel::Mesh& mesh, const RefinedRegion& region) : mesh_(mesh), region_(region) {}
  const PointIndex& index() const { return points_; }

  // Indexes the points on every face and edge live hex h shares with a refined parent.
  void addRelations(kernel::HexId h);

 private:
  void add(std::uint32_t parent, int local, bool edge);  // each (parent, face|edge) once

  const kernel::Mesh& mesh_;
  const RefinedRegion& region_;
  PointIndex points_;
  FlatHashMap<std::uint64_t, bool, IdHash> done_{~0ull};
  std::vector<Relation> relations_;
};

}  // namespace hexforge::operators::conform
