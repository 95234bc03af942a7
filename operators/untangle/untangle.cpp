#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/labels.hpp"
#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/spatial/triangle_bvh.hpp"
#include "targets/target_operators.hpp"
#include "untangle/untangle_operators.hpp"
#include "untangle/untangle_region.hpp"
#include "untangle/untangle_solver.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.untangle";
constexpr std::size_t kNamed = 10;  // hexes a refusal names; the rest are counted

// "12, 14, 30 and 5 more".
std::string hexList(const std::vector<HexId>& hexes) {
  std::string out;
  for (std::size_t i = 0; i < hexes.size() && i < kNamed; ++i) out += (i ? ", " : "") + std::to_string(hexes[i]);
  if (hexes.size() > kNamed) out += " and " + std::to_string(hexes.size() - kNamed) + " more";
  return out;
}

// "inverted" for floor 0, else "at or below sj-floor 0.2".
std::string what(double floor) { return floor > 0 ? "at or below sj-floor " + number(floor) : "inverted"; }

bool valid(double sj, double floor) { return sj > floor && sj > 0; }

// A sample of h at or below the floor that no free vertex takes part in: a corner whose
// frame (the corner, its three edge neighbours) is all fixed, or the centre when all eight
// are. Its normalised determinant is computed as the kernel's scaled Jacobian does.
bool fixedSampleFails(const Mesh& mesh, HexId h, const std::vector<std::uint8_t>& isFree, double floor) {
  const auto& ids = mesh.vertices(h);
  const auto fails = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    if (la == 0 || lb == 0 || lc == 0) return true;
    const double sj = a.dot(b.cross(c)) / (la * lb * lc);
    return !valid(sj, floor);
  };
  const auto p = mesh.cornerPositions(h);
  bool allFixed = true;
  for (int corner = 0; corner < 8; ++corner) {
    const auto& n = hex::kCornerFrame[corner];
    const bool fixed = !isFree[ids[corner]] && !isFree[ids[n[0]]] && !isFree[ids[n[1]]] && !isFree[ids[n[2]]];
    allFixed = allFixed && !isFree[ids[corner]];
    if (fixed && fails(p[n[0]] - p[corner], p[n[1]] - p[corner], p[n[2]] - p[corner])) return true;
  }
  return allFixed && !valid(scaledJacobian(p), floor);
}

// The solver's problem: the hexes around the vertices that may move, `active` (ascending;
// no other hex can change), their vertices numbered locally in ascending id order. Only
// `active` moves: a free vertex farther away stays, or a hex outside the problem could fold.
untangle::UntangleProblem problemFor(const Mesh& mesh, const std::vector<HexId>& hexes,
                                     const std::vector<VertexId>& active) {
  untangle::UntangleProblem problem;
  for (HexId h : hexes) problem.ids.insert(problem.ids.end(), mesh.vertices(h).begin(), mesh.vertices(h).end());
  std::sort(problem.ids.begin(), problem.ids.end());
  problem.ids.erase(std::unique(problem.ids.begin(), problem.ids.end()), problem.ids.end());
  for (VertexId v : problem.ids) {
    problem.positions.push_back(mesh.position(v));
    problem.free.push_back(std::binary_search(active.begin(), active.end(), v));
  }
  auto local = [&](VertexId v) {
    return std::uint32_t(std::lower_bound(problem.ids.begin(), problem.ids.end(), v) - problem.ids.begin());
  };
  problem.hexes.reserve(hexes.size());
  for (HexId h : hexes) {
    std::array<std::uint32_t, 8> hex;
    for (int c = 0; c < 8; ++c) hex[c] = local(mesh.vertices(h)[c]);
    problem.hexes.push_back(hex);
  }
  return problem;
}

// The boundary constraints of an attempt (untangle_solver.hpp, UntangleConstraints): with
// boundary=target every free vertex on the mesh's boundary is put on its closest point of
// the target after each trial step (TriangleBvh::closestPoint: the closest triangle, the
// smallest index among equally close ones — the same bits on any machine). Otherwise none.
untangle::UntangleConstraints constraintsFor(const untangle::UntangleProblem& problem,
                                             const std::vector<std::uint8_t>& onBoundary,
                                             const spatial::TriangleBvh* target) {
  untangle::UntangleConstraints out;
  if (!target) return out;
  for (std::uint32_t i = 0; i < problem.ids.size(); ++i)
    if (problem.free[i] && onBoundary[problem.ids[i]]) out.projected.push_back(i);
  out.project = [target](VertexId, const Vec3& proposed) {
    const spatial::ClosestTrianglePoint c = target->closestPoint(proposed);
    return c.triangle == spatial::kNoTriangle ? proposed : c.point;
  };
  return out;
}

}  // namespace

const OperatorDeclaration& Untangle::declaration() const {
  static const OperatorDeclaration d{
      .id = kId,
      .label = "Untangle",
      .description =
          "Restores positive Jacobians: moves the free vertices until every hex's scaled Jacobian is positive "
          "(above sj-floor), minimising the foldover-free energy of Garanzha et al. 2021 over each hex's corners "
          "and centre with L-BFGS for a decreasing barrier parameter, and stopping as soon as every hex is valid. "
          "Free vertices: the interior ones (boundary=free: the boundary ones too; boundary=target: those too, "
          "each kept on its closest point of the target surface), or with hexes selected those "
          "inside the selected region (not on a face it shares with an unselected hex). Vertices of "
          "non-conforming interfaces never move. It tries the free vertices within 2 rings of the hexes to mend "
          "first, then 4, 8, … rings up to all of them, so the mesh away from a tangle keeps its bits. When some hex "
          "cannot be made valid within the iterations, it refuses naming the hexes that stay inverted and changes "
          "nothing.",
      .parameters =
          {
              {.name = "boundary",
               .type = ParamType::String,
               .defaultValue = std::string("fixed"),
               .choices = {"fixed", "free", "target"},
               .help = "whether the mesh's boundary vertices stay where they are (fixed), may move too (free), or "
                       "may move on the target surface (target: each is kept on its closest target point)"},
              {.name = "target",
               .type = ParamType::String,
               .defaultValue = std::string(),
               .help = "the target's name, for boundary=target (default: the only one)"},
              {.name = "sj-floor",
               .type = ParamType::Real,
               .defaultValue = 0.0,
               .min = 0.0,
               .max = 0.9,
               .help = "every hex must end with a scaled Jacobian above this"},
              {.name = "iterations",
               .type = ParamType::Int,
               .defaultValue = std::int64_t(2000),
               .min = 1,
               .max = 1000000,
               .help = "L-BFGS iterations at most per attempt, over all its barrier stages"},
          },
      .accepts = kSelectHexes,
      .selectionRequired = false,
  };
  return d;
}

OperatorResult Untangle::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  const Parameters& p = input.parameters;
  const std::string boundary = std::get<std::string>(p.at("boundary"));
  // boundary=target frees the boundary like boundary=free, then holds it on the target.
  const bool freeBoundary = boundary != "fixed";
  std::unique_ptr<spatial::TriangleBvh> targetBvh;
  std::vector<std::uint8_t> onBoundary;
  if (boundary == "target") {
    const Target& target = namedTarget(input.state, std::get<std::string>(p.at("target")), kId);
    const std::vector<Vec3> points = target.placedPoints();
    targetBvh = std::make_unique<spatial::TriangleBvh>(points, target.surface->triangles);
    onBoundary.assign(mesh.vertexCount(), 0);
    for (const FaceRef& f : mesh.boundaryFaces())
      for (VertexId v : mesh.faceVertices(f)) onBoundary[v] = 1;
  }
  const double floor = std::get<double>(p.at("sj-floor"));
  const int iterations = int(std::get<std::int64_t>(p.at("iterations")));

  const UntangleRegion region = untangleRegion(mesh, input.selection, freeBoundary);
  std::vector<HexId> bad;
  // Each region hex's scaled Jacobian before: the least after is then only measured again
  // on the hexes the solver could change.
  std::vector<double> sjBefore(region.hexes.size());
  double before = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < region.hexes.size(); ++i) {
    const double sj = sjBefore[i] = scaledJacobian(mesh, region.hexes[i]);
    before = std::min(before, sj);
    if (!valid(sj, floor)) bad.push_back(region.hexes[i]);
  }
  const std::string where = input.selection.empty() ? "every hex" : "every selected hex";
  if (bad.empty())
    throw KernelError(std::string(kId) + ": nothing to untangle — " + where + " has a scaled Jacobian above " +
                      number(floor) + " (least " + number(before, "%.3f") + ")" +
                      (floor > 0 ? "" : "; raise sj-floor to demand more"));

  std::vector<std::uint8_t> isFree(mesh.vertexCount(), 0);
  for (VertexId v : region.free) isFree[v] = 1;
  // Hexes no solver can mend: a sample at or below the floor whose vertices are all fixed
  // (a corner and its three edge neighbours; the centre takes all eight).
  std::vector<HexId> stuck;
  for (HexId h : bad)
    if (fixedSampleFails(mesh, h, isFree, floor)) stuck.push_back(h);
  if (!stuck.empty()) {
    // Why those vertices may not move, and what would let them.
    const std::string why =
        !input.selection.empty()
            ? std::string("on the selected region's boundary") +
                  (freeBoundary ? "" : " or the mesh's, which boundary=fixed keeps") +
                  "); select a larger region" + (freeBoundary ? "" : ", or pass boundary=free or target")
        : freeBoundary ? "on non-conforming interfaces, which never move); run make-conforming first"
                       : "on the boundary, which boundary=fixed keeps); pass boundary=free or target";
    throw KernelError(std::string(kId) + ": " + count(stuck.size(), "hex is", "hexes are") + " " + what(floor) +
                      " where no vertex may move: " + hexList(stuck) +
                      " (a corner and its three edge neighbours, or all eight vertices, are " + why +
                      "; nothing was changed");
  }

  // Mend with the free vertices near the tangle first (2 rings around the hexes to mend),
  // then with twice as many rings, and so on up to every free vertex: the first success is
  // kept, so the edit follows the tangle and the mesh far from it keeps its bits.
  untangle::UntangleProblem problem;
  untangle::UntangleResult result;
  std::vector<HexId> around;
  int totalIterations = 0;
  std::size_t tried = 0;  // free vertices of the last attempt
  for (int rings = 2;; rings *= 2) {
    const std::vector<VertexId> active = freeVerticesNear(mesh, bad, isFree, rings);
    // No free vertex more than last time (the rest is cut off from the tangle): the last
    // attempt's answer stands.
    if (active.size() == tried) break;
    tried = active.size();
    around = mesh.hexesAroundVertices(active);
    problem = problemFor(mesh, around, active);
    input.progress.checkpoint();
    const untangle::UntangleConstraints constraints = constraintsFor(problem, onBoundary, targetBvh.get());
    result = untangle::untangle(problem, constraints,
                                {.floor = floor,
                                 .maxIterations = iterations,
                                 .checkpoint = [&](double fraction) {
                                   input.progress.checkpoint();
                                   input.progress.report(fraction, "untangling");
                                 }});
    totalIterations += result.iterations;
    if (result.untangled || active.size() == region.free.size()) break;
  }
  if (!result.untangled) {
    std::vector<HexId> remaining;
    for (std::uint32_t i : result.invalid) remaining.push_back(around[i]);
    throw KernelError(std::string(kId) + ": could not untangle within " +
                      count(std::size_t(iterations), "iteration", "iterations") + "; " +
                      count(remaining.size(), "hex stays", "hexes stay") + " " + what(floor) + ": " +
                      hexList(remaining) + " (least scaled Jacobian " +
                      number(result.minScaledJacobianAfter, "%.3g") + "). The fixed vertices may leave them no valid " +
                      "shape: " + (freeBoundary ? "" : "pass boundary=free or target, ") +
                      (input.selection.empty() ? "" : "select a larger region, ") +
                      (floor > 0 ? "lower sj-floor, " : "") + "or raise iterations; nothing was changed");
  }
  // Only the vertices whose coordinates changed, ascending.
  std::size_t moved = 0;
  for (std::size_t i = 0; i < problem.positions.size(); ++i)
    if (problem.free[i] && problem.positions[i] != mesh.position(problem.ids[i])) ++moved;
  tx.reserveMoves(moved);
  for (std::size_t i = 0; i < problem.positions.size(); ++i)
    if (problem.free[i] && problem.positions[i] != mesh.position(problem.ids[i]))
      tx.moveVertex(problem.ids[i], problem.positions[i]);
  double after = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < region.hexes.size(); ++i) {
    const HexId h = region.hexes[i];
    const bool changed = std::binary_search(around.begin(), around.end(), h);
    after = std::min(after, changed ? scaledJacobian(mesh, h) : sjBefore[i]);
  }
  return {"Untangle " + count(bad.size(), "hex", "hexes") + ", " + count(moved, "vertex", "vertices") + " moved in " +
          count(std::size_t(totalIterations), "iteration", "iterations") + " (min scaled Jacobian " +
          number(before, "%.3f") + " → " + number(after, "%.3f") + ")"};
}

std::optional<WorkEstimate> Untangle::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.newHexes = 0, .newVertices = 0, .liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
