// Make conforming (HexBox §3.1.1): decide every hex around the refined region
// (transition_plan.hpp), 3×3×3-refine those no template fits, decide their neighbours
// again, and repeat until only template cases remain; then install all templates at once,
// so the T points of faces shared by two templates are created once. A hex is only
// refined when a neighbour is finer than it, so the rounds end; a bound guards them anyway.

#include <algorithm>
#include <map>

#include "common/hex_rotations.hpp"
#include "common/labels.hpp"
#include "common/refine_hexes.hpp"
#include "conform/conform_operators.hpp"
#include "conform/grid_touching.hpp"
#include "conform/transition_plan.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/kernel/statistics.hpp"

namespace hexforge::operators {

using namespace kernel;
using conform::Action;
using conform::HexPlan;
using conform::RefinedRegion;

namespace {

const std::string kKind = "core.make-conforming";
constexpr int kMaxRounds = 256;

const HexRotation& rotationTakingEdge(int a, int b) {
  const auto [ra, rb] = kEdgeTransitionCorners;
  for (const HexRotation& r : kHexRotations)
    if ((r.corner[ra] == a && r.corner[rb] == b) || (r.corner[ra] == b && r.corner[rb] == a)) return r;
  throw std::logic_error("make-conforming: no rotation takes the reference edge to " + std::to_string(a) + "-" +
                         std::to_string(b));
}

// Hexes to decide (again), collected with repeats and made ascending and distinct once.
using HexList = std::vector<HexId>;

void makeDistinct(HexList& hexes) {
  std::sort(hexes.begin(), hexes.end());
  hexes.erase(std::unique(hexes.begin(), hexes.end()), hexes.end());
}

// The vertices of every live descendant of parent p lying on its local face or edge
// `local` (recursing through children refined again), so refining a hex across from it
// reuses points several levels deep. Each (parent, face|edge) once.
class DescendantPoints {
 public:
  DescendantPoints(const Mesh& mesh, const RefinedRegion& region) : mesh_(mesh), region_(region) {}
  const PointIndex& index() const { return points_; }

  void addRelations(HexId h) {
    for (int f = 0; f < hex::kFaces; ++f)
      if (const conform::Relation* r = region_.faceRelation(h, f)) add(r->parent, r->local, false);
    for (int e = 0; e < hex::kEdges; ++e) {
      relations_.clear();
      region_.edgeRelations(h, e, relations_);
      for (const conform::Relation& r : relations_) add(r.parent, r.local, true);
    }
  }

 private:
  void add(std::uint32_t parent, int local, bool edge) {
    const conform::RefinedParent& p = region_.parents()[parent];
    if (p.kind != conform::ParentKind::Grid3) return;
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
    if (edge) for (int k : conform::kGridTouching.edge[local]) visit(k);
    else for (int k : conform::kGridTouching.face[local]) visit(k);
  }

  struct KeyHash {
    std::size_t operator()(std::uint64_t k) const { return std::size_t((k * 0x9E3779B97F4A7C15ull) >> 11); }
  };
  const Mesh& mesh_;
  const RefinedRegion& region_;
  PointIndex points_;
  FlatHashMap<std::uint64_t, bool, KeyHash> done_{~0ull};
  std::vector<conform::Relation> relations_;
};

}  // namespace

const OperatorDeclaration& MakeConforming::declaration() const {
  static const OperatorDeclaration d{
      kKind,
      "Make conforming",
      "Removes every hanging vertex left by Refine 3×3×3 and Face refine since the last Make conforming: hexes next "
      "to one refined edge or one refined face get a transition template (5 or 13 hexes), a hex facing a face-refined "
      "hex is face-refined too, and hexes no template fits (two refined faces, a concave corner, more than one level "
      "of difference) are refined 3×3×3 and their neighbours decided again. One step in the history.",
      {},
      kSelectNothing,
      false};
  return d;
}

OperatorResult MakeConforming::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  RefinedRegion region(mesh, input.dag, kKind);
  const auto nothingToDo = [] {
    return KernelError(
        "core.make-conforming: nothing to do — no vertex hangs next to the refinements since the last Make "
        "conforming; the mesh is unchanged");
  };
  if (region.parents().empty()) throw nothingToDo();

  DescendantPoints points(mesh, region);
  HexList affected = region.initialSharers();

  std::map<HexId, HexPlan> plans;
  std::size_t refined = 0;
  std::vector<HexId> born;  // every hex this pass created
  for (int round = 0;; ++round) {
    input.progress.checkpoint();
    input.progress.report(std::min(0.9, 0.1 * round), "deciding transitions");
    makeDistinct(affected);
    for (HexId h : affected) {
      if (!mesh.isLive(h)) {
        plans.erase(h);
        continue;
      }
      HexPlan plan = conform::planHex(mesh, region, h);
      if (plan.action == Action::Refuse) throw KernelError(plan.reason);
      if (plan.action == Action::None) {
        plans.erase(h);
        continue;
      }
      points.addRelations(h);
      plans[h] = std::move(plan);
    }
    int urgency = -1;
    for (const auto& [h, plan] : plans)
      if (plan.action == Action::Refine) urgency = std::max(urgency, plan.urgency);
    std::vector<RefineJob> jobs;
    for (const auto& [h, plan] : plans)
      if (plan.action == Action::Refine && plan.urgency == urgency) jobs.push_back({h, &kHexRotations[0]});
    if (jobs.empty()) break;
    if (round == kMaxRounds)
      throw KernelError("core.make-conforming: the refinement did not settle after " + std::to_string(kMaxRounds) +
                        " rounds (" + std::to_string(refined) + " hexes refined); the mesh is unchanged");
    for (const RefineJob& j : jobs) region.indexChildrenFacing(j.hex);
    const auto children = refineHexes(tx, input.progress, kRefine3Template, jobs, kKind, &points.index());
    for (const auto& c : children) born.insert(born.end(), c.begin(), c.end());
    refined += jobs.size();
    affected.clear();
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const HexId r = jobs[i].hex;
      plans.erase(r);
      // A refined child changes what its parent's other neighbours see (one level more).
      if (const std::uint32_t p = region.parentOfChild(r); p != kNone)
        region.sharersOf(region.parents()[p].hex, affected);
      region.addPassRefinement(r, children[i]);
      region.sharersOf(r, affected);
      for (HexId c : children[i]) affected.push_back(c);
    }
  }

  std::vector<RefineJob> templates;
  std::size_t edgeCount = 0, faceCount = 0, faceRefineCount = 0;
  for (const auto& [h, plan] : plans) {
    switch (plan.action) {
      case Action::EdgeTransition: {
        const auto& e = hex::kEdgeCorners[plan.local];
        templates.push_back({h, &rotationTakingEdge(e[0], e[1]), &kEdgeTransitionTemplate});
        ++edgeCount;
        break;
      }
      case Action::FaceTransition:
        templates.push_back({h, &rotationTakingFace(kFaceTransitionFace, plan.local), &kFaceTransitionTemplate});
        ++faceCount;
        break;
      case Action::FaceRefine:
        templates.push_back({h, &rotationTakingFace(kFaceRefineFace, plan.local), &kFaceRefineTemplate});
        ++faceRefineCount;
        break;
      default:
        throw std::logic_error("make-conforming: hex " + std::to_string(h) + " left undecided");
    }
  }
  if (templates.empty() && refined == 0) throw nothingToDo();

  const auto children = refineHexes(tx, input.progress, kFaceTransitionTemplate, templates, kKind, &points.index());
  for (const auto& c : children) born.insert(born.end(), c.begin(), c.end());
  double minQuality = 1;
  for (std::size_t i = 0; i < templates.size(); ++i)
    for (HexId c : children[i]) {
      const double q = scaledJacobian(mesh, c);
      if (!(q > 0))
        throw KernelError("core.make-conforming: the transition for hex " + std::to_string(templates[i].hex) +
                          " would invert a hex (scaled Jacobian " + std::to_string(q) +
                          "): the hex is too far from convex; smooth or reshape it first. The mesh is unchanged");
      minQuality = std::min(minQuality, q);
    }

  // Nothing may be left hanging while the pass reports success: no vertex on an open face
  // of a hex this pass made (the faces toward the refined region are all paired when the
  // plan was right; open ones are boundary — or a configuration no template conforms, such
  // as a refinement across an earlier face refinement)...
  // Also the open faces of the hexes around them: a new point of such a face hangs on them.
  struct FaceHash {
    std::size_t operator()(std::uint32_t k) const { return std::size_t(k * 0x9E3779B97F4A7C15ull >> 13); }
  };
  FlatHashMap<std::uint32_t, bool, FaceHash> checked{kNone};
  const auto check = [&](FaceRef face) {
    const std::uint32_t packed = kernel::packFace(face.hex, face.face);
    if (checked.find(packed)) return;
    checked.insert(packed, true);
    const auto hanging = verticesHangingOn(mesh, face);
    if (!hanging.empty())
      throw KernelError("core.make-conforming: the transitions would leave vertex " + std::to_string(hanging[0]) +
                        " hanging on face " + faceName(face) +
                        " (a refinement meets a face-refined or otherwise irregular interface there); no template "
                        "conforms it — undo the face refinement or the refinement next to it. The mesh is unchanged");
  };
  for (HexId c : born) {
    if (!mesh.isLive(c)) continue;
    for (int f = 0; f < hex::kFaces; ++f) {
      const FaceRef face{c, std::uint8_t(f)};
      if (mesh.neighbor(face).valid()) continue;
      check(face);
      for (VertexId u : mesh.faceVertices(face))
        mesh.forEachCorner(u, [&](HexId g, int corner) {
          for (int gf : hex::kCornerFaces[corner])
            if (!mesh.neighbor({g, std::uint8_t(gf)}).valid()) check({g, std::uint8_t(gf)});
        });
    }
  }
  // ...and no hex around the refined region with anything left to do.
  HexList around;
  for (const auto& p : region.parents()) region.sharersOf(p.hex, around);
  makeDistinct(around);
  for (HexId h : around)
    if (conform::planHex(mesh, region, h).action != Action::None)
      throw std::logic_error("make-conforming: hex " + std::to_string(h) + " still next to a refinement after the pass");

  std::string label = "Make conforming: " + count(edgeCount, "edge", "edge") + ", " + count(faceCount, "face", "face") +
                      (faceRefineCount ? ", " + count(faceRefineCount, "face-refine", "face-refine") : std::string()) +
                      " transitions";
  if (refined) label += ", " + count(refined, "hex", "hexes") + " refined 3×3×3";
  if (!templates.empty()) {
    char q[32];
    std::snprintf(q, sizeof q, "%.3f", minQuality);
    label += " (min scaled Jacobian " + std::string(q) + ")";
  }
  return {label};
}

}  // namespace hexforge::operators
