#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <span>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "common/labels.hpp"
#include "geometry/geometry_operators.hpp"
#include "geometry/selected_vertices.hpp"
#include "geometry/smoothing_roles.hpp"
#include "geometry/vertex_moves.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.smooth";
constexpr int kHalvings = 6;  // a step is tried at 1, 1/2, … 1/32 of its length

std::vector<VertexId> allLiveVertices(const Mesh& mesh) {
  std::vector<VertexId> out;
  reserveHuge(out, mesh.liveVertexCount());
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.isVertexLive(v)) out.push_back(v);
  return out;
}

// The corners of h at the positions `pos` (the smoothing's copy).
std::array<Vec3, 8> cornersOf(const Mesh& mesh, const std::vector<Vec3>& pos, HexId h) {
  const auto& ids = mesh.vertices(h);
  std::array<Vec3, 8> corners;
  for (int c = 0; c < 8; ++c) corners[c] = pos[ids[c]];
  return corners;
}

// The least of `values` at `ids` (NaN ignored, as a sequential std::min from +inf does);
// a minimum is exact, so the parallel reduction gives the same bits for any split.
double minOver(const std::vector<HexId>& ids, const std::vector<double>& values) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, ids.size(), 4096), std::numeric_limits<double>::infinity(),
      [&](const tbb::blocked_range<std::size_t>& r, double m) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) m = std::min(m, values[ids[i]]);
        return m;
      },
      [](double a, double b) { return std::min(a, b); });
}

// A greedy colouring of the moving vertices in ascending order, two vertices of one
// colour never sharing a hex: each gets the least colour none of the vertices already
// coloured in its hexes has. Kept as a bit mask of colours per hex (a vertex past 64
// colours, which takes a vertex shared by very many hexes, looks at its hexes' vertices).
struct Colouring {
  std::vector<std::uint32_t> start;  // colour c is order[start[c], start[c + 1])
  std::vector<std::uint32_t> order;  // indices into the moving vertices, ascending within a colour
};

Colouring colourBySharedHexes(const Mesh& mesh, std::span<const VertexId> vertices) {
  constexpr std::uint32_t kUncoloured = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint64_t> used;
  reserveHuge(used, mesh.hexCount());
  used.resize(mesh.hexCount(), 0);
  std::vector<std::uint32_t> colour;
  reserveHuge(colour, vertices.size());
  colour.resize(vertices.size());
  std::vector<std::uint32_t> colourOfVertex;  // only past 64 colours
  std::uint32_t colours = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const VertexId v = vertices[i];
    std::uint64_t taken = 0;
    mesh.forEachCorner(v, [&](HexId h, int) { taken |= used[h]; });
    std::uint32_t c;
    if (~taken != 0) {
      c = std::uint32_t(std::countr_zero(~taken));
    } else {
      if (colourOfVertex.empty()) {
        colourOfVertex.assign(mesh.vertexCount(), kUncoloured);
        for (std::size_t j = 0; j < i; ++j) colourOfVertex[vertices[j]] = colour[j];
      }
      std::vector<std::uint32_t> near;
      mesh.forEachCorner(v, [&](HexId h, int) {
        for (VertexId w : mesh.vertices(h))
          if (colourOfVertex[w] != kUncoloured) near.push_back(colourOfVertex[w]);
      });
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      c = 0;
      while (c < near.size() && near[c] == c) ++c;
    }
    colour[i] = c;
    if (!colourOfVertex.empty()) colourOfVertex[v] = c;
    if (c < 64) mesh.forEachCorner(v, [&](HexId h, int) { used[h] |= std::uint64_t(1) << c; });
    colours = std::max(colours, c + 1);
  }
  Colouring out;
  out.start.assign(colours + 1, 0);
  for (std::uint32_t c : colour) ++out.start[c + 1];
  for (std::uint32_t c = 0; c < colours; ++c) out.start[c + 1] += out.start[c];
  reserveHuge(out.order, vertices.size());
  out.order.resize(vertices.size());
  std::vector<std::uint32_t> next(out.start.begin(), out.start.end() - 1);
  for (std::size_t i = 0; i < vertices.size(); ++i) out.order[next[colour[i]]++] = std::uint32_t(i);
  return out;
}

// Buffers of one vertex's step (reused over a range of vertices): its hexes, its corner in
// each, the quality each must keep, the trial step's values, its neighbours.
struct LineSearch {
  std::vector<HexId> hexes;
  std::vector<std::uint8_t> corners;
  std::vector<double> bound, trial;
  std::vector<VertexId> neighbours;  // an interior vertex's
};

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
  const SmoothingRoles roles =
      smoothingRoles(mesh, candidates, {.sharpAngleDegrees = std::get<double>(p.at("sharp-angle")),
                                        .surface = part != "interior",
                                        .interior = part != "surface"});
  if (roles.empty())
    throw KernelError(std::string(kId) + ": none of the " + count(candidates.size(), "vertex", "vertices") +
                      " may move (corners of sharp edges, vertices of non-conforming interfaces" +
                      (part == "all" ? std::string() : ", or not " + part + " vertices") +
                      "); select others, or lower sharp-angle");
  input.progress.checkpoint();

  // The passes work on a copy of the positions; the transaction gets each moved vertex's
  // final position once, in ascending order, at the end.
  std::vector<Vec3> pos;
  reserveHuge(pos, mesh.vertexCount());
  pos.assign(mesh.positions().begin(), mesh.positions().end());
  // Each hex's scaled Jacobian, computed once and then taken from the accepted trials:
  // the same bits as recomputing it from the mesh as it then is.
  const std::vector<HexId> touched = mesh.hexesAroundVertices(roles.vertices);
  std::vector<double> sj;
  reserveHuge(sj, mesh.hexCount());
  sj.resize(mesh.hexCount(), 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, touched.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t t = r.begin(); t != r.end(); ++t)
                        sj[touched[t]] = scaledJacobian(cornersOf(mesh, pos, touched[t]));
                    });
  auto minJacobian = [&] { return minOver(touched, sj); };
  const double before = minJacobian();

  const Colouring colours = colourBySharedHexes(mesh, roles.vertices);
  std::vector<std::uint8_t> everMoved(roles.size(), 0);
  auto visit = [&](std::size_t i, LineSearch& ls) {
    const VertexId v = roles.vertices[i];
    const std::uint32_t slot = roles.slots[i];
    const Vec3 at = pos[v];
    // The hexes around, v's corner in each, and what each must keep: the floor, or what
    // it has if it is already lower (once per vertex, not once per halving). An interior
    // vertex's neighbours come from the same walk.
    ls.hexes.clear();
    ls.corners.clear();
    ls.bound.clear();
    ls.neighbours.clear();
    mesh.forEachCorner(v, [&](HexId h, int c) {
      ls.hexes.push_back(h);
      ls.corners.push_back(std::uint8_t(c));
      ls.bound.push_back(std::min(floor, sj[h]));
      if (slot == SmoothingRoles::kInterior)
        for (int n : hex::kCornerFrame[c]) ls.neighbours.push_back(mesh.vertices(h)[n]);
    });
    std::span<const VertexId> neighbours;
    if (slot == SmoothingRoles::kInterior) {
      std::sort(ls.neighbours.begin(), ls.neighbours.end());
      ls.neighbours.erase(std::unique(ls.neighbours.begin(), ls.neighbours.end()), ls.neighbours.end());
      neighbours = ls.neighbours;
    } else {
      neighbours = roles.surfaceNeighbours(slot);
    }
    Vec3 mean = Vec3::Zero();
    for (VertexId n : neighbours) mean += pos[n];
    mean /= double(neighbours.size());
    Vec3 step = weight * (mean - at);
    if (slot != SmoothingRoles::kInterior) {
      const Vec3& direction = roles.directions[slot];
      if (roles.surfaceRoles[slot] == SmoothingRole::Surface) step -= direction * direction.dot(step);
      if (roles.surfaceRoles[slot] == SmoothingRole::Crease) step = direction * direction.dot(step);
    }
    if (!(step.norm() > 1e-12 * (mean - at).norm()) || !(step.norm() > 0)) return false;
    ls.trial.resize(ls.hexes.size());
    for (int k = 0; k < kHalvings; ++k, step *= 0.5) {
      const Vec3 to = at + step;
      bool ok = true;
      for (std::size_t j = 0; j < ls.hexes.size(); ++j) {
        std::array<Vec3, 8> corners = cornersOf(mesh, pos, ls.hexes[j]);
        corners[ls.corners[j]] = to;
        const double next = scaledJacobian(corners);
        // Never inverted (the kernel refuses that at commit), never below the bound.
        if (!(next > 0 && next >= ls.bound[j])) {
          ok = false;
          break;
        }
        ls.trial[j] = next;
      }
      if (!ok) continue;
      pos[v] = to;
      for (std::size_t j = 0; j < ls.hexes.size(); ++j) sj[ls.hexes[j]] = ls.trial[j];
      everMoved[i] = 1;
      return true;
    }
    return false;
  };

  int passes = 0;
  for (int it = 0; it < iterations; ++it, ++passes) {
    input.progress.checkpoint();
    input.progress.report(double(it) / iterations, "smoothing");
    std::atomic<bool> movedAny{false};
    // Gauss–Seidel by colour: the vertices of one colour share no hex, so each one's step
    // and line search read only positions that no other vertex of its colour changes —
    // exact for the mesh as it then is, and the same whatever the order (or the threads)
    // they run in. The colours go in ascending order.
    for (std::size_t c = 0; c + 1 < colours.start.size(); ++c) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(colours.start[c], colours.start[c + 1], 256),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          LineSearch ls;
                          bool any = false;
                          for (std::size_t k = r.begin(); k != r.end(); ++k) any |= visit(colours.order[k], ls);
                          if (any) movedAny.store(true, std::memory_order_relaxed);
                        });
    }
    if (!movedAny.load()) break;  // converged, or every step would cost quality
  }
  const std::size_t moved = std::size_t(std::count(everMoved.begin(), everMoved.end(), 1));
  if (moved == 0)
    throw KernelError(std::string(kId) + ": no vertex could move without a hex dropping below min-quality " +
                      number(floor, "%.3f") + " (or the vertices are already smooth); lower min-quality or select others");
  input.progress.checkpoint();
  tx.reserveMoves(moved);
  for (std::size_t i = 0; i < roles.size(); ++i)
    if (everMoved[i]) tx.moveVertex(roles.vertices[i], pos[roles.vertices[i]]);
  return {"Smooth " + count(moved, "vertex", "vertices") + ", " + count(std::size_t(passes), "pass", "passes") +
          " (min scaled Jacobian " + number(before, "%.3f") + " → " + number(minJacobian(), "%.3f") + ")"};
}

std::optional<WorkEstimate> Smooth::estimate(const OperatorInput&, const Mesh& mesh) const {
  return vertexMovesEstimate(mesh);
}

}  // namespace hexforge::operators
