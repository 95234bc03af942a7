#include "hexforge/kernel/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/interfaces.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"
#include "sorted_grid.hpp"
#include "union_find.hpp"

namespace hexforge::kernel {

namespace {

struct EdgeEnd {
  VertexId other;
  bool boundary;
};

bool isSingular(int valence, bool boundary) { return boundary ? valence != 2 : valence != 4; }

// The face across `edge` (two vertices of face `start`) that shares no hex with `start`,
// when the edge is a regular interior edge (four hexes around it); else invalid.
// Walks around the edge through the face adjacency.
FaceRef oppositeAcrossEdge(const Mesh& mesh, FaceRef start, VertexId a, VertexId b) {
  auto otherFaceAtEdge = [&](HexId h, int incoming) {
    const int e = hex::kEdgeIndex[mesh.cornerOf(h, a)][mesh.cornerOf(h, b)];
    const auto& faces = hex::kEdgeFaces[e];
    return faces[0] == incoming ? faces[1] : faces[0];
  };
  FaceRef crossing = mesh.neighbor(start);  // now in the second hex
  FaceRef candidate;
  for (int hexesSeen = 2; hexesSeen <= 5; ++hexesSeen) {
    const int out = otherFaceAtEdge(crossing.hex, crossing.face);
    if (hexesSeen == 3) candidate = {crossing.hex, std::uint8_t(out)};
    const FaceRef next = mesh.neighbor({crossing.hex, std::uint8_t(out)});
    if (!next.valid()) return {};  // boundary edge
    if (next.hex == start.hex) return hexesSeen == 4 ? candidate : FaceRef{};
    crossing = next;
  }
  return {};  // more than four hexes
}

}  // namespace

std::vector<VertexId> verticesHangingOn(const Mesh& mesh, FaceRef face) {
  // On the face itself: the finer faces lying on it; on its edges: what lies on each edge,
  // which also catches a refined neighbour beside the face (its faces do not lie on it).
  std::vector<VertexId> out = verticesOnFace(mesh, face);
  const auto q = mesh.faceVertices(face);
  for (int k = 0; k < 4; ++k)
    for (VertexId v : verticesOnSegment(mesh, q[k], q[(k + 1) % 4])) out.push_back(v);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

struct Region {
  Vec3 lo, hi;
  bool holds(const Vec3& p) const { return !((p.array() < lo.array()).any() || (p.array() > hi.array()).any()); }
};

// The box within which a quad's probe (QuadProbe::holds) finds points.
Region boxOf(const Mesh& mesh, FaceRef f) {
  const QuadProbe probe(mesh, f);
  const Vec3 eps = Vec3::Constant(probe.eps);
  return {probe.lo - eps, probe.hi + eps};
}

// fn(face, vertex) for every vertex hanging on a boundary quad: a sorted spatial grid of
// the boundary vertices, each quad probing the cells its box touches. With a region,
// only the quads whose box meets it probe, and only the vertices within their reach
// are bucketed (a hanging vertex lies on its quad); the cell size stays that of the
// whole boundary, so both scans decide alike.
template <class Fn>
void scanHangingVertices(const Mesh& mesh, Fn&& fn, const std::optional<Region>& region = std::nullopt) {
  const auto faces = mesh.boundaryFaces();
  if (faces.empty()) return;
  std::vector<FaceRef> near;
  std::optional<Region> reach;
  if (region) {
    for (FaceRef f : faces) {
      const Region box = boxOf(mesh, f);
      if ((box.hi.array() < region->lo.array()).any() || (box.lo.array() > region->hi.array()).any()) continue;
      near.push_back(f);
      reach = reach ? Region{reach->lo.cwiseMin(box.lo), reach->hi.cwiseMax(box.hi)} : box;
    }
    if (near.empty()) return;
  }
  const std::vector<FaceRef>& probed = region ? near : faces;
  std::vector<std::uint8_t> isCandidate(mesh.vertexCount(), 0);
  double edgeSum = 0;
  for (FaceRef f : faces) {
    const auto q = mesh.faceVertices(f);
    for (int k = 0; k < 4; ++k) {
      isCandidate[q[k]] = 1;
      edgeSum += (mesh.position(q[k]) - mesh.position(q[(k + 1) % 4])).norm();
    }
  }
  const double cell = edgeSum / (4.0 * faces.size());
  if (!(cell > 0) || !std::isfinite(cell)) return;
  detail::SortedGrid grid(cell);
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (isCandidate[v] && (!reach || reach->holds(mesh.position(v)))) grid.add(mesh.position(v), v);
  grid.build();
  for (FaceRef f : probed) {
    const QuadProbe probe(mesh, f);
    grid.forEachIn(probe.lo - Vec3::Constant(probe.eps), probe.hi + Vec3::Constant(probe.eps), [&](VertexId v) {
      if (!probe.isCorner(v) && probe.holds(mesh.position(v))) fn(f, v);
    });
  }
}

}  // namespace

std::vector<VertexId> findHangingVertices(const Mesh& mesh) {
  std::vector<std::uint8_t> hanging(mesh.vertexCount(), 0);
  scanHangingVertices(mesh, [&](FaceRef, VertexId v) { hanging[v] = 1; });
  std::vector<VertexId> out;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (hanging[v]) out.push_back(v);
  return out;
}

std::vector<HangingVertex> findHangingVertexFaces(const Mesh& mesh) {
  std::vector<HangingVertex> out;
  scanHangingVertices(mesh, [&](FaceRef f, VertexId v) { out.push_back({v, f}); });
  return out;
}

std::vector<HangingVertex> findHangingVertexFaces(const Mesh& mesh, const Vec3& lo, const Vec3& hi) {
  std::vector<HangingVertex> out;
  scanHangingVertices(mesh, [&](FaceRef f, VertexId v) { out.push_back({v, f}); }, Region{lo, hi});
  return out;
}

QualitySummary computeQualitySummary(const Mesh& mesh) {
  QualitySummary q;
  q.hexes = mesh.liveHexCount();
  if (q.hexes == 0) return q;
  q.sjMin = std::numeric_limits<double>::infinity();
  q.sjMax = -std::numeric_limits<double>::infinity();
  double sjSum = 0;
  for (HexId h = 0; h < mesh.hexCount(); ++h) {
    if (!mesh.isLive(h)) continue;
    const auto corners = mesh.cornerPositions(h);
    const double sj = scaledJacobian(corners);
    if (std::isfinite(sj)) {
      q.sjMin = std::min(q.sjMin, sj);
      q.sjMax = std::max(q.sjMax, sj);
      sjSum += sj;
    } else {
      ++q.degenerateHexes;
    }
    const auto det = cornerDeterminants(corners);
    if (std::any_of(det.begin(), det.end(), [](double d) { return !(d > 0); })) ++q.invertedHexes;
    for (int f = 0; f < 6; ++f) q.boundaryFaces += mesh.isBoundaryFace({h, std::uint8_t(f)});
  }
  const std::size_t measured = q.hexes - q.degenerateHexes;
  q.sjAvg = measured ? sjSum / double(measured) : std::numeric_limits<double>::quiet_NaN();
  if (!measured) q.sjMin = q.sjMax = std::numeric_limits<double>::quiet_NaN();
  q.hangingVertices = findHangingVertices(mesh);
  return q;
}

MeshStatistics computeStatistics(const Mesh& mesh, const BuildReport* report) {
  MeshStatistics s;
  s.hexes = mesh.liveHexCount();
  s.vertices = mesh.liveVertexCount();
  if (report) s.nonManifoldFaces = report->overfullQuads;
  if (s.hexes == 0) return s;

  // ---- quality, boundary faces, hanging vertices: what the window's status bar shows
  const QualitySummary quality = computeQualitySummary(mesh);
  s.sjMin = quality.sjMin, s.sjMax = quality.sjMax, s.sjAvg = quality.sjAvg;
  s.degenerateHexes = quality.degenerateHexes;
  s.invertedHexes = quality.invertedHexes;
  s.boundaryFaces = quality.boundaryFaces;
  s.hangingVertices = quality.hangingVertices.size();
  s.faces = (6 * s.hexes + s.boundaryFaces) / 2;

  // ---- solid and surface connectivity
  detail::UnionFind solid(mesh.vertexCount()), surface(mesh.vertexCount());
  for (HexId h = 0; h < mesh.hexCount(); ++h) {
    if (!mesh.isLive(h)) continue;
    const auto& hv = mesh.vertices(h);
    for (int c = 1; c < 8; ++c) solid.unite(hv[0], hv[c]);
    for (int f = 0; f < 6; ++f) {
      if (!mesh.isBoundaryFace({h, std::uint8_t(f)})) continue;
      const auto q = mesh.faceVertices({h, std::uint8_t(f)});
      for (int k = 1; k < 4; ++k) surface.unite(q[0], q[k]);
    }
  }

  // ---- edges, valences, singularities: each vertex looks at its own edges
  std::vector<std::uint8_t> onBoundary(mesh.vertexCount(), 0);
  std::vector<std::size_t> boundaryEdgesAtRoot(mesh.vertexCount(), 0);
  std::vector<bool> valenceSeen;
  std::vector<std::pair<VertexId, VertexId>> singularEdges;
  std::vector<EdgeEnd> ends;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (!mesh.isVertexLive(v)) continue;
    ends.clear();
    mesh.forEachCorner(v, [&](HexId h, int c) {
      for (int n : hex::kCornerFrame[c]) {
        const auto& ef = hex::kEdgeFaces[hex::kEdgeIndex[c][n]];
        const bool boundary =
            mesh.isBoundaryFace({h, std::uint8_t(ef[0])}) || mesh.isBoundaryFace({h, std::uint8_t(ef[1])});
        ends.push_back({mesh.vertices(h)[n], boundary});
      }
    });
    std::sort(ends.begin(), ends.end(), [](const EdgeEnd& x, const EdgeEnd& y) { return x.other < y.other; });
    int singularHere = 0;
    for (std::size_t i = 0; i < ends.size();) {
      std::size_t j = i;
      bool boundary = false;
      for (; j < ends.size() && ends[j].other == ends[i].other; ++j) boundary = boundary || ends[j].boundary;
      const int valence = int(j - i);
      const bool singular = isSingular(valence, boundary);
      if (boundary) onBoundary[v] = 1;
      singularHere += singular;
      const VertexId w = ends[i].other;
      if (w > v) {
        ++s.edges;
        if (std::size_t(valence) >= valenceSeen.size()) valenceSeen.resize(valence + 1, false);
        valenceSeen[valence] = true;
        if (singular) {
          ++s.singularEdges;
          if (boundary) ++s.singularBoundaryEdges;
          singularEdges.push_back({v, w});
        }
        if (boundary) ++boundaryEdgesAtRoot[surface.find(v)];
      }
      i = j;
    }
    if (singularHere != 0 && singularHere != 2) ++s.singularVertices;
  }
  for (std::size_t k = 0; k < valenceSeen.size(); ++k)
    if (valenceSeen[k]) s.edgeValences.push_back(int(k));

  // ---- components, boundary components, genus
  std::map<std::uint32_t, BoundaryComponent> surfaces;  // by root: ascending = deterministic order
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (!mesh.isVertexLive(v)) continue;
    if (solid.find(v) == v) ++s.components;
    if (onBoundary[v]) {
      auto& bc = surfaces[surface.find(v)];
      ++bc.vertices;
    }
  }
  for (FaceRef f : mesh.boundaryFaces()) ++surfaces[surface.find(mesh.faceVertices(f)[0])].faces;
  for (auto& [root, bc] : surfaces) {
    bc.edges = boundaryEdgesAtRoot[root];
    const long chi = long(bc.vertices) - long(bc.edges) + long(bc.faces);
    bc.genus = (2 - chi) / 2;
    s.boundaryComponents.push_back(bc);
  }
  s.cavities = s.boundaryComponents.size() > s.components ? s.boundaryComponents.size() - s.components : 0;
  s.eulerCharacteristic = long(s.vertices) - long(s.edges) + long(s.faces) - long(s.hexes);
  s.genus = 1 - s.eulerCharacteristic;

  // ---- blocks: sheets of faces grown from the singular edges split the hexes
  std::vector<std::uint8_t> separator(mesh.hexCount() * 6, 0);
  std::vector<FaceRef> queue;
  auto mark = [&](FaceRef f) {
    const FaceRef other = mesh.neighbor(f);
    if (!other.valid() || separator[packFace(f.hex, f.face)]) return;
    separator[packFace(f.hex, f.face)] = separator[packFace(other.hex, other.face)] = 1;
    queue.push_back(f);
  };
  for (auto [a, b] : singularEdges)
    for (HexId h : mesh.hexesAroundEdge(a, b)) {
      const int e = hex::kEdgeIndex[mesh.cornerOf(h, a)][mesh.cornerOf(h, b)];
      for (int f : hex::kEdgeFaces[e]) mark({h, std::uint8_t(f)});
    }
  while (!queue.empty()) {
    const FaceRef f = queue.back();
    queue.pop_back();
    const auto q = mesh.faceVertices(f);
    for (int k = 0; k < 4; ++k) {
      const FaceRef next = oppositeAcrossEdge(mesh, f, q[k], q[(k + 1) % 4]);
      if (next.valid()) mark(next);
    }
  }
  detail::UnionFind blocks(mesh.hexCount());
  for (HexId h = 0; h < mesh.hexCount(); ++h) {
    if (!mesh.isLive(h)) continue;
    for (int f = 0; f < 6; ++f) {
      const FaceRef other = mesh.neighbor({h, std::uint8_t(f)});
      if (other.valid() && !separator[packFace(h, f)]) blocks.unite(h, other.hex);
    }
  }
  for (HexId h = 0; h < mesh.hexCount(); ++h)
    if (mesh.isLive(h) && blocks.find(h) == h) ++s.blocks;

  s.coincidentVertexPairs = findCoincidentVertices(mesh).size();
  if (s.hangingVertices || s.coincidentVertexPairs || s.nonManifoldFaces) {
    s.genusUndefined = std::to_string(s.hangingVertices) + " hanging vertices, " + std::to_string(s.coincidentVertexPairs) +
                       " coincident vertex pairs, " + std::to_string(s.nonManifoldFaces) +
                       " non-manifold faces: the faces of a non-conforming interface count as boundary, so the "
                       "topology is that of a cracked solid (make it conforming first)";
  }
  return s;
}

}  // namespace hexforge::kernel
