#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"
#include "untangle/untangle_operators.hpp"
#include "untangle/untangle_region.hpp"
#include "untangle/untangle_solver.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.untangle";
constexpr std::size_t kNamed = 10;  // hexes a refusal names; the rest are counted

// "12, 14, 30 (and 5 more)".
std::string hexList(const std::vector<HexId>& hexes) {
  std::string out;
  for (std::size_t i = 0; i < hexes.size() && i < kNamed; ++i) out += (i ? ", " : "") + std::to_string(hexes[i]);
  if (hexes.size() > kNamed) out += " (and " + std::to_string(hexes.size() - kNamed) + " more)";
  return out;
}

// "inverted" for floor 0, else "at or below sj-floor 0.2".
std::string what(double floor) { return floor > 0 ? "at or below sj-floor " + number(floor) : "inverted"; }

bool valid(double sj, double floor) { return sj > floor && sj > 0; }

}  // namespace

const OperatorDeclaration& Untangle::declaration() const {
  static const OperatorDeclaration d{
      .id = kId,
      .label = "Untangle",
      .description =
          "Restores positive Jacobians: moves the free vertices until every hex's scaled Jacobian is positive "
          "(above sj-floor), minimising the foldover-free energy of Garanzha et al. 2021 over each hex's corners "
          "and centre with L-BFGS for a decreasing barrier parameter, and stopping as soon as every hex is valid. "
          "Free vertices: the interior ones (boundary=free: the boundary ones too), or with hexes selected those "
          "inside the selected region (not on a face it shares with an unselected hex). Vertices of "
          "non-conforming interfaces never move. When some hex cannot be made valid within the iterations, it "
          "refuses naming the hexes that stay inverted and changes nothing.",
      .parameters =
          {
              {.name = "boundary",
               .type = ParamType::String,
               .defaultValue = std::string("fixed"),
               .choices = {"fixed", "free"},
               .help = "whether the mesh's boundary vertices stay where they are (fixed) or may move too (free)"},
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
               .help = "L-BFGS iterations at most, over all barrier stages"},
          },
      .accepts = kSelectHexes,
      .selectionRequired = false,
  };
  return d;
}

OperatorResult Untangle::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  const Parameters& p = input.parameters;
  const bool freeBoundary = std::get<std::string>(p.at("boundary")) == "free";
  const double floor = std::get<double>(p.at("sj-floor"));
  const int iterations = int(std::get<std::int64_t>(p.at("iterations")));

  const UntangleRegion region = untangleRegion(mesh, input.selection, freeBoundary);
  std::vector<HexId> bad;
  double before = std::numeric_limits<double>::infinity();
  for (HexId h : region.hexes) {
    const double sj = scaledJacobian(mesh, h);
    before = std::min(before, sj);
    if (!valid(sj, floor)) bad.push_back(h);
  }
  const std::string where = input.selection.empty() ? "every hex" : "every selected hex";
  if (bad.empty())
    throw KernelError(std::string(kId) + ": nothing to untangle — " + where + " has a scaled Jacobian above " +
                      number(floor) + " (least " + number(before, "%.3f") + ")" +
                      (floor > 0 ? "" : "; raise sj-floor to demand more"));

  std::vector<std::uint8_t> isFree(mesh.vertexCount(), 0);
  for (VertexId v : region.free) isFree[v] = 1;
  std::vector<HexId> stuck;
  for (HexId h : bad) {
    const auto& ids = mesh.vertices(h);
    if (std::none_of(ids.begin(), ids.end(), [&](VertexId v) { return isFree[v] != 0; })) stuck.push_back(h);
  }
  if (!stuck.empty())
    throw KernelError(std::string(kId) + ": " + count(stuck.size(), "hex is", "hexes are") + " " + what(floor) +
                      (stuck.size() == 1 ? " with none of its" : " with none of their") + " vertices free to move: " + hexList(stuck) + " (" +
                      (freeBoundary ? "they are on the region's boundary or a non-conforming interface"
                                    : "they are on the boundary, which boundary=fixed keeps") +
                      "); " + (freeBoundary ? "" : "pass boundary=free, or ") +
                      (input.selection.empty() ? "change the boundary first" : "select a larger region") +
                      "; nothing was changed");

  // The solver's problem: the hexes around the free vertices (no other hex can change),
  // their vertices numbered locally in ascending id order.
  const std::vector<HexId> around = mesh.hexesAroundVertices(region.free);
  std::vector<std::uint32_t> local(mesh.vertexCount(), std::numeric_limits<std::uint32_t>::max());
  untangle::UntangleProblem problem;
  for (HexId h : around)
    for (VertexId v : mesh.vertices(h)) local[v] = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (local[v] == 0) {
      local[v] = std::uint32_t(problem.positions.size());
      problem.positions.push_back(mesh.position(v));
      problem.ids.push_back(v);
      problem.free.push_back(isFree[v]);
    }
  problem.hexes.reserve(around.size());
  for (HexId h : around) {
    std::array<std::uint32_t, 8> hex;
    for (int c = 0; c < 8; ++c) hex[c] = local[mesh.vertices(h)[c]];
    problem.hexes.push_back(hex);
  }
  input.progress.checkpoint();
  const untangle::UntangleResult result =
      untangle::untangle(problem, {},
                         {.floor = floor,
                          .maxIterations = iterations,
                          .checkpoint = [&](double fraction) {
                            input.progress.checkpoint();
                            input.progress.report(fraction, "untangling");
                          }});
  if (!result.untangled) {
    std::vector<HexId> remaining;
    for (std::uint32_t i : result.invalid) remaining.push_back(around[i]);
    throw KernelError(std::string(kId) + ": could not untangle within " + std::to_string(result.iterations) +
                      " iterations; " + count(remaining.size(), "hex stays", "hexes stay") + " " + what(floor) + ": " +
                      hexList(remaining) + " (least scaled Jacobian " +
                      number(result.minScaledJacobianAfter, "%.3g") + "). The fixed vertices may leave them no valid " +
                      "shape: " + (freeBoundary ? "" : "pass boundary=free, ") +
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
  for (HexId h : region.hexes) after = std::min(after, scaledJacobian(mesh, h));
  return {"Untangle " + count(bad.size(), "hex", "hexes") + ", " + count(moved, "vertex", "vertices") + " moved in " +
          count(std::size_t(result.iterations), "iteration", "iterations") + " (min scaled Jacobian " +
          number(before, "%.3f") + " → " + number(after, "%.3f") + ")"};
}

std::optional<WorkEstimate> Untangle::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.newHexes = 0, .newVertices = 0, .liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
