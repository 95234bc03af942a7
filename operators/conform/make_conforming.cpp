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
#include "conform/conformity_check.hpp"
#include "conform/descendant_points.hpp"
#include "conform/interface_geometry.hpp"
#include "conform/transition_plan.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"

namespace hexforge::operators {

using namespace kernel;
using conform::Action;
using conform::HexPlan;
using conform::RefinedRegion;
using kernel::Dag;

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

}  // namespace

const OperatorDeclaration& MakeConforming::declaration() const {
  static const OperatorDeclaration d{
      .id = kKind,
      .label = "Make conforming",
      .description =
          "Removes every hanging vertex left by Refine 3×3×3 and Face refine since the last Make conforming: hexes "
          "next to one refined edge or one refined face get a transition template (5 or 13 hexes), a hex facing a "
          "face-refined hex is face-refined too, and hexes no template fits (two refined faces, a concave corner, "
          "more than one level of difference) are refined 3×3×3 and their neighbours decided again. One step in the "
          "history.",
      .accepts = kSelectNothing,
      .selectionRequired = false,
      .shortcut = "Q",
  };
  return d;
}

namespace {

// One way of seeing what each hex has to answer for: the DAG's refined parents, or the
// geometry of the interfaces (interface_geometry.hpp) when the DAG explains nothing.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual HexList initial() = 0;
  virtual HexPlan plan(HexId h) = 0;
  // Before the round's refinements (the DAG's region indexes what their children face).
  virtual void willRefine(const std::vector<RefineJob>&) {}
  // Hexes to decide again once `parent` was replaced by `children`.
  virtual void refined(HexId parent, const std::vector<HexId>& children, HexList& affected) = 0;
  // Existing vertices new points must reuse that the lattice cannot find by itself.
  virtual const PointIndex* points() const { return nullptr; }
  // The last look before success: nothing hangs on what the pass made, nothing is left.
  virtual void checkDone(const std::vector<HexId>& born) = 0;
};

class DagPlanner final : public Planner {
 public:
  DagPlanner(const Mesh& mesh, const Dag& dag) : mesh_(mesh), region_(mesh, dag, kKind), points_(mesh, region_) {}
  bool empty() const { return region_.parents().empty(); }
  const std::string& unexplained() const { return region_.unexplained(); }
  HexList initial() override { return region_.initialSharers(); }
  HexPlan plan(HexId h) override {
    HexPlan p = conform::planHex(mesh_, region_, h);
    // Only a hex refined for being next to a deeper region needs points that are not
    // in the star of its corners; templates and other refinements find theirs there.
    if (p.action == Action::Refine && p.urgency == conform::kUrgencyDeeper) points_.addRelations(h);
    return p;
  }
  void willRefine(const std::vector<RefineJob>& jobs) override {
    for (const RefineJob& j : jobs) region_.indexChildrenFacing(j.hex);
  }
  void refined(HexId r, const std::vector<HexId>& children, HexList& affected) override {
    // A refined child changes what its parent's other neighbours see (one level more).
    if (const std::uint32_t p = region_.parentOfChild(r); p != kNone) region_.sharersOf(region_.parents()[p].hex, affected);
    region_.addPassRefinement(r, children);
    region_.sharersOf(r, affected);
    affected.insert(affected.end(), children.begin(), children.end());
  }
  const PointIndex* points() const override { return &points_.index(); }
  void checkDone(const std::vector<HexId>& born) override { conform::checkNothingHangs(mesh_, region_, born); }

 private:
  const Mesh& mesh_;
  RefinedRegion region_;
  conform::DescendantPoints points_;
};

class GeometryPlanner final : public Planner {
 public:
  explicit GeometryPlanner(const Mesh& mesh) : mesh_(mesh) {}
  HexList initial() override { return conform::hexesAroundHangingVertices(mesh_); }
  HexPlan plan(HexId h) override { return conform::planHexByGeometry(mesh_, h); }
  void refined(HexId r, const std::vector<HexId>& children, HexList& affected) override {
    conform::hexesSeeingARefinement(mesh_, r, children, affected);
    touched_.insert(touched_.end(), children.begin(), children.end());
  }
  void checkDone(const std::vector<HexId>& born) override {
    conform::checkNoOpenFaceHangs(mesh_, born);
    // Every hex around what the pass made, and around where vertices hung, has nothing
    // left to do.
    HexList around;
    for (HexId c : born)
      if (mesh_.isLive(c)) conform::hexesSeeingARefinement(mesh_, c, {}, around);
    for (HexId h : sortedUnique(std::move(around)))
      if (mesh_.isLive(h) && conform::planHexByGeometry(mesh_, h).action != Action::None)
        throw std::logic_error("make-conforming: hex " + std::to_string(h) + " still next to a refinement after the pass");
    conform::refuseAnyHangingVertex(mesh_);
  }

 private:
  const Mesh& mesh_;
  HexList touched_;
};

struct PassCounts {
  std::size_t refined = 0, edge = 0, face = 0, faceRefine = 0;
  double minQuality = 1;
  bool templates = false;
};

// The rounds (decide, refine the most urgent, decide their surroundings again), then every
// template at once. Throws KernelError when a hex is refused; returns false when there
// was nothing to do (the transaction untouched).
bool conformWith(Planner& planner, const OperatorInput& input, Transaction& tx, PassCounts& counts) {
  const Mesh& mesh = tx.mesh();
  HexList affected = planner.initial();
  std::map<HexId, HexPlan> plans;
  std::vector<HexId> born;  // every hex this pass created
  for (int round = 0;; ++round) {
    input.progress.checkpoint();
    input.progress.report(std::min(0.9, 0.1 * round), "deciding transitions");
    affected = sortedUnique(std::move(affected));
    for (HexId h : affected) {
      if (!mesh.isLive(h)) {
        plans.erase(h);
        continue;
      }
      HexPlan plan = planner.plan(h);
      if (plan.action == Action::Refuse) throw KernelError(plan.reason);
      if (plan.action == Action::None) {
        plans.erase(h);
        continue;
      }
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
                        " rounds (" + std::to_string(counts.refined) + " hexes refined); the mesh is unchanged");
    planner.willRefine(jobs);
    const auto children = refineHexes(tx, input.progress, kRefine3Template, jobs, kKind, planner.points());
    for (const auto& c : children) born.insert(born.end(), c.begin(), c.end());
    counts.refined += jobs.size();
    affected.clear();
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      plans.erase(jobs[i].hex);
      planner.refined(jobs[i].hex, children[i], affected);
    }
  }

  std::vector<RefineJob> templates;
  for (const auto& [h, plan] : plans) {
    switch (plan.action) {
      case Action::EdgeTransition: {
        const auto& e = hex::kEdgeCorners[plan.local];
        templates.push_back({h, &rotationTakingEdge(e[0], e[1]), &kEdgeTransitionTemplate});
        ++counts.edge;
        break;
      }
      case Action::FaceTransition:
        templates.push_back({h, &rotationTakingFace(kFaceTransitionFace, plan.local), &kFaceTransitionTemplate});
        ++counts.face;
        break;
      case Action::FaceRefine:
        templates.push_back({h, &rotationTakingFace(kFaceRefineFace, plan.local), &kFaceRefineTemplate});
        ++counts.faceRefine;
        break;
      default:
        throw std::logic_error("make-conforming: hex " + std::to_string(h) + " left undecided");
    }
  }
  if (templates.empty() && counts.refined == 0) return false;

  const auto children = refineHexes(tx, input.progress, kFaceTransitionTemplate, templates, kKind, planner.points());
  for (const auto& c : children) born.insert(born.end(), c.begin(), c.end());
  for (std::size_t i = 0; i < templates.size(); ++i)
    for (HexId c : children[i]) {
      const double q = scaledJacobian(mesh, c);
      if (!(q > 0))
        throw KernelError("core.make-conforming: the transition for hex " + std::to_string(templates[i].hex) +
                          " would invert a hex (scaled Jacobian " + std::to_string(q) +
                          "): the hex is too far from convex; smooth or reshape it first. The mesh is unchanged");
      counts.minQuality = std::min(counts.minQuality, q);
    }
  counts.templates = !templates.empty();
  planner.checkDone(born);
  return true;
}

}  // namespace

OperatorResult MakeConforming::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  PassCounts counts;
  bool done = false;
  {
    // The DAG's refinements since the last pass, when they explain every hanging vertex:
    // cost follows the refined region.
    DagPlanner dag(mesh, input.dag);
    if (dag.unexplained().empty() && !dag.empty()) done = conformWith(dag, input, tx, counts);
  }
  if (!done) {
    // Otherwise (an import, a subdivision of a non-conforming mesh, an extrusion beside
    // finer hexes, another plugin), or when the DAG finds nothing to do, the geometry:
    // every hanging vertex of the mesh, found by one scan of its boundary.
    GeometryPlanner geometry(mesh);
    done = conformWith(geometry, input, tx, counts);
    if (!done) conform::refuseAnyHangingVertex(mesh);  // vertices no plan answers: say so
  }
  if (!done)
    throw KernelError("core.make-conforming: nothing to do — no vertex hangs anywhere in the mesh; it is unchanged");

  std::string label = "Make conforming: " + count(counts.edge, "edge", "edge") + ", " + count(counts.face, "face", "face") +
                      (counts.faceRefine ? ", " + count(counts.faceRefine, "face-refine", "face-refine") : std::string()) +
                      " transitions";
  if (counts.refined) label += ", " + count(counts.refined, "hex", "hexes") + " refined 3×3×3";
  if (counts.templates) {
    char q[32];
    std::snprintf(q, sizeof q, "%.3f", counts.minQuality);
    label += " (min scaled Jacobian " + std::string(q) + ")";
  }
  return {label};
}

}  // namespace hexforge::operators
