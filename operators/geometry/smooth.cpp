#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include "common/labels.hpp"
#include "geometry/geometry_operators.hpp"
#include "geometry/selected_vertices.hpp"
#include "geometry/smoothing_roles.hpp"
#include "geometry/vertex_moves.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/face_geometry.hpp"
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

// What the cache holds for a hex whose line searches only made sure it stays at or above
// the floor (its exact value is measured at the end if it matters).
constexpr double kAboveFloor = std::numeric_limits<double>::infinity();

// A hex whose quality is known to be at or above the floor (and positive): a step need
// only test the samples it changes (samplesAtCornerAtLeast).
bool aboveFloor(double sj, double floor) { return floor > 0 ? sj >= floor : sj > 0; }

// A big array left uninitialised, on huge pages where it can be: its pages are first
// touched by whichever threads fill it (a first touch costs here as much as the work).
template <class T>
class HugeArray {
 public:
  explicit HugeArray(std::size_t n) : data_(new T[n]) { adviseHugePages(data_.get(), n * sizeof(T)); }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  std::unique_ptr<T[]> data_;
};

// The corners of h at the positions `pos` (the smoothing's copy).
std::array<Vec3, 8> cornersOf(const Mesh& mesh, const HugeArray<Vec3>& pos, HexId h) {
  const auto& ids = mesh.vertices(h);
  std::array<Vec3, 8> corners;
  for (int c = 0; c < 8; ++c) corners[c] = pos[ids[c]];
  return corners;
}

// The least of `values` at `ids` (NaN ignored, as a sequential std::min from +inf does);
// a minimum is exact, so the parallel reduction gives the same bits for any split.
double minOver(const std::vector<HexId>& ids, const HugeArray<double>& values) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, ids.size(), 4096), std::numeric_limits<double>::infinity(),
      [&](const tbb::blocked_range<std::size_t>& r, double m) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) m = std::min(m, values[ids[i]]);
        return m;
      },
      [](double a, double b) { return std::min(a, b); });
}

// The moving vertices in blocks of consecutive ones (a size that depends on their number
// only), the blocks coloured so that two blocks of one colour never share a hex: greedy,
// in ascending block order, each block the least colour none of the blocks before it it
// shares a hex with has. A block's vertices are visited in ascending order, one block per
// task: its hexes stay in the cache while it runs, and blocks of one colour run in
// parallel without reading anything the others change.
struct BlockColouring {
  std::size_t blockSize = 1;
  std::vector<std::uint32_t> start;   // colour c is blocks[start[c], start[c + 1])
  std::vector<std::uint32_t> blocks;  // ascending within a colour
};

BlockColouring colourBlocks(const Mesh& mesh, std::span<const VertexId> vertices, const std::vector<HexId>& hexes) {
  BlockColouring out;
  const std::size_t n = vertices.size();
  out.blockSize = std::clamp<std::size_t>(n / 128, 64, 4096);
  const std::size_t blockCount = (n + out.blockSize - 1) / out.blockSize;
  constexpr std::uint32_t kStill = std::numeric_limits<std::uint32_t>::max();
  // Each vertex's block (kStill: it does not move).
  HugeArray<std::uint32_t> blockOf(mesh.vertexCount());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.vertexCount(), 16384),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::fill(&blockOf[r.begin()], &blockOf[r.begin()] + r.size(), kStill);
                    });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) blockOf[vertices[i]] = std::uint32_t(i / out.blockSize);
  });
  // The pairs of blocks that share a hex (lower block in the high half), from fixed
  // slices of the hexes, each slice's deduplicated, then all of them: a set, whatever
  // the threads.
  constexpr std::size_t kSlice = 16384;
  const std::size_t slices = (hexes.size() + kSlice - 1) / kSlice;
  std::vector<std::vector<std::uint64_t>> slicePairs(slices);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slices, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      std::vector<std::uint64_t>& pairs = slicePairs[s];
      const std::size_t last = std::min(hexes.size(), (s + 1) * kSlice);
      for (std::size_t t = s * kSlice; t != last; ++t) {
        std::array<std::uint32_t, 8> in;
        int k = 0;
        for (VertexId w : mesh.vertices(hexes[t]))
          if (blockOf[w] != kStill) in[k++] = blockOf[w];
        if (k < 2) continue;
        // At most 8: sorted by insertion, then deduplicated.
        for (int x = 1; x < k; ++x)
          for (int y = x; y > 0 && in[y - 1] > in[y]; --y) std::swap(in[y - 1], in[y]);
        int distinct = 1;
        for (int x = 1; x < k; ++x)
          if (in[x] != in[distinct - 1]) in[distinct++] = in[x];
        for (int x = 0; x < distinct; ++x)
          for (int y = x + 1; y < distinct; ++y) pairs.push_back(std::uint64_t(in[x]) << 32 | in[y]);
      }
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    }
  });
  std::vector<std::uint64_t> pairs;
  for (auto& sp : slicePairs) pairs.insert(pairs.end(), sp.begin(), sp.end()), sp = {};
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  // Sorted by higher block then lower: each block's earlier neighbours together.
  std::sort(pairs.begin(), pairs.end(), [](std::uint64_t x, std::uint64_t y) {
    const std::uint64_t xs = (x << 32) | (x >> 32), ys = (y << 32) | (y >> 32);
    return xs < ys;
  });
  std::vector<std::uint32_t> colour(blockCount, 0);
  std::uint32_t colours = blockCount ? 1 : 0;
  std::vector<std::uint32_t> near;
  for (std::size_t b = 0, p = 0; b < blockCount; ++b) {
    near.clear();
    for (; p < pairs.size() && (pairs[p] & 0xffffffffu) == b; ++p) near.push_back(colour[pairs[p] >> 32]);
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    std::uint32_t c = 0;
    while (c < near.size() && near[c] == c) ++c;
    colour[b] = c;
    colours = std::max(colours, c + 1);
  }
  out.start.assign(colours + 1, 0);
  for (std::uint32_t c : colour) ++out.start[c + 1];
  for (std::uint32_t c = 0; c < colours; ++c) out.start[c + 1] += out.start[c];
  out.blocks.resize(blockCount);
  std::vector<std::uint32_t> next(out.start.begin(), out.start.end() - 1);
  for (std::size_t b = 0; b < blockCount; ++b) out.blocks[next[colour[b]]++] = std::uint32_t(b);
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

// The closest point to p on the boundary faces at v as they were before smoothing
// (bilinear patches); p itself when none can say.
Vec3 ontoStar(const Mesh& mesh, VertexId v, const Vec3& p) {
  Vec3 best = p;
  double bestDistance = std::numeric_limits<double>::infinity();
  mesh.forEachCorner(v, [&](HexId h, int c) {
    for (int f : hex::kCornerFaces[c]) {
      const FaceRef face{h, std::uint8_t(f)};
      if (!mesh.isBoundaryFace(face)) continue;
      std::array<Vec3, 4> q;
      const auto ids = mesh.faceVertices(face);
      for (int k = 0; k < 4; ++k) q[k] = mesh.position(ids[k]);
      const auto uv = closestBilinearParameters(q, p);
      if (!uv) continue;
      const Vec3 x = bilinearPoint(q, std::clamp((*uv)[0], 0.0, 1.0), std::clamp((*uv)[1], 0.0, 1.0));
      if (const double d = (x - p).squaredNorm(); d < bestDistance) bestDistance = d, best = x;
    }
  });
  return best;
}

// The closest point to p on the crease's two edges at v (to its two crease neighbours),
// as they were before smoothing.
Vec3 ontoCrease(const Mesh& mesh, VertexId v, std::span<const VertexId> ends, const Vec3& p) {
  const Vec3& o = mesh.position(v);
  Vec3 best = o;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (VertexId e : ends) {
    const Vec3 d = mesh.position(e) - o;
    const double t = std::clamp((p - o).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const Vec3 x = o + t * d;
    if (const double dist = (x - p).squaredNorm(); dist < bestDistance) bestDistance = dist, best = x;
  }
  return best;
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
  HugeArray<Vec3> pos(mesh.vertexCount());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.vertexCount(), 16384),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::copy(mesh.positions().begin() + r.begin(), mesh.positions().begin() + r.end(), &pos[r.begin()]);
                    });
  // Each hex's scaled Jacobian, computed once and then taken from the accepted trials:
  // the same bits as recomputing it from the mesh as it then is — or kAboveFloor, once a
  // step has only checked that the hex stays at or above the floor.
  const std::vector<HexId> touched = mesh.hexesAroundVertices(roles.vertices);
  HugeArray<double> sj(mesh.hexCount());  // only the touched hexes' entries are used
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, touched.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t t = r.begin(); t != r.end(); ++t)
                        sj[touched[t]] = scaledJacobian(cornersOf(mesh, pos, touched[t]));
                    });
  const double before = minOver(touched, sj);

  const BlockColouring colours = colourBlocks(mesh, roles.vertices, touched);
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
      // Each once, in the order first met (the corners come in ascending hex order): a
      // handful, so a scan beats sorting the two dozen.
      std::size_t distinct = 0;
      for (std::size_t a = 0; a < ls.neighbours.size(); ++a) {
        const VertexId w = ls.neighbours[a];
        std::size_t b = 0;
        while (b < distinct && ls.neighbours[b] != w) ++b;
        if (b == distinct) ls.neighbours[distinct++] = w;
      }
      ls.neighbours.resize(distinct);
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
    // On a curved star or a bent crease, each trial is put back onto the surface as it
    // was (mesh, not pos: the positions before smoothing), so the surface never drifts.
    const bool settle = slot != SmoothingRoles::kInterior && !roles.flat[slot];
    ls.trial.resize(ls.hexes.size());
    for (int k = 0; k < kHalvings; ++k, step *= 0.5) {
      const Vec3 to = !settle ? Vec3(at + step)
                      : roles.surfaceRoles[slot] == SmoothingRole::Crease
                          ? ontoCrease(mesh, v, roles.surfaceNeighbours(slot), at + step)
                          : ontoStar(mesh, v, at + step);
      if (to == at) continue;
      bool ok = true;
      for (std::size_t j = 0; j < ls.hexes.size(); ++j) {
        std::array<Vec3, 8> corners = cornersOf(mesh, pos, ls.hexes[j]);
        corners[ls.corners[j]] = to;
        // Never inverted (the kernel refuses that at commit), never below the bound. A
        // hex at or above the floor keeps it when the samples the move changes do.
        if (aboveFloor(sj[ls.hexes[j]], floor)) {
          if (!samplesAtCornerAtLeast(corners, ls.corners[j], floor)) {
            ok = false;
            break;
          }
          ls.trial[j] = kAboveFloor;
          continue;
        }
        const double next = scaledJacobian(corners);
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
    // Gauss–Seidel: blocks by colour, ascending, each block's vertices in ascending order.
    // Blocks of one colour share no hex, so each vertex's step and line search read only
    // positions that no other block of its colour changes — exact for the mesh as it then
    // is, and the same whatever the order (or the threads) the blocks run in.
    for (std::size_t c = 0; c + 1 < colours.start.size(); ++c) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(colours.start[c], colours.start[c + 1], 1),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          LineSearch ls;
                          bool any = false;
                          for (std::size_t k = r.begin(); k != r.end(); ++k) {
                            const std::size_t first = std::size_t(colours.blocks[k]) * colours.blockSize;
                            const std::size_t last = std::min(roles.size(), first + colours.blockSize);
                            for (std::size_t i = first; i < last; ++i) any |= visit(i, ls);
                          }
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
  // The transaction gets the final positions (one thread) while the least quality after
  // is found (the others): the hexes only known to be at or above the floor are measured
  // if one of them can be the least.
  double after = minOver(touched, sj);
  tbb::parallel_invoke(
      [&] {
        tx.reserveMoves(moved);
        for (std::size_t i = 0; i < roles.size(); ++i)
          if (everMoved[i]) tx.moveVertex(roles.vertices[i], pos[roles.vertices[i]]);
      },
      [&] {
        if (after <= floor) return;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, touched.size(), 1024),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            for (std::size_t t = r.begin(); t != r.end(); ++t)
                              if (sj[touched[t]] == kAboveFloor)
                                sj[touched[t]] = scaledJacobian(cornersOf(mesh, pos, touched[t]));
                          });
        after = minOver(touched, sj);
      });
  return {"Smooth " + count(moved, "vertex", "vertices") + ", " + count(std::size_t(passes), "pass", "passes") +
          " (min scaled Jacobian " + number(before, "%.3f") + " → " + number(after, "%.3f") + ")"};
}

std::optional<WorkEstimate> Smooth::estimate(const OperatorInput&, const Mesh& mesh) const {
  return vertexMovesEstimate(mesh);
}

}  // namespace hexforge::operators
