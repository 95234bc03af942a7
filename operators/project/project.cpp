#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <limits>
#include <optional>

#include "geometry/geometry_operators.hpp"
#include "geometry/smoothing_roles.hpp"
#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/spatial/boundary_surface.hpp"
#include "hexforge/spatial/sharp_features.hpp"
#include "hexforge/spatial/surface_bvh.hpp"
#include "hexforge/spatial/triangle_bvh.hpp"
#include "project/guarded_moves.hpp"
#include "project/hex_surface.hpp"
#include "project/project_operators.hpp"
#include "project/target_cache.hpp"
#include "targets/target_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.project";
constexpr int kFinishRounds = 8;

struct Settings {
  int iterations = 10;
  bool bilinear = true, length = false, inverseDistance = false;
  int fillSweeps = 20;
  int samplesPerVertex = 8;
  int interiorLayers = 3;
  int smoothPasses = 1;
  bool inverse = true;  // false: forward (closest point on the target) in every iteration
  bool forwardFinish = true;
  double floor = 0.05;
  bool free = false;
  bool normalOnly = true;
};

Settings settingsOf(const Parameters& p) {
  Settings s;
  s.iterations = int(std::get<std::int64_t>(p.at("iterations")));
  const std::string w = std::get<std::string>(p.at("weights"));
  s.bilinear = w.find("bilinear") != std::string::npos;
  s.length = w.find("length") != std::string::npos;
  s.inverseDistance = w.find("inverse-distance") != std::string::npos;
  s.fillSweeps = int(std::get<std::int64_t>(p.at("fill-sweeps")));
  s.samplesPerVertex = int(std::get<std::int64_t>(p.at("samples")));
  s.interiorLayers = int(std::get<std::int64_t>(p.at("interior-layers")));
  s.smoothPasses = int(std::get<std::int64_t>(p.at("smooth")));
  s.inverse = std::get<std::string>(p.at("method")) == "inverse";
  s.forwardFinish = std::get<bool>(p.at("finish-forward"));
  s.floor = std::get<double>(p.at("min-quality"));
  s.free = std::get<bool>(p.at("free"));
  s.normalOnly = !std::get<bool>(p.at("tangential"));
  return s;
}

// The points' indices along a Z-order curve over their bounding box (21 bits an axis).
std::vector<std::uint32_t> mortonOrder(const std::vector<Vec3>& points) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec3 scale = (hi - lo).cwiseMax(Vec3::Constant(1e-300)).cwiseInverse() * double((1u << 21) - 1);
  auto spread = [](std::uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffull;
    x = (x | x << 16) & 0x1f0000ff0000ffull;
    x = (x | x << 8) & 0x100f00f00f00f00full;
    x = (x | x << 4) & 0x10c30c30c30c30c3ull;
    x = (x | x << 2) & 0x1249249249249249ull;
    return x;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 q = (points[i] - lo).cwiseProduct(scale);
    keyed[i] = {spread(std::uint64_t(q.x())) | spread(std::uint64_t(q.y())) << 1 | spread(std::uint64_t(q.z())) << 2,
                std::uint32_t(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(points.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

// Where each hex surface vertex should go in one inverse step: every target point is
// sent to its closest point on the hex surface, and the vector back to it is shared by
// the corners of the quad it lands on (by the weights asked for). Vertices no vector
// reaches take the mean of their neighbours' displacements, sweep by sweep.
std::vector<Vec3> inverseDisplacements(const Mesh& mesh, const HexSurface& surface,
                                       const std::vector<Vec3>& targetPoints, const Settings& s) {
  spatial::BoundarySurface boundary(mesh);
  spatial::SurfaceBvh bvh(boundary);
  bvh.reset();
  // Queried in Morton order (neighbours in space one after the other: the BVH nodes a query
  // visits are still in cache for the next), answered by index as before.
  std::vector<std::uint32_t> order = mortonOrder(targetPoints);
  // A target much denser than the hex surface sends every k-th point along the curve (an
  // even spread in space): `samples` per surface vertex on average carry the shape, the
  // rest only cost queries.
  if (s.samplesPerVertex > 0) {
    const std::size_t wanted = std::size_t(s.samplesPerVertex) * surface.vertices.size();
    if (const std::size_t stride = order.size() / std::max<std::size_t>(wanted, 1); stride > 1) {
      std::size_t kept = 0;
      for (std::size_t i = 0; i < order.size(); i += stride) order[kept++] = order[i];
      order.resize(kept);
    }
  }
  std::vector<Vec3> sorted(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = targetPoints[order[i]];
  const auto hits = bvh.closestPoints(sorted);
  std::vector<Vec3> sum(surface.vertices.size(), Vec3::Zero());
  std::vector<double> weight(surface.vertices.size(), 0.0);
  // Summed in query order, one thread: the same bits for any number of threads.
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (!hits[i]) continue;
    const auto q = mesh.faceVertices(hits[i]->face);
    const std::array<Vec3, 4> corners{mesh.position(q[0]), mesh.position(q[1]), mesh.position(q[2]),
                                      mesh.position(q[3])};
    const Vec3 d = sorted[i] - hits[i]->point;
    double u = 0.5, v = 0.5;
    if (const auto uv = closestBilinearParameters(corners, hits[i]->point)) {
      u = std::clamp((*uv)[0], 0.0, 1.0);
      v = std::clamp((*uv)[1], 0.0, 1.0);
    }
    const std::array<double, 4> bilinear{(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
    double w = 1;
    if (s.length) w *= d.norm();
    if (s.inverseDistance) w /= d.norm() + 1e-12 * (1 + hits[i]->point.norm());
    if (s.length && w == 0) w = 1e-300;  // a point already on the surface still holds its quad there
    for (int c = 0; c < 4; ++c) {
      const double wc = (s.bilinear ? bilinear[c] : 0.25) * w;
      const std::uint32_t slot = surface.slotOf[q[c]];
      sum[slot] += wc * d;
      weight[slot] += wc;
    }
  }
  std::vector<Vec3> displacement(surface.vertices.size(), Vec3::Zero());
  std::vector<std::uint8_t> reached(surface.vertices.size(), 0);
  // Only the part along the vertex normal: the tangential part of the landing vectors
  // drags vertices along the surface (towards where target points crowd), which skews the
  // quads step by step; along the normal the surface converges without drifting.
  std::vector<Vec3> normal(surface.vertices.size(), Vec3::Zero());
  if (s.normalOnly)
    for (std::size_t f = 0; f < surface.faces.size(); ++f) {
      const Vec3 n = faceNormal(mesh, surface.faces[f]);
      for (VertexId v : surface.quads[f]) normal[surface.slotOf[v]] += n;
    }
  for (std::size_t i = 0; i < displacement.size(); ++i)
    if (weight[i] > 0) {
      displacement[i] = sum[i] / weight[i];
      if (s.normalOnly && normal[i].squaredNorm() > 0) {
        const Vec3 n = normal[i].normalized();
        displacement[i] = displacement[i].dot(n) * n;
      }
      reached[i] = 1;
    }
  // Jacobi sweeps: the unreached take the mean of their reached (or filled) neighbours.
  for (int sweep = 0; sweep < s.fillSweeps; ++sweep) {
    std::vector<std::uint32_t> filled;
    std::vector<Vec3> values;
    for (std::uint32_t i = 0; i < displacement.size(); ++i) {
      if (reached[i]) continue;
      Vec3 mean = Vec3::Zero();
      int n = 0;
      for (std::uint32_t j : surface.neighboursOf(i))
        if (reached[j]) mean += displacement[j], ++n;
      if (n > 0) filled.push_back(i), values.push_back(mean / n);
    }
    if (filled.empty()) break;
    for (std::size_t k = 0; k < filled.size(); ++k) {
      displacement[filled[k]] = values[k];
      reached[filled[k]] = 1;
    }
  }
  return displacement;
}

// The interior's share of a surface displacement: the vertices up to `layers` edges in
// from the surface take the mean of their neighbours' displacements (Jacobi sweeps, the
// surface's fixed, the vertices beyond at rest), so a padded layer moves with the surface
// it pads instead of being crushed by it. Returns (vertex, displacement) ascending.
std::vector<std::pair<VertexId, Vec3>> interiorDisplacements(const Mesh& mesh, const HexSurface& surface,
                                                             const std::vector<Vec3>& surfaceDisplacement, int layers) {
  std::vector<std::pair<VertexId, Vec3>> out;
  if (layers <= 0) return out;
  constexpr std::uint32_t kFar = 0xFFFFFFFFu;
  std::vector<std::uint32_t> ring(mesh.vertexCount(), kFar);
  for (VertexId v : surface.vertices) ring[v] = 0;
  // Seeded by the surface vertices that move at all (beyond rounding): in the finishing
  // rounds most have arrived, and the layers under them have nothing to follow.
  double scale = 0;
  for (const Vec3& d : surfaceDisplacement) scale = std::max(scale, d.norm());
  std::vector<VertexId> front, inner, next, around;
  for (std::size_t i = 0; i < surface.vertices.size(); ++i)
    if (surfaceDisplacement[i].norm() > 1e-9 * scale) front.push_back(surface.vertices[i]);
  for (int layer = 1; layer <= layers && !front.empty(); ++layer) {
    next.clear();
    for (VertexId v : front) {
      edgeNeighbours(mesh, v, around);
      for (VertexId w : around)
        if (ring[w] == kFar) ring[w] = std::uint32_t(layer), next.push_back(w);
    }
    inner.insert(inner.end(), next.begin(), next.end());
    front.swap(next);
  }
  std::sort(inner.begin(), inner.end());
  // Neighbour lists of the inner vertices, once (CSR), and the displacement of every
  // vertex a sweep reads: the surface's as given, the inner ones from zero.
  std::vector<std::uint32_t> start{0};
  std::vector<VertexId> neighbours;
  for (VertexId v : inner) {
    edgeNeighbours(mesh, v, around);
    neighbours.insert(neighbours.end(), around.begin(), around.end());
    start.push_back(std::uint32_t(neighbours.size()));
  }
  std::vector<std::uint32_t> innerSlot(mesh.vertexCount(), kFar);
  for (std::uint32_t i = 0; i < inner.size(); ++i) innerSlot[inner[i]] = i;
  std::vector<Vec3> d(inner.size(), Vec3::Zero()), nextD(inner.size());
  auto displacementOf = [&](VertexId w) -> Vec3 {
    if (ring[w] == 0) return surfaceDisplacement[surface.slotOf[w]];
    if (innerSlot[w] != kFar) return d[innerSlot[w]];
    return Vec3::Zero();
  };
  for (int sweep = 0; sweep < 2 * layers; ++sweep) {
    for (std::size_t i = 0; i < inner.size(); ++i) {
      Vec3 mean = Vec3::Zero();
      for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) mean += displacementOf(neighbours[k]);
      nextD[i] = start[i + 1] > start[i] ? Vec3(mean / double(start[i + 1] - start[i])) : Vec3::Zero();
    }
    d.swap(nextD);
  }
  out.reserve(inner.size());
  for (std::size_t i = 0; i < inner.size(); ++i) out.emplace_back(inner[i], d[i]);
  return out;
}

// Where the feature pairings hold hex surface vertices: on their curve (its polyline through
// the placed target points), or — an end of an open chain of paired vertices — on the
// curve's nearer end corner. By vertex id.
struct HeldVertex {
  const spatial::FeatureCurve* curve = nullptr;
  bool end = false;  // goes to the nearer end of the curve
};

class FeatureHolds {
 public:
  FeatureHolds(const DocumentState& state, const Target& target, const std::vector<Vec3>& points,
               const HexSurface& surface)
      : points_(points) {
    std::vector<double> angles;
    for (const kernel::FeaturePair& f : state.featurePairs())
      if (f.target == target.name) angles.push_back(f.angle);
    angles.push_back(30);  // the report of unpaired curves
    std::sort(angles.begin(), angles.end());
    angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
    for (double a : angles) features_.emplace(a, targetFeatures(target, a));
    for (const kernel::FeaturePair& f : state.featurePairs()) {
      if (f.target != target.name) continue;
      const auto& curves = features_.at(f.angle)->curves;
      if (f.curve >= curves.size()) continue;  // the target was replaced since; nothing to hold
      const spatial::FeatureCurve* curve = &curves[f.curve];
      const std::vector<std::uint32_t> members = state.members(f.vertexSet());
      for (std::uint32_t v : members) {
        if (v >= surface.slotOf.size() || surface.slotOf[v] == kNone) continue;  // removed or now interior
        int along = 0;
        for (std::uint32_t n : surface.neighboursOf(surface.slotOf[v]))
          along += std::binary_search(members.begin(), members.end(), surface.vertices[n]);
        held_[v] = {.curve = curve, .end = !curve->closed && along != 2};
      }
      if (f.angle == 30) paired_.push_back(f.curve);
    }
    std::sort(paired_.begin(), paired_.end());
    paired_.erase(std::unique(paired_.begin(), paired_.end()), paired_.end());
  }
  bool empty() const { return held_.empty(); }
  // Where v must go, or nullopt when no pairing holds it.
  std::optional<Vec3> place(VertexId v, const Vec3& at) const {
    const auto it = held_.find(v);
    if (it == held_.end()) return std::nullopt;
    const spatial::FeatureCurve& c = *it->second.curve;
    if (it->second.end) {
      const Vec3 &a = points_[c.points.front()], &b = points_[c.points.back()];
      return (a - at).squaredNorm() <= (b - at).squaredNorm() ? a : b;
    }
    return spatial::closestPointOnCurve(points_, c, at).point;
  }
  // The target's sharp curves (at 30 degrees) no pairing names.
  std::size_t unpairedCurves() const { return features_.at(30)->curves.size() - paired_.size(); }

 private:
  const std::vector<Vec3>& points_;
  std::map<double, std::shared_ptr<const spatial::SharpFeatures>> features_;
  std::map<VertexId, HeldVertex> held_;
  std::vector<std::uint32_t> paired_;
};

std::string distanceText(double d) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", d);
  return buffer;
}

}  // namespace

const OperatorDeclaration& Project::declaration() const {
  static const OperatorDeclaration d{
      .id = kId,
      .label = "Project onto target",
      .description =
          "Fits the mesh's surface to a target surface. Inverse projection (HexBox §3.2): every target vertex is "
          "sent to its closest point on the hex surface and the vector back is shared by the corners of the quad "
          "it lands on; each surface vertex moves along its normal by its share, those no vector reaches follow "
          "their neighbours, the interior layers below follow the surface, and a smoothing pass evens the quads. "
          "Finishing forward rounds put every surface vertex on its closest target point, and vertices paired "
          "with a sharp curve (feature-pair) on that curve. Every move is shortened (halved up to 5 times, else "
          "skipped) while a hex around it would fall below min-quality or below what it had, unless free=true.",
      .parameters =
          {
              {.name = "target",
               .type = ParamType::String,
               .defaultValue = std::string(),
               .help = "the target's name (default: the only one)"},
              {.name = "iterations",
               .type = ParamType::Int,
               .defaultValue = std::int64_t(10),
               .min = 1,
               .max = 1000,
               .help = "projection steps, each followed by smoothing"},
              {.name = "method",
               .type = ParamType::String,
               .defaultValue = std::string("inverse"),
               .choices = {"inverse", "forward"},
               .help = "inverse: target vertices pull the hex surface; forward: each surface vertex moves to its "
                       "closest target point"},
              {.name = "weights",
               .type = ParamType::String,
               .defaultValue = std::string("bilinear"),
               .choices = {"bilinear", "length", "inverse-distance", "bilinear-length", "bilinear-inverse-distance",
                           "uniform"},
               .help = "how a vector landing on a quad is shared by its corners: by the bilinear coordinates of "
                       "where it lands, its length, the inverse of its length, a product, or equally"},
              {.name = "tangential",
               .type = ParamType::Bool,
               .defaultValue = false,
               .help = "move surface vertices along the landing vectors as they are, not only along the vertex "
                       "normal"},
              {.name = "samples",
               .type = ParamType::Int,
               .defaultValue = std::int64_t(8),
               .min = 0,
               .max = 1000000,
               .help = "target points sent per hex surface vertex, at most (an even subset of a denser target); "
                       "0: every point"},
              {.name = "fill-sweeps",
               .type = ParamType::Int,
               .defaultValue = std::int64_t(20),
               .min = 0,
               .max = 1000,
               .help = "Laplacian sweeps that carry the displacement to surface vertices no vector reached"},
              {.name = "interior-layers",
               .type = ParamType::Int,
               .defaultValue = std::int64_t(3),
               .min = 0,
               .max = 100,
               .help = "how many layers of interior vertices share each step's surface displacement (Laplacian "
                       "sweeps of the displacement, fading to zero beyond)"},
              {.name = "smooth",
               .type = ParamType::Int,
               .defaultValue = std::int64_t(1),
               .min = 0,
               .max = 100,
               .help = "passes of core.smooth after each step over the vertices it moved (interior ones freely, "
                       "surface ones in their tangent planes, sharp edges kept)"},
              {.name = "finish-forward",
               .type = ParamType::Bool,
               .defaultValue = true,
               .help = "end with forward rounds (up to 8, while they gain): each surface vertex to its closest point "
                       "on the target, paired ones to their curve"},
              {.name = "min-quality",
               .type = ParamType::Real,
               .defaultValue = 0.05,
               .min = 0.0,
               .max = 1.0,
               .help = "floor of the scaled Jacobian no move may take a hex below (unless it already was)"},
              {.name = "free",
               .type = ParamType::Bool,
               .defaultValue = false,
               .help = "take every step whole, even when it inverts hexes (recorded in the event; untangle after)"},
          },
      .accepts = kSelectNothing,
      .mayInvertElements = true,
      .shortcut = "Ctrl+P",
  };
  return d;
}

OperatorResult Project::run(const OperatorInput& input, Transaction& tx) const {
  const Settings s = settingsOf(input.parameters);
  const Target target = namedTarget(tx.state(), std::get<std::string>(input.parameters.at("target")), kId);
  if (s.free) tx.allowInvertedElements();
  const Mesh& mesh = tx.mesh();
  // Which faces, vertices and neighbours make the surface does not change in a run (only
  // positions do): found once for every step and round.
  const HexSurface surface = hexSurface(mesh);
  if (surface.vertices.empty()) throw KernelError(std::string(kId) + ": the mesh has no surface to project");
  const std::vector<Vec3> points = target.placedPoints();
  // The points the inverse step sends: those of some triangle (a file's unused points,
  // which targets keep, would pull the surface towards nothing).
  std::vector<Vec3> surfacePoints;
  {
    std::vector<std::uint8_t> used(points.size(), 0);
    for (const auto& t : target.surface->triangles)
      for (std::uint32_t c : t) used[c] = 1;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (used[i]) surfacePoints.push_back(points[i]);
  }
  GuardedMoves moves(tx, s.floor, s.free);
  const Smooth smooth;
  const Parameters smoothing =
      completeParameters(smooth.declaration(), {{"iterations", std::int64_t(std::max(1, s.smoothPasses))},
                                                {"part", std::string("all")},
                                                {"min-quality", s.floor}});
  std::shared_ptr<const spatial::TriangleBvh> targetTreeHeld;
  auto targetTree = [&]() -> const spatial::TriangleBvh& {
    if (!targetTreeHeld) targetTreeHeld = targetBvh(target, points);
    return *targetTreeHeld;
  };
  auto forwardDisplacements = [&] {
    std::vector<Vec3> at(surface.vertices.size());
    for (std::size_t i = 0; i < at.size(); ++i) at[i] = mesh.position(surface.vertices[i]);
    const auto closest = targetTree().closestPoints(at);
    std::vector<Vec3> d(at.size(), Vec3::Zero());
    for (std::size_t i = 0; i < at.size(); ++i)
      if (closest[i].triangle != spatial::kNoTriangle) d[i] = closest[i].point - at[i];
    return d;
  };
  const FeatureHolds holds(tx.state(), target, points, surface);
  // The vertices the last step moved (the surface and the interior layers under it): the
  // smoothing pass after it smooths them, not the whole solid far below.
  Selection region;
  // The interior first, making room, then the surface; each move line-searched. Returns
  // the farthest any surface vertex stays from where it was sent. Vertices a feature
  // pairing holds are sent to their curve whatever the step proposed.
  auto step = [&](std::vector<Vec3> d) {
    region.vertices = surface.vertices;
    if (!holds.empty())
      for (std::size_t i = 0; i < d.size(); ++i) {
        const Vec3& at = mesh.position(surface.vertices[i]);
        if (const auto p = holds.place(surface.vertices[i], at)) d[i] = *p - at;
      }
    for (const auto& [v, dv] : interiorDisplacements(mesh, surface, d, s.interiorLayers)) {
      moves.move(v, mesh.position(v) + dv);
      region.vertices.push_back(v);
    }
    std::sort(region.vertices.begin(), region.vertices.end());
    double left = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double taken = moves.move(surface.vertices[i], mesh.position(surface.vertices[i]) + d[i]);
      left = std::max(left, (1 - taken) * d[i].norm());
    }
    return left;
  };

  for (int it = 0; it < s.iterations; ++it) {
    input.progress.checkpoint();
    input.progress.report(double(it) / s.iterations, "projection step " + std::to_string(it + 1));
    step(s.inverse ? inverseDisplacements(mesh, surface, surfacePoints, s) : forwardDisplacements());
    if (s.smoothPasses > 0) {
      input.progress.checkpoint();
      try {
        smooth.run(OperatorInput{smoothing, region, input.dag, input.progress, input.state}, tx);
      } catch (const Cancelled&) {
        throw;
      } catch (const KernelError&) {
        // No interior vertex could move (there are none, or all are held by the floor).
      }
    }
  }
  std::string label = "Project onto " + target.name + ": " + std::to_string(s.iterations) +
                      (s.iterations == 1 ? " step" : " steps");
  if (s.forwardFinish || !s.inverse) {
    // The last forward steps know how far each surface vertex is from the target and how
    // much of the way it went: what is left is how close the surface now is. A step the
    // line search shortened (an interior neighbour lagging behind) is tried again from
    // there, while that gains something.
    double left = std::numeric_limits<double>::infinity();
    for (int round = 0; round < kFinishRounds; ++round) {
      input.progress.checkpoint();
      const double now = step(forwardDisplacements());
      const bool stalled = now > 0.99 * left;
      left = now;
      if (left == 0 || stalled) break;
    }
    label += ", surface within " + distanceText(left);
  }
  if (moves.held() > 0) label += ", " + std::to_string(moves.held()) + " moves held by the quality floor";
  if (const std::size_t unpaired = holds.unpairedCurves(); unpaired > 0)
    label += ", " + std::to_string(unpaired) + " sharp curve" + (unpaired == 1 ? "" : "s") + " of " + target.name +
             " unpaired (feature-pair)";
  return {label};
}

std::optional<WorkEstimate> Project::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

void registerProjectOperators(Registry& registry) {
  registry.addOperator(std::make_unique<Project>());
  registry.addOperator(std::make_unique<PairFeature>());
  registry.addOperator(std::make_unique<UnpairFeature>());
}

}  // namespace hexforge::operators
