#include "hexforge/kernel/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"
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

// Vertices of the boundary, for the spatial hash of the hanging-vertex search.
struct CellKey {
  std::int64_t x, y, z;
  friend auto operator<=>(const CellKey&, const CellKey&) = default;
};

// Is p on the closed quad (interior or edges) within eps?
bool onBilinearQuad(const std::array<Vec3, 4>& q, const Vec3& p, double eps) {
  const auto uv = closestBilinearParameters(q, p);
  if (!uv) return false;
  const double slack = 1e-7;
  const auto [u, v] = *uv;
  if (u < -slack || u > 1 + slack || v < -slack || v > 1 + slack) return false;
  return (bilinearPoint(q, std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0)) - p).norm() <= eps;
}

// One boundary quad ready for "does this point lie on it": its corners, bounding box and
// tolerance (a millionth of its longest edge). Shared by the whole-mesh search and the
// one-face test so both decide alike.
struct QuadProbe {
  std::array<VertexId, 4> ids;
  std::array<Vec3, 4> q;
  Vec3 lo, hi;
  double eps = 0;

  QuadProbe(const Mesh& mesh, FaceRef face) : ids(mesh.faceVertices(face)) {
    double size = 0;
    for (int k = 0; k < 4; ++k) q[k] = mesh.position(ids[k]);
    for (int k = 0; k < 4; ++k) size = std::max(size, (q[k] - q[(k + 1) % 4]).norm());
    eps = 1e-6 * size;
    lo = q[0], hi = q[0];
    for (const auto& p : q) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  bool isCorner(VertexId v) const { return v == ids[0] || v == ids[1] || v == ids[2] || v == ids[3]; }
  bool holds(const Vec3& p) const {
    if ((p.array() < lo.array() - eps).any() || (p.array() > hi.array() + eps).any()) return false;
    return onBilinearQuad(q, p, eps);
  }
};

}  // namespace

std::vector<VertexId> verticesHangingOn(const Mesh& mesh, FaceRef face) {
  const QuadProbe probe(mesh, face);
  std::vector<VertexId> out;
  for (VertexId corner : probe.ids)
    mesh.forEachCorner(corner, [&](HexId h, int) {
      if (h == face.hex) return;
      for (VertexId v : mesh.vertices(h))
        if (!probe.isCorner(v) && probe.holds(mesh.position(v)) && std::find(out.begin(), out.end(), v) == out.end())
          out.push_back(v);
    });
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<VertexId> findHangingVertices(const Mesh& mesh) {
  const auto faces = mesh.boundaryFaces();
  if (faces.empty()) return {};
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
  if (!(cell > 0)) return {};
  auto keyOf = [cell](const Vec3& p) {
    return CellKey{std::int64_t(std::floor(p.x() / cell)), std::int64_t(std::floor(p.y() / cell)),
                   std::int64_t(std::floor(p.z() / cell))};
  };
  // Sorted (cell, vertex) pairs: deterministic and compact, no hash map.
  std::vector<std::pair<CellKey, VertexId>> grid;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (isCandidate[v]) grid.push_back({keyOf(mesh.position(v)), v});
  std::sort(grid.begin(), grid.end());

  std::vector<std::uint8_t> hanging(mesh.vertexCount(), 0);
  for (FaceRef f : faces) {
    const QuadProbe probe(mesh, f);
    const CellKey a = keyOf(probe.lo - Vec3::Constant(probe.eps)), b = keyOf(probe.hi + Vec3::Constant(probe.eps));
    for (std::int64_t x = a.x; x <= b.x; ++x)
      for (std::int64_t y = a.y; y <= b.y; ++y) {
        // Cells with the same (x, y) are contiguous in z: one range per column.
        auto it = std::lower_bound(grid.begin(), grid.end(), std::pair<CellKey, VertexId>{{x, y, a.z}, 0});
        for (; it != grid.end() && it->first.x == x && it->first.y == y && it->first.z <= b.z; ++it) {
          const VertexId v = it->second;
          if (hanging[v] || probe.isCorner(v)) continue;
          if (probe.holds(mesh.position(v))) hanging[v] = 1;
        }
      }
  }
  std::vector<VertexId> out;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (hanging[v]) out.push_back(v);
  return out;
}

MeshStatistics computeStatistics(const Mesh& mesh, const BuildReport* report) {
  MeshStatistics s;
  s.hexes = mesh.liveHexCount();
  s.vertices = mesh.liveVertexCount();
  if (report) s.nonManifoldFaces = report->overfullQuads;
  if (s.hexes == 0) return s;

  // ---- quality and boundary faces
  s.sjMin = std::numeric_limits<double>::infinity();
  s.sjMax = -std::numeric_limits<double>::infinity();
  double sjSum = 0;
  detail::UnionFind solid(mesh.vertexCount()), surface(mesh.vertexCount());
  for (HexId h = 0; h < mesh.hexCount(); ++h) {
    if (!mesh.isLive(h)) continue;
    const auto corners = mesh.cornerPositions(h);
    const double sj = scaledJacobian(corners);
    s.sjMin = std::min(s.sjMin, sj);
    s.sjMax = std::max(s.sjMax, sj);
    sjSum += sj;
    const auto det = cornerDeterminants(corners);
    if (std::any_of(det.begin(), det.end(), [](double d) { return !(d > 0); })) ++s.invertedHexes;
    const auto& hv = mesh.vertices(h);
    for (int c = 1; c < 8; ++c) solid.unite(hv[0], hv[c]);
    for (int f = 0; f < 6; ++f) {
      if (!mesh.isBoundaryFace({h, std::uint8_t(f)})) continue;
      ++s.boundaryFaces;
      const auto q = mesh.faceVertices({h, std::uint8_t(f)});
      for (int k = 1; k < 4; ++k) surface.unite(q[0], q[k]);
    }
  }
  s.sjAvg = sjSum / double(s.hexes);
  s.faces = (6 * s.hexes + s.boundaryFaces) / 2;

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

  s.hangingVertices = findHangingVertices(mesh).size();
  return s;
}

}  // namespace hexforge::kernel
