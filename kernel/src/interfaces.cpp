#include "hexforge/kernel/interfaces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "sorted_grid.hpp"

namespace hexforge::kernel {

namespace {

// Faces of two sides of an interface face each other; neighbouring boundary faces of one
// side point the same way or sideways.
constexpr double kFacingCosine = -0.5;

bool onBilinearQuad(const std::array<Vec3, 4>& q, const Vec3& p, double eps) {
  const auto uv = closestBilinearParameters(q, p);
  if (!uv) return false;
  const double slack = 1e-7;
  const auto [u, v] = *uv;
  if (u < -slack || u > 1 + slack || v < -slack || v > 1 + slack) return false;
  return (bilinearPoint(q, std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0)) - p).norm() <= eps;
}

double shortestEdge(const Mesh& mesh, const std::array<VertexId, 4>& q) {
  double shortest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) shortest = std::min(shortest, (mesh.position(q[k]) - mesh.position(q[(k + 1) % 4])).norm());
  return shortest;
}

// Does some corner of `face` carry an unpaired face of another hex that faces it?
bool onInterface(const Mesh& mesh, FaceRef face, const Vec3& normal) {
  for (VertexId c : mesh.faceVertices(face)) {
    bool found = false;
    mesh.forEachCorner(c, [&](HexId h, int corner) {
      if (found || h == face.hex) return;
      for (int f : hex::kCornerFaces[corner])
        if (mesh.isBoundaryFace({h, std::uint8_t(f)}) && faceNormal(mesh, {h, std::uint8_t(f)}).dot(normal) < kFacingCosine) {
          found = true;
          return;
        }
    });
    if (found) return true;
  }
  return false;
}

}  // namespace

QuadProbe::QuadProbe(const Mesh& mesh, FaceRef face) : ids(mesh.faceVertices(face)) {
  for (int k = 0; k < 4; ++k) q[k] = mesh.position(ids[k]);
  for (int k = 0; k < 4; ++k) longestEdge = std::max(longestEdge, (q[k] - q[(k + 1) % 4]).norm());
  eps = kCoincidenceRelative * longestEdge;
  lo = q[0], hi = q[0];
  for (const auto& p : q) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
}

bool QuadProbe::holds(const Vec3& p) const {
  if ((p.array() < lo.array() - eps).any() || (p.array() > hi.array() + eps).any()) return false;
  return onBilinearQuad(q, p, eps);
}

std::vector<FaceRef> facesLyingOn(const Mesh& mesh, FaceRef face) {
  const QuadProbe probe(mesh, face);
  const Vec3 normal = faceNormal(mesh, face);
  std::vector<FaceRef> out;
  std::unordered_set<HexId> seenHexes{face.hex};
  std::unordered_set<VertexId> seenVertices(probe.ids.begin(), probe.ids.end());
  std::vector<VertexId> frontier(probe.ids.begin(), probe.ids.end());
  while (!frontier.empty()) {
    const VertexId v = frontier.back();
    frontier.pop_back();
    mesh.forEachCorner(v, [&](HexId h, int) {
      if (!seenHexes.insert(h).second) return;
      for (int f = 0; f < hex::kFaces; ++f) {
        const FaceRef g{h, std::uint8_t(f)};
        if (!mesh.isBoundaryFace(g)) continue;
        const auto q = mesh.faceVertices(g);
        // The bounding box rejects most faces before any normal or Newton solve.
        if (!std::all_of(q.begin(), q.end(), [&](VertexId w) {
              const Vec3& p = mesh.position(w);
              return !((p.array() < probe.lo.array() - probe.eps).any() || (p.array() > probe.hi.array() + probe.eps).any());
            }))
          continue;
        if (!(faceNormal(mesh, g).dot(normal) < kFacingCosine)) continue;
        if (!std::all_of(q.begin(), q.end(), [&](VertexId w) { return probe.holds(mesh.position(w)); })) continue;
        out.push_back(g);
        for (VertexId w : q)
          if (seenVertices.insert(w).second) frontier.push_back(w);
      }
    });
  }
  std::sort(out.begin(), out.end(), [](FaceRef a, FaceRef b) { return packFace(a.hex, a.face) < packFace(b.hex, b.face); });
  return out;
}

std::vector<VertexId> verticesOnFace(const Mesh& mesh, FaceRef face) {
  const auto corners = mesh.faceVertices(face);
  std::vector<VertexId> out;
  // The first face lying on this one is met among the hexes at its corners, facing it:
  // without such a face there is nothing to find, and the walk (hash sets, the probe's
  // Newton solves) is skipped. Most faces asked about are plain surface.
  if (!onInterface(mesh, face, faceNormal(mesh, face))) return out;
  for (FaceRef g : facesLyingOn(mesh, face))
    for (VertexId w : mesh.faceVertices(g))
      if (std::find(corners.begin(), corners.end(), w) == corners.end()) out.push_back(w);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<VertexId> verticesOnSegment(const Mesh& mesh, VertexId a, VertexId b) {
  const Vec3 pa = mesh.position(a), pb = mesh.position(b);
  const Vec3 d = pb - pa;
  const double length2 = d.squaredNorm();
  if (!(length2 > 0)) return {};
  const double eps = kCoincidenceRelative * std::sqrt(length2), eps2 = eps * eps;
  const auto parameter = [&](VertexId w) { return (mesh.position(w) - pa).dot(d) / length2; };
  // Strictly between the ends (farther than eps from both) and within eps of the line.
  const auto onSegment = [&](VertexId w) {
    const Vec3 r = mesh.position(w) - pa;
    const double t = r.dot(d) / length2;
    if (!(t * t * length2 > eps2 && (1 - t) * (1 - t) * length2 > eps2 && t > 0 && t < 1)) return false;
    return (r - t * d).squaredNorm() <= eps2;
  };
  // A walk visits a handful of vertices: a small vector beats a hash set here.
  std::vector<VertexId> out, frontier{a, b};
  while (!frontier.empty()) {
    const VertexId v = frontier.back();
    frontier.pop_back();
    mesh.forEachCorner(v, [&](HexId h, int corner) {
      for (int n : hex::kCornerFrame[corner]) {
        const VertexId w = mesh.vertices(h)[n];
        if (w == a || w == b || std::find(out.begin(), out.end(), w) != out.end() || !onSegment(w)) continue;
        out.push_back(w);
        frontier.push_back(w);
      }
    });
  }
  std::sort(out.begin(), out.end(), [&](VertexId x, VertexId y) {
    const double tx = parameter(x), ty = parameter(y);
    return tx != ty ? tx < ty : x < y;
  });
  return out;
}

std::vector<VertexId> verticesInBox(const Mesh& mesh, std::span<const VertexId> seeds, const Vec3& lo, const Vec3& hi) {
  const auto inside = [&](VertexId v) {
    const Vec3& p = mesh.position(v);
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  };
  std::vector<VertexId> out;
  std::unordered_set<VertexId> seen;
  for (VertexId s : seeds)
    if (mesh.isVertexLive(s) && inside(s) && seen.insert(s).second) out.push_back(s);
  std::vector<VertexId> frontier = out;
  while (!frontier.empty()) {
    const VertexId v = frontier.back();
    frontier.pop_back();
    mesh.forEachCorner(v, [&](HexId h, int corner) {
      for (int n : hex::kCornerFrame[corner]) {
        const VertexId w = mesh.vertices(h)[n];
        if (!inside(w) || !seen.insert(w).second) continue;
        out.push_back(w);
        frontier.push_back(w);
      }
    });
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<FaceRef> interfaceFaces(const Mesh& mesh) {
  std::vector<FaceRef> out;
  FaceRef last;
  for (const HangingVertex& h : findHangingVertexFaces(mesh)) {
    if (h.face == last) continue;
    last = h.face;
    const auto fine = facesLyingOn(mesh, h.face);
    if (fine.empty()) continue;  // a vertex touching the face from outside: not an interface
    out.push_back(h.face);
    out.insert(out.end(), fine.begin(), fine.end());
  }
  std::sort(out.begin(), out.end(), [](FaceRef a, FaceRef b) { return packFace(a.hex, a.face) < packFace(b.hex, b.face); });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<CoincidentPair> findCoincidentVertices(const Mesh& mesh) {
  const auto faces = mesh.boundaryFaces();
  if (faces.empty()) return {};
  // Per boundary vertex: its shortest boundary edge (the local feature length).
  std::vector<double> feature(mesh.vertexCount(), -1);
  double edgeSum = 0;
  for (FaceRef f : faces) {
    const auto q = mesh.faceVertices(f);
    for (int k = 0; k < 4; ++k) {
      const double l = (mesh.position(q[k]) - mesh.position(q[(k + 1) % 4])).norm();
      edgeSum += l;
      for (VertexId v : {q[k], q[(k + 1) % 4]}) feature[v] = feature[v] < 0 ? l : std::min(feature[v], l);
    }
  }
  const double cell = edgeSum / (4.0 * double(faces.size()));
  if (!(cell > 0) || !std::isfinite(cell)) return {};
  detail::SortedGrid grid(cell);
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (feature[v] >= 0 && mesh.position(v).allFinite()) grid.add(mesh.position(v), v);
  grid.build();

  std::vector<CoincidentPair> out;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (feature[v] < 0 || !mesh.position(v).allFinite()) continue;
    const Vec3& p = mesh.position(v);
    const double tol = kCoincidenceRelative * feature[v];
    grid.forEachIn(p - Vec3::Constant(tol), p + Vec3::Constant(tol), [&](VertexId w) {
      if (w > v && (mesh.position(w) - p).norm() <= kCoincidenceRelative * std::min(feature[v], feature[w]))
        out.push_back({v, w});
    });
  }
  std::sort(out.begin(), out.end(), [](const CoincidentPair& x, const CoincidentPair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return out;
}

std::vector<CoincidentPair> coincidentVerticesAround(const Mesh& mesh, std::span<const HexId> hexes) {
  std::vector<CoincidentPair> out;
  for (HexId h : hexes) {
    if (!mesh.isLive(h)) continue;
    for (int f = 0; f < hex::kFaces; ++f) {
      const FaceRef face{h, std::uint8_t(f)};
      if (!mesh.isBoundaryFace(face)) continue;
      const auto corners = mesh.faceVertices(face);
      const double tol = kCoincidenceRelative * shortestEdge(mesh, corners);
      for (VertexId w : verticesOnFace(mesh, face))
        for (VertexId c : corners)
          if ((mesh.position(w) - mesh.position(c)).norm() <= tol) out.push_back({std::min(w, c), std::max(w, c)});
    }
  }
  std::sort(out.begin(), out.end(), [](const CoincidentPair& x, const CoincidentPair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace hexforge::kernel
