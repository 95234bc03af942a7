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
#include "conform/transition_plan.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"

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

  conform::DescendantPoints points(mesh, region);
  HexList affected = region.initialSharers();

  std::map<HexId, HexPlan> plans;
  std::size_t refined = 0;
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
      HexPlan plan = conform::planHex(mesh, region, h);
      if (plan.action == Action::Refuse) throw KernelError(plan.reason);
      if (plan.action == Action::None) {
        plans.erase(h);
        continue;
      }
      // Only a hex refined for being next to a deeper region needs points that are not
      // in the star of its corners; templates and other refinements find theirs there.
      if (plan.action == Action::Refine && plan.urgency == conform::kUrgencyDeeper) points.addRelations(h);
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

  conform::checkNothingHangs(mesh, region, born);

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
