#include <algorithm>
#include <cstdio>

#include "geometry/selected_vertices.hpp"
#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/spatial/sharp_features.hpp"
#include "project/hex_surface.hpp"
#include "project/project_operators.hpp"
#include "project/target_cache.hpp"
#include "targets/target_operators.hpp"

namespace hexforge::operators {

using namespace kernel;


const OperatorDeclaration& PairFeature::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.feature-pair",
      .label = "Pair feature curve",
      .description =
          "Pairs a sharp feature curve of a target (edges whose triangles meet at more than `angle` degrees, "
          "chained between corners) with the selected vertices or edges of the hex surface: core.project then "
          "holds those vertices on the curve, and the ends of an open chain on the curve's corners.",
      .parameters = {{.name = "target",
                      .type = ParamType::String,
                      .defaultValue = std::string(),
                      .help = "the target's name (default: the only one)"},
                     {.name = "curve",
                      .type = ParamType::Int,
                      .defaultValue = std::int64_t(-1),
                      .min = -1,
                      .max = 1e9,
                      .help = "the curve's index (hexforge list P features), or -1: the curve nearest to the selection"},
                     {.name = "angle",
                      .type = ParamType::Real,
                      .defaultValue = 30.0,
                      .min = 1.0,
                      .max = 179.0,
                      .help = "dihedral angle (degrees) above which a target edge is sharp"}},
      .accepts = kSelectVertices | kSelectEdges,
      .selectionRequired = true,
  };
  return d;
}

OperatorResult PairFeature::run(const OperatorInput& input, Transaction& tx) const {
  const std::string& id = declaration().id;
  const Target target = namedTarget(tx.state(), std::get<std::string>(input.parameters.at("target")), id);
  const double angle = std::get<double>(input.parameters.at("angle"));
  const std::vector<VertexId> vertices = selectedVertices(tx.mesh(), input.selection);
  const HexSurface surface = hexSurface(tx.mesh());
  for (VertexId v : vertices)
    if (v >= surface.slotOf.size() || surface.slotOf[v] == kNone)
      throw KernelError(id + ": vertex " + std::to_string(v) +
                        " is not on the surface; pair surface vertices (or edges) with a target's curve");
  const auto held = targetFeatures(target, angle);  // kept while we read it
  const spatial::SharpFeatures& features = *held;
  if (features.curves.empty())
    throw KernelError(id + ": target " + target.name + " has no sharp edges at " + std::to_string(int(angle)) +
                      " degrees; lower angle to find some");
  const std::vector<Vec3> points = target.placedPoints();
  std::int64_t curve = std::get<std::int64_t>(input.parameters.at("curve"));
  if (curve >= std::int64_t(features.curves.size()))
    throw KernelError(id + ": target " + target.name + " has " + std::to_string(features.curves.size()) +
                      " feature curves (0 to " + std::to_string(features.curves.size() - 1) + ")");
  auto meanDistance = [&](const spatial::FeatureCurve& c) {
    double sum = 0;
    for (VertexId v : vertices) sum += spatial::closestPointOnCurve(points, c, tx.mesh().position(v)).distance;
    return sum / double(vertices.size());
  };
  if (curve < 0) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < features.curves.size(); ++c)
      if (const double d = meanDistance(features.curves[c]); d < best) best = d, curve = std::int64_t(c);
  }
  const std::uint32_t pair = pairFeature(tx, target.name, std::uint32_t(curve), angle, vertices);
  const auto& c = features.curves[std::size_t(curve)];
  char length[32];
  std::snprintf(length, sizeof length, "%.4g", spatial::curveLength(points, c));
  return {"Pair " + std::to_string(vertices.size()) + " vertices with curve " + std::to_string(curve) + " of " +
          target.name + " (" + (c.closed ? "closed" : "open") + ", length " + length + "): feature " +
          std::to_string(pair)};
}

std::optional<WorkEstimate> PairFeature::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

const OperatorDeclaration& UnpairFeature::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.feature-unpair",
      .label = "Unpair feature curve",
      .description = "Ends a feature pairing (its vertices are free on the target again).",
      .parameters = {{.name = "feature",
                      .type = ParamType::Int,
                      .defaultValue = std::int64_t(0),
                      .min = 0,
                      .max = 1e9,
                      .help = "the pairing's number (0: every pairing)"}},
  };
  return d;
}

OperatorResult UnpairFeature::run(const OperatorInput& input, Transaction& tx) const {
  const std::int64_t which = std::get<std::int64_t>(input.parameters.at("feature"));
  const std::vector<kernel::FeaturePair> pairs = tx.state().featurePairs();
  if (pairs.empty()) throw KernelError("core.feature-unpair: there is no feature pairing");
  std::size_t ended = 0;
  for (const auto& p : pairs)
    if (which == 0 || p.id == which) unpairFeature(tx, p.id), ++ended;
  if (ended == 0) throw KernelError("core.feature-unpair: there is no feature pairing " + std::to_string(which));
  return {ended == 1 ? "Unpair feature " + std::to_string(which == 0 ? pairs.front().id : which)
                     : "Unpair " + std::to_string(ended) + " features"};
}

std::optional<WorkEstimate> UnpairFeature::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
