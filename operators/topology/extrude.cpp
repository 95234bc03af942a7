#include <algorithm>
#include <limits>

#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/interfaces.hpp"
#include "hexforge/kernel/quality.hpp"
#include "topology/extrude_checks.hpp"
#include "topology/extrude_plan.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

// New corners closer than this (relative to the extrusion length) to a live vertex of the
// surrounding hexes become that vertex: extruding into a gap whose far side is already
// there (filling a hole, closing a notch) connects instead of overlapping.
constexpr double kSnapTolerance = 1e-9;

VertexId liveVertexNear(const Mesh& mesh, const Vec3& p, double tolerance, const std::vector<VertexId>& candidates) {
  VertexId best = kNone;
  double bestDistance = tolerance;
  for (VertexId w : candidates) {
    const double d = (mesh.position(w) - p).norm();
    if (d < bestDistance || (d == bestDistance && best != kNone && w < best)) best = w, bestDistance = d;
  }
  return best;
}

// The live vertices where the new hexes go, and one extrusion length around them (a hex
// touching the new ones only at an edge or a corner is reached around its side): a new
// corner must become the vertex already at its place, else the mesh is cracked there.
std::vector<VertexId> verticesAroundPlan(const Mesh& mesh, const ExtrudePlan& plan) {
  std::vector<VertexId> seeds;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const PlannedHex& h : plan.hexes) {
    for (VertexId v : mesh.faceVertices(h.base)) {
      seeds.push_back(v);
      lo = lo.cwiseMin(mesh.position(v)), hi = hi.cwiseMax(mesh.position(v));
    }
    for (std::size_t index : h.top) lo = lo.cwiseMin(plan.vertices[index].position), hi = hi.cwiseMax(plan.vertices[index].position);
  }
  const Vec3 margin = Vec3::Constant(plan.length * (1 + 1e-9));
  return verticesInBox(mesh, seeds, lo - margin, hi + margin);
}

}  // namespace

const OperatorDeclaration& Extrude::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.extrude",
      .label = "Extrude",
      .description =
          "Adds hexes on the selected boundary faces. One face: a hex along its normal. Two faces around a concave "
          "edge, or three around a concave corner: one hex filling the notch. Faces meeting at convex edges: one hex "
          "each. A near-flat patch: one layer of hexes sharing their new vertices.",
      .parameters = {{.name = "distance",
                      .type = ParamType::Real,
                      .defaultValue = 0.0,
                      .min = 0.0,
                      .max = 1e6,
                      .help = "thickness of the new hexes; 0 = the faces' average edge length (fills ignore it)"},
                     {.name = "carry-side-sets",
                      .type = ParamType::Bool,
                      .defaultValue = true,
                      .help = "an extruded face's side sets move to the new cap face (false: the face just leaves them)"}},
      .accepts = kSelectBoundaryFaces,
      .selectionRequired = true,
      .shortcut = "E",
  };
  return d;
}

OperatorResult Extrude::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  const auto& faces = input.selection.faces;
  ExtrudePlan plan = planExtrude(mesh, faces, std::get<double>(input.parameters.at("distance")));
  if (tx.hasState()) tx.carryCoveredFaceGroups(std::get<bool>(input.parameters.at("carry-side-sets")));
  for (const FaceRef& f : faces) refuseInterfaceFace(mesh, f);

  // Everything is decided before the first change: snap new corners onto live vertices
  // already there (found around the planned hexes), then
  // check for overlaps and inverted hexes.
  std::vector<std::uint8_t> decided(plan.vertices.size(), 0);
  const std::vector<VertexId> around = verticesAroundPlan(mesh, plan);
  for (const PlannedHex& h : plan.hexes)
    for (std::size_t index : h.top) {
      PlannedVertex& v = plan.vertices[index];
      if (decided[index] || v.existing != kNone) continue;
      decided[index] = 1;
      const VertexId near = liveVertexNear(mesh, v.position, kSnapTolerance * plan.length, around);
      if (near != kNone) v.existing = near, v.position = mesh.position(near);
    }
  refuseOverlap(mesh, plan);
  for (const PlannedHex& h : plan.hexes) {
    std::array<Vec3, 8> corners;
    const auto base = mesh.faceVertices(h.base);
    for (int k = 0; k < 4; ++k) {
      corners[k] = mesh.position(base[k]);
      corners[k + 4] = plan.vertices[h.top[k]].position;
    }
    if (!cornersPositive(corners))
      throw KernelError("core.extrude: the new hex on face " + faceName(h.base) + " (" + describe(plan.kind) +
                        ") would be inverted; extrude fewer faces at a time, or a smaller distance");
  }

  std::vector<VertexId> ids(plan.vertices.size());
  for (std::size_t i = 0; i < plan.vertices.size(); ++i)
    ids[i] = plan.vertices[i].existing != kNone ? plan.vertices[i].existing : tx.addVertex(plan.vertices[i].position);
  for (const PlannedHex& h : plan.hexes) {
    HexVertices hv;
    const auto base = mesh.faceVertices(h.base);
    for (int k = 0; k < 4; ++k) hv[k] = base[k], hv[k + 4] = ids[h.top[k]];
    const HexId created = tx.addHex(hv);
    tx.addOperation(declaration().id, h.sources, {created});
  }
  return {"Extrude " + count(faces.size(), "face", "faces")};
}

std::optional<WorkEstimate> Extrude::estimate(const OperatorInput& input, const Mesh& mesh) const {
  const std::size_t faces = input.selection.faces.size();
  return WorkEstimate{.newHexes = faces, .newVertices = 4 * faces, .liveHexesAfter = mesh.liveHexCount() + faces};
}

}  // namespace hexforge::operators
