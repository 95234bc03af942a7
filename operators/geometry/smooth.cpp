#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/sorted_unique.hpp"
#include "common/labels.hpp"
#include "geometry/geometry_operators.hpp"
#include "geometry/selected_vertices.hpp"
#include "geometry/smoothing_roles.hpp"
#include "geometry/vertex_moves.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.smooth";
constexpr int kHalvings = 6;  // a step is tried at 1, 1/2, … 1/32 of its length

std::vector<VertexId> allLiveVertices(const Mesh& mesh) {
  std::vector<VertexId> out;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.isVertexLive(v)) out.push_back(v);
  return out;
}

// The scaled Jacobian of h with v at `at` instead of where it is.
double jacobianWith(const Mesh& mesh, HexId h, VertexId v, const Vec3& at) {
  std::array<Vec3, 8> corners = mesh.cornerPositions(h);
  const auto& ids = mesh.vertices(h);
  for (int c = 0; c < 8; ++c)
    if (ids[c] == v) corners[c] = at;
  return scaledJacobian(corners);
}

}  // namespace

const OperatorDeclaration& Smooth::declaration() const {
  static const OperatorDeclaration d{
      .id = kId,
      .label = "Smooth",
      .description =
          "Laplacian smoothing: each vertex moves part of the way to the mean of its neighbours, interior vertices "
          "freely, surface vertices within the surface's tangent plane, vertices on sharp edges along the edge; "
          "corners of sharp edges and the vertices of non-conforming interfaces stay. Every step is shortened "
          "(halved, up to 5 times, else skipped) until no hex around the vertex ends below the quality floor or "
          "below what it had: smoothing never inverts a hex and never lowers the minimum scaled Jacobian below the "
          "floor. The selected vertices (or those of the selected edges, faces, hexes), or all of them.",
      .parameters =
          {
              {.name = "iterations",
               .type = ParamType::Int,
               .defaultValue = std::int64_t(10),
               .min = 1,
               .max = 1000,
               .help = "passes over the vertices"},
              {.name = "weight",
               .type = ParamType::Real,
               .defaultValue = 0.5,
               .min = 0.01,
               .max = 1.0,
               .help = "fraction of the way to the neighbours' mean per pass"},
              {.name = "part",
               .type = ParamType::String,
               .defaultValue = std::string("all"),
               .choices = {"all", "surface", "interior"},
               .help = "which vertices may move: all, only those on the surface, or only interior ones"},
              {.name = "sharp-angle",
               .type = ParamType::Real,
               .defaultValue = 30.0,
               .min = 0.0,
               .max = 180.0,
               .help = "a surface edge whose faces' normals differ by more than this (degrees) is kept sharp"},
              {.name = "min-quality",
               .type = ParamType::Real,
               .defaultValue = 0.2,
               .min = 0.0,
               .max = 1.0,
               .help = "floor of the scaled Jacobian no step may take a hex below (unless it already was)"},
          },
      .accepts = kSelectVertices | kSelectEdges | kSelectFaces | kSelectHexes,
      .selectionRequired = false,
  };
  return d;
}

OperatorResult Smooth::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  const Parameters& p = input.parameters;
  const int iterations = int(std::get<std::int64_t>(p.at("iterations")));
  const double weight = std::get<double>(p.at("weight"));
  const double floor = std::get<double>(p.at("min-quality"));
  const std::string part = std::get<std::string>(p.at("part"));
  const std::vector<VertexId> candidates =
      input.selection.empty() ? allLiveVertices(mesh) : selectedVertices(mesh, input.selection);
  std::vector<SmoothingVertex> roles =
      smoothingRoles(mesh, candidates, {.sharpAngleDegrees = std::get<double>(p.at("sharp-angle")),
                                        .surface = part != "interior",
                                        .interior = part != "surface"});
  std::erase_if(roles, [](const SmoothingVertex& s) { return s.role == SmoothingRole::Fixed; });
  if (roles.empty())
    throw KernelError(std::string(kId) + ": none of the " + count(candidates.size(), "vertex", "vertices") +
                      " may move (corners of sharp edges, vertices of non-conforming interfaces" +
                      (part == "all" ? std::string() : ", or not " + part + " vertices") +
                      "); select others, or lower sharp-angle");

  // The hexes around each moving vertex, once: the quality it must not lose is theirs.
  std::vector<std::vector<HexId>> around(roles.size());
  std::vector<HexId> touched;
  for (std::size_t i = 0; i < roles.size(); ++i) {
    mesh.forEachCorner(roles[i].vertex, [&](HexId h, int) { around[i].push_back(h); });
    touched.insert(touched.end(), around[i].begin(), around[i].end());
  }
  touched = sortedUnique(std::move(touched));
  auto minJacobian = [&] {
    double m = std::numeric_limits<double>::infinity();
    for (HexId h : touched) m = std::min(m, scaledJacobian(mesh, h));
    return m;
  };
  const double before = minJacobian();

  std::vector<std::uint8_t> everMoved(roles.size(), 0);
  std::vector<double> bound;
  int passes = 0;
  for (int it = 0; it < iterations; ++it, ++passes) {
    input.progress.checkpoint();
    input.progress.report(double(it) / iterations, "smoothing");
    bool movedAny = false;
    // Gauss–Seidel in ascending vertex order: each step sees the moves before it, and the
    // quality test is exact for the mesh as it then is.
    for (std::size_t i = 0; i < roles.size(); ++i) {
      const SmoothingVertex& s = roles[i];
      const Vec3 at = mesh.position(s.vertex);
      Vec3 mean = Vec3::Zero();
      for (VertexId n : s.neighbours) mean += mesh.position(n);
      mean /= double(s.neighbours.size());
      Vec3 step = weight * (mean - at);
      if (s.role == SmoothingRole::Surface) step -= s.direction * s.direction.dot(step);
      if (s.role == SmoothingRole::Crease) step = s.direction * s.direction.dot(step);
      if (!(step.norm() > 1e-12 * (mean - at).norm()) || !(step.norm() > 0)) continue;
      // What each hex around must keep: the floor, or what it has if it is already lower.
      // Computed once per vertex, not once per halving.
      bound.clear();
      for (HexId h : around[i]) bound.push_back(std::min(floor, scaledJacobian(mesh, h)));
      for (int k = 0; k < kHalvings; ++k, step *= 0.5) {
        const Vec3 to = at + step;
        bool ok = true;
        for (std::size_t j = 0; j < around[i].size(); ++j) {
          const double next = jacobianWith(mesh, around[i][j], s.vertex, to);
          // Never inverted (the kernel refuses that at commit), never below the bound.
          if (!(next > 0 && next >= bound[j])) {
            ok = false;
            break;
          }
        }
        if (!ok) continue;
        tx.moveVertex(s.vertex, to);
        everMoved[i] = 1;
        movedAny = true;
        break;
      }
    }
    if (!movedAny) break;  // converged, or every step would cost quality
  }
  const std::size_t moved = std::size_t(std::count(everMoved.begin(), everMoved.end(), 1));
  if (moved == 0)
    throw KernelError(std::string(kId) + ": no vertex could move without a hex dropping below min-quality " +
                      number(floor, "%.3f") + " (or the vertices are already smooth); lower min-quality or select others");
  return {"Smooth " + count(moved, "vertex", "vertices") + ", " + count(std::size_t(passes), "pass", "passes") +
          " (min scaled Jacobian " + number(before, "%.3f") + " → " + number(minJacobian(), "%.3f") + ")"};
}

std::optional<WorkEstimate> Smooth::estimate(const OperatorInput&, const Mesh& mesh) const {
  return vertexMovesEstimate(mesh);
}

}  // namespace hexforge::operators
