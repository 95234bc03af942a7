#include "conform/refined_region.hpp"

#include <algorithm>

#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::operators::conform {

using kernel::HexId;
using kernel::kNone;
using kernel::VertexId;
namespace hex = kernel::hex;

namespace {
const std::string kRefine3 = "core.refine3";
const std::string kFaceRefine = "core.face-refine";
}  // namespace

std::size_t RefinedRegion::FaceHash::operator()(const FaceKey& k) const {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (VertexId v : k) h = (h ^ v) * 0x100000001b3ull;
  return std::size_t(h);
}

RefinedRegion::FaceKey RefinedRegion::faceKey(const kernel::HexVertices& hv, int f) {
  FaceKey k;
  for (int i = 0; i < 4; ++i) k[i] = hv[hex::kFaceCorners[f][i]];
  std::sort(k.begin(), k.end());
  return k;
}

RefinedRegion::EdgeKey RefinedRegion::edgeKey(VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

RefinedRegion::RefinedRegion(const kernel::Mesh& mesh, const kernel::Dag& dag, const std::string& passKind)
    : mesh_(mesh), dag_(dag) {
  // Newest first; oldest first once collected, so parent indices follow history.
  std::vector<kernel::OperationId> ops;
  for (kernel::OperationId op = kernel::OperationId(dag.operationCount()); op-- > 0;) {
    const kernel::DagOperation& o = dag.operation(op);
    if (o.kind == passKind || o.kind == "root") break;
    if ((o.kind == kRefine3 || o.kind == kFaceRefine) && o.inputs.size() == 1) ops.push_back(op);
  }
  std::reverse(ops.begin(), ops.end());
  for (kernel::OperationId op : ops) {
    const kernel::DagOperation& o = dag.operation(op);
    RefinedParent p{o.inputs[0], o.kind == kRefine3 ? ParentKind::Grid3 : ParentKind::FaceSplit, -1, o.outputs};
    if (p.kind == ParentKind::Grid3 && p.children.size() != 27) continue;
    if (p.kind == ParentKind::FaceSplit) {
      if (p.children.size() != 6) continue;
      // The template's second child keeps the far face whole: the split face is opposite.
      const auto& far = mesh.vertices(p.children[1]);
      const auto& hv = mesh.vertices(p.hex);
      for (int f = 0; f < hex::kFaces; ++f) {
        int hits = 0;
        for (int c : hex::kFaceCorners[f]) hits += std::find(far.begin(), far.end(), hv[c]) != far.end();
        if (hits == 4) p.splitFace = hex::kOppositeFace[f];
      }
      if (p.splitFace < 0) continue;
    }
    parents_.push_back(std::move(p));
    index(std::uint32_t(parents_.size() - 1));
  }
}

void RefinedRegion::addPassRefinement(HexId parent, std::vector<HexId> children) {
  refinedByPass_.insert(parent);
  parents_.push_back({parent, ParentKind::Grid3, -1, std::move(children)});
  index(std::uint32_t(parents_.size() - 1));
}

void RefinedRegion::index(std::uint32_t p) {
  const RefinedParent& parent = parents_[p];
  for (HexId c : parent.children) parentOfChild_[c] = p;
  const auto& hv = mesh_.vertices(parent.hex);
  if (parent.kind == ParentKind::FaceSplit) {
    faces_[faceKey(hv, parent.splitFace)] = {p, parent.splitFace};
    return;
  }
  for (int f = 0; f < hex::kFaces; ++f) faces_[faceKey(hv, f)] = {p, f};
  for (int e = 0; e < hex::kEdges; ++e)
    edges_.emplace(edgeKey(hv[hex::kEdgeCorners[e][0]], hv[hex::kEdgeCorners[e][1]]), Relation{p, e});
}

std::uint32_t RefinedRegion::parentOfChild(HexId h) const {
  const auto it = parentOfChild_.find(h);
  return it == parentOfChild_.end() ? kNone : it->second;
}

bool RefinedRegion::wasRefined(HexId h) const {
  if (refinedByPass_.count(h)) return true;
  if (h >= dag_.elementCount()) return false;  // born in this pass
  for (kernel::OperationId op : dag_.consumersOf(h)) {
    const std::string& kind = dag_.operation(op).kind;
    if (kind == kRefine3 || kind == kFaceRefine || kind == "core.subdivide2") return true;
  }
  return false;
}

const Relation* RefinedRegion::faceRelation(HexId h, int f) const {
  const auto it = faces_.find(faceKey(mesh_.vertices(h), f));
  if (it == faces_.end() || parents_[it->second.parent].hex == h) return nullptr;
  return &it->second;
}

void RefinedRegion::edgeRelations(HexId h, int e, std::vector<Relation>& out) const {
  const auto& hv = mesh_.vertices(h);
  const auto range = edges_.equal_range(edgeKey(hv[hex::kEdgeCorners[e][0]], hv[hex::kEdgeCorners[e][1]]));
  for (auto it = range.first; it != range.second; ++it)
    if (parents_[it->second.parent].hex != h) out.push_back(it->second);
}

}  // namespace hexforge::operators::conform
