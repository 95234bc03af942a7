#include "conform/descendant_points.hpp"

#include "conform/grid_touching.hpp"

namespace hexforge::operators::conform {

using kernel::HexId;
using kernel::kNone;
using kernel::VertexId;

void DescendantPoints::addRelations(HexId h) {
  for (int f = 0; f < hex::kFaces; ++f)
    if (const Relation* r = region_.faceRelation(h, f)) add(r->parent, r->local, false);
  for (int e = 0; e < hex::kEdges; ++e) {
    relations_.clear();
    region_.edgeRelations(h, e, relations_);
    for (const Relation& r : relations_) add(r.parent, r.local, true);
  }
}

void DescendantPoints::add(std::uint32_t parent, int local, bool edge) {
  const RefinedParent& p = region_.parents()[parent];
  if (p.kind != ParentKind::Grid3) return;
  const std::uint64_t key = (std::uint64_t(parent) << 5) | (std::uint64_t(edge) << 4) | std::uint64_t(local);
  if (done_.find(key)) return;
  done_.insert(key, true);
  const auto visit = [&](int k) {
    const HexId c = p.children[k];
    if (mesh_.isLive(c)) {
      for (VertexId v : mesh_.vertices(c)) points_.add(mesh_.position(v), v);
    } else if (const std::uint32_t q = region_.parentIndexOf(c); q != kNone) {
      add(q, local, edge);  // the child's own face/edge `local` lies on the parent's
    }
  };
  if (edge)
    for (int k : kGridTouching.edge[local]) visit(k);
  else
    for (int k : kGridTouching.face[local]) visit(k);
}

}  // namespace hexforge::operators::conform
