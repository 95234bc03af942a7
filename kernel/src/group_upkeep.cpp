#include "group_upkeep.hpp"

#include <algorithm>
#include <unordered_map>

#include <Eigen/Dense>

#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::kernel {

namespace {

struct FacePatch {
  std::array<Vec3, 4> c;
  Vec3 lo, hi;
  double tolerance = 0;
};

FacePatch patchOf(const Mesh& mesh, FaceRef f) {
  FacePatch p;
  const auto v = mesh.faceVertices(f);
  for (int k = 0; k < 4; ++k) p.c[k] = mesh.position(v[k]);
  p.lo = p.hi = p.c[0];
  for (const Vec3& x : p.c) p.lo = p.lo.cwiseMin(x), p.hi = p.hi.cwiseMax(x);
  // Refinement places points on a face by its bilinear map, exactly up to rounding; the
  // tolerance is far above rounding and far below any element size.
  p.tolerance = 1e-7 * std::max((p.c[2] - p.c[0]).norm(), (p.c[3] - p.c[1]).norm());
  p.lo.array() -= p.tolerance;
  p.hi.array() += p.tolerance;
  return p;
}

// Whether x lies on the bilinear patch (parameters in [0,1]², distance within tolerance):
// Gauss–Newton on the patch's parameters.
bool onPatch(const FacePatch& p, const Vec3& x) {
  if ((x.array() < p.lo.array()).any() || (x.array() > p.hi.array()).any()) return false;
  double u = 0.5, v = 0.5;
  Vec3 r = Vec3::Zero();
  for (int it = 0; it < 12; ++it) {
    const Vec3 at = (1 - u) * (1 - v) * p.c[0] + u * (1 - v) * p.c[1] + u * v * p.c[2] + (1 - u) * v * p.c[3];
    r = x - at;
    const Vec3 du = (1 - v) * (p.c[1] - p.c[0]) + v * (p.c[2] - p.c[3]);
    const Vec3 dv = (1 - u) * (p.c[3] - p.c[0]) + u * (p.c[2] - p.c[1]);
    Eigen::Matrix2d a;
    a << du.dot(du), du.dot(dv), du.dot(dv), dv.dot(dv);
    const Eigen::Vector2d step = a.ldlt().solve(Eigen::Vector2d(du.dot(r), dv.dot(r)));
    if (!step.allFinite()) return false;
    u += step.x(), v += step.y();
    if (step.norm() < 1e-14) break;
  }
  const Vec3 at = (1 - u) * (1 - v) * p.c[0] + u * (1 - v) * p.c[1] + u * v * p.c[2] + (1 - u) * v * p.c[3];
  constexpr double kSlack = 1e-9;
  return u > -kSlack && u < 1 + kSlack && v > -kSlack && v < 1 + kSlack && (x - at).norm() <= p.tolerance;
}

bool faceOnPatch(const Mesh& mesh, FaceRef f, const FacePatch& p) {
  const auto v = mesh.faceVertices(f);
  Vec3 centre = Vec3::Zero();
  for (VertexId x : v) {
    if (!onPatch(p, mesh.position(x))) return false;
    centre += mesh.position(x);
  }
  return onPatch(p, centre / 4);
}

class Upkeep {
 public:
  Upkeep(Transaction& tx, const Mesh& mesh, const DocumentState& state, const Delta& d)
      : tx_(tx), mesh_(mesh), state_(state), d_(d) {
    for (const Group& g : state.groups()) (g.kind == GroupKind::Hexes ? hexSets_ : g.kind == GroupKind::Faces ? faceSets_ : nodeSets_).push_back(g.id);
  }

  void run() {
    if (!hexSets_.empty()) inheritHexGroups();
    if (!faceSets_.empty()) {
      replaceFacesOfKilledHexes();
      moveCoveredFaces();
    }
  }

 private:
  void inheritHexGroups() {
    // In node order: a later node's inputs may be an earlier node's outputs.
    for (const DagOperation& op : d_.operations) {
      if (op.inputs.empty() || op.outputs.empty()) continue;
      for (SetId s : hexSets_)
        if (std::any_of(op.inputs.begin(), op.inputs.end(), [&](HexId h) { return state_.contains(s, h); }))
          for (HexId out : op.outputs) tx_.addToSet(s, out);
    }
  }

  // Live hexes this transaction made from `h`, through its DAG nodes (and the hexes it
  // made and removed again on the way).
  std::vector<HexId> liveDescendants(HexId h) {
    if (children_.empty())
      for (const DagOperation& op : d_.operations)
        for (HexId in : op.inputs) {
          auto& c = children_[in];
          c.insert(c.end(), op.outputs.begin(), op.outputs.end());
        }
    std::vector<HexId> out, stack{h};
    while (!stack.empty()) {
      const HexId x = stack.back();
      stack.pop_back();
      const auto it = children_.find(x);
      if (it == children_.end()) continue;
      for (HexId c : it->second) {
        if (mesh_.isLive(c)) out.push_back(c);
        stack.push_back(c);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  void replaceFacesOfKilledHexes() {
    for (HexId h : d_.killedHexes)
      for (int lf = 0; lf < hex::kFaces; ++lf) {
        const std::uint32_t face = packFace(h, lf);
        std::vector<SetId> sets;
        for (SetId s : faceSets_)
          if (state_.contains(s, face)) sets.push_back(s);
        if (sets.empty()) continue;
        const FacePatch patch = patchOf(mesh_, {h, std::uint8_t(lf)});
        for (HexId c : liveDescendants(h))
          for (int cf = 0; cf < hex::kFaces; ++cf) {
            const FaceRef sub{c, std::uint8_t(cf)};
            if (mesh_.isBoundaryFace(sub) && faceOnPatch(mesh_, sub, patch))
              for (SetId s : sets) tx_.addToSet(s, packFace(sub.hex, sub.face));
          }
      }
  }

  void moveCoveredFaces() {
    for (std::size_t i = 0; i < d_.bornHexes.size(); ++i) {
      const HexId born = HexId(d_.firstHex + i);
      if (!mesh_.isLive(born)) continue;
      for (int f = 0; f < hex::kFaces; ++f) {
        const FaceRef covered = mesh_.neighbor({born, std::uint8_t(f)});
        if (!covered.valid() || covered.hex >= d_.firstHex) continue;
        const std::uint32_t face = packFace(covered.hex, covered.face);
        for (SetId s : faceSets_) {
          if (!state_.contains(s, face)) continue;
          tx_.removeFromSet(s, face);
          if (!tx_.carriesCoveredFaceGroups()) continue;
          if (const FaceRef cap = outerFace({born, std::uint8_t(f)}); cap.valid()) tx_.addToSet(s, packFace(cap.hex, cap.face));
        }
      }
    }
  }

  // The boundary face a stack of new hexes shows opposite `base` (through an extrusion of
  // several layers); invalid when the stack ends inside the mesh.
  FaceRef outerFace(FaceRef base) const {
    FaceRef at{base.hex, std::uint8_t(hex::kOppositeFace[base.face])};
    for (int layer = 0; layer < 1024; ++layer) {
      const FaceRef next = mesh_.neighbor(at);
      if (!next.valid()) return at;
      if (next.hex < d_.firstHex) return {};
      at = {next.hex, std::uint8_t(hex::kOppositeFace[next.face])};
    }
    return {};
  }

  Transaction& tx_;
  const Mesh& mesh_;
  const DocumentState& state_;
  const Delta& d_;
  std::vector<SetId> hexSets_, faceSets_, nodeSets_;
  std::unordered_map<HexId, std::vector<HexId>> children_;
};

}  // namespace

void keepGroupsUpToDate(Transaction& tx, const Mesh& mesh, const DocumentState& state, const Delta& delta) {
  Upkeep(tx, mesh, state, delta).run();
}

}  // namespace hexforge::kernel
