#include "hexforge/kernel/invariants.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <string>

#include "hexforge/kernel/delta.hpp"
#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/kernel/interfaces.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"
#include "sorted_grid.hpp"

namespace hexforge::kernel {

namespace {

std::string hexName(HexId h) { return "hex " + std::to_string(h); }

// Neighbouring hexes see a shared quad with opposite winding.
bool windsOpposite(const std::array<VertexId, 4>& a, const std::array<VertexId, 4>& b) {
  for (int i = 0; i < 4; ++i)
    if (b[i] == a[0]) return b[(i + 1) % 4] == a[3];
  return false;
}

void checkJacobian(const Mesh& mesh, HexId h, std::vector<std::string>& out) {
  const auto det = cornerDeterminants(mesh.cornerPositions(h));
  for (int c = 0; c < 8; ++c)
    if (!(det[c] > 0)) {
      out.push_back(hexName(h) + ": corner " + std::to_string(c) + " (vertex " +
                    std::to_string(mesh.vertices(h)[c]) + ") has non-positive Jacobian " + std::to_string(det[c]));
      return;
    }
}

std::string coincidenceText(const Mesh& mesh, const CoincidentPair& p) {
  const Vec3& x = mesh.position(p.a);
  char where[96];
  std::snprintf(where, sizeof where, "(%.9g, %.9g, %.9g)", x.x(), x.y(), x.z());
  return "vertices " + std::to_string(p.a) + " and " + std::to_string(p.b) + " are distinct but at the same place " +
         where + ": the mesh is cracked there (the hexes on either side do not share that point)";
}

// New vertices placed where the hexes around the removed ones already have a vertex: an
// operator that replaced hexes (a refinement) and did not reuse a point of their
// surroundings cracked the mesh there, even where no vertex is shared to walk from.
std::vector<CoincidentPair> newVerticesOnSurroundings(const Mesh& mesh, const Delta& d) {
  if (d.killedHexes.empty() || d.addedVertices.empty()) return {};
  // The surroundings: pre-existing live hexes at a vertex of a removed hex.
  double edgeSum = 0, shortest = std::numeric_limits<double>::infinity();
  std::vector<VertexId> killedCorners;
  killedCorners.reserve(8 * d.killedHexes.size());
  for (HexId k : d.killedHexes) {
    const auto p = mesh.cornerPositions(k);
    for (const auto& e : hex::kEdgeCorners) {
      const double l = (p[e[0]] - p[e[1]]).norm();
      edgeSum += l, shortest = std::min(shortest, l);
    }
    for (VertexId v : mesh.vertices(k)) killedCorners.push_back(v);
  }
  std::vector<HexId> sorted = mesh.hexesAroundVertices(killedCorners);
  std::erase_if(sorted, [&](HexId h) { return h >= d.firstHex; });
  if (sorted.empty()) return {};
  const double cell = edgeSum / (12.0 * double(d.killedHexes.size()));
  const double tol = kCoincidenceRelative * shortest;
  if (!(cell > 0) || !std::isfinite(cell)) return {};
  std::vector<VertexId> surroundings;
  surroundings.reserve(8 * sorted.size());
  for (HexId h : sorted)
    for (VertexId v : mesh.vertices(h)) surroundings.push_back(v);
  std::sort(surroundings.begin(), surroundings.end());
  surroundings.erase(std::unique(surroundings.begin(), surroundings.end()), surroundings.end());
  detail::SortedGrid grid(cell);
  for (VertexId v : surroundings) grid.add(mesh.position(v), v);
  grid.build();
  std::vector<CoincidentPair> out;
  for (std::size_t i = 0; i < d.addedVertices.size(); ++i) {
    const VertexId a = VertexId(d.firstVertex + i);
    if (!mesh.isVertexLive(a)) continue;
    const Vec3& p = mesh.position(a);
    grid.forEachIn(p - Vec3::Constant(tol), p + Vec3::Constant(tol), [&](VertexId w) {
      if (w != a && (mesh.position(w) - p).norm() <= tol) out.push_back({std::min(a, w), std::max(a, w)});
    });
  }
  return out;
}

}  // namespace

void checkHex(const Mesh& mesh, HexId h, const InvariantOptions& options, std::vector<std::string>& out) {
  const auto& hv = mesh.vertices(h);
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      if (hv[i] == hv[j]) {
        out.push_back(hexName(h) + ": vertex " + std::to_string(hv[i]) + " used twice");
        return;
      }
  // A duplicate would also fail the winding check; name the real problem first.
  auto sorted = hv;
  std::sort(sorted.begin(), sorted.end());
  bool duplicate = false;
  mesh.forEachCorner(hv[0], [&](HexId other, int) {
    if (other == h || duplicate) return;
    auto s = mesh.vertices(other);
    // Cheap reject before sorting: a duplicate also has the corner opposite hv[0].
    if (std::find(s.begin(), s.end(), hv[6]) == s.end()) return;
    std::sort(s.begin(), s.end());
    if (s == sorted) {
      out.push_back(hexName(h) + ": same vertices as hex " + std::to_string(other));
      duplicate = true;
    }
  });
  if (duplicate) return;
  if (options.requirePositiveJacobian) checkJacobian(mesh, h, out);
  for (int f = 0; f < 6; ++f) {
    const FaceRef other = mesh.neighbor({h, std::uint8_t(f)});
    if (!other.valid()) continue;
    if (!windsOpposite(mesh.faceVertices({h, std::uint8_t(f)}), mesh.faceVertices(other)))
      out.push_back(hexName(h) + ": face " + std::to_string(f) + " has the same winding as face " +
                    std::to_string(other.face) + " of hex " + std::to_string(other.hex) +
                    " (inconsistent orientation)");
  }
}

std::vector<std::string> checkDelta(const Mesh& mesh, const Delta& d, InvariantOptions options) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < d.bornHexes.size(); ++i) {
    const HexId h = HexId(d.firstHex + i);
    if (mesh.isLive(h)) checkHex(mesh, h, options, out);
  }
  std::vector<VertexId> moved;
  reserveHuge(moved, d.moves.size());
  for (const auto& m : d.moves) moved.push_back(m.vertex);
  const std::vector<HexId> aroundMoves = mesh.hexesAroundVertices(moved);
  if (options.requirePositiveJacobian)
    for (HexId h : aroundMoves)
      if (h < d.firstHex) checkJacobian(mesh, h, out);
  for (std::size_t i = 0; i < d.addedVertices.size(); ++i) {
    const VertexId v = VertexId(d.firstVertex + i);
    if (!mesh.isVertexLive(v)) out.push_back("vertex " + std::to_string(v) + " was added but no live hex uses it");
  }
  if (options.rejectCoincidentVertices) {
    // The hexes around the moves, then those born (all ids above the old ones): ascending.
    // Without births, the hexes around the moves are all old ones.
    std::vector<CoincidentPair> pairs;
    if (d.bornHexes.empty()) {
      pairs = coincidentVerticesAround(mesh, aroundMoves);
    } else {
      std::vector<HexId> touched;
      reserveHuge(touched, aroundMoves.size() + d.bornHexes.size());
      for (HexId h : aroundMoves)
        if (h < d.firstHex) touched.push_back(h);
      for (std::size_t i = 0; i < d.bornHexes.size(); ++i)
        if (d.bornLive[i]) touched.push_back(HexId(d.firstHex + i));
      pairs = coincidentVerticesAround(mesh, touched);
    }
    for (const CoincidentPair& p : newVerticesOnSurroundings(mesh, d)) pairs.push_back(p);
    std::sort(pairs.begin(), pairs.end(), [](const CoincidentPair& x, const CoincidentPair& y) {
      return x.a != y.a ? x.a < y.a : x.b < y.b;
    });
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (const CoincidentPair& p : pairs) out.push_back(coincidenceText(mesh, p));
  }
  return out;
}

std::vector<std::string> checkInvariants(const Mesh& mesh, InvariantOptions options) {
  std::vector<std::string> out;
  // Recompute adjacency from scratch and compare with the incremental tables.
  std::map<std::array<VertexId, 4>, std::vector<FaceRef>> quads;
  std::vector<std::vector<std::uint32_t>> stars(mesh.vertexCount());
  std::size_t live = 0;
  for (HexId h = 0; h < mesh.hexCount(); ++h) {
    if (!mesh.isLive(h)) {
      for (int f = 0; f < 6; ++f)
        if (!mesh.isBoundaryFace({h, std::uint8_t(f)})) out.push_back(hexName(h) + ": dead but still has neighbours");
      continue;
    }
    ++live;
    checkHex(mesh, h, options, out);
    for (int f = 0; f < 6; ++f) {
      auto q = mesh.faceVertices({h, std::uint8_t(f)});
      std::sort(q.begin(), q.end());
      quads[q].push_back({h, std::uint8_t(f)});
    }
    for (int c = 0; c < 8; ++c) stars[mesh.vertices(h)[c]].push_back(h * 8u + c);
  }
  if (live != mesh.liveHexCount()) out.push_back("live hex counter is " + std::to_string(mesh.liveHexCount()) +
                                                 ", there are " + std::to_string(live));
  for (const auto& [q, faces] : quads) {
    if (faces.size() > 2) {
      out.push_back("face (" + std::to_string(q[0]) + "," + std::to_string(q[1]) + "," + std::to_string(q[2]) + "," +
                    std::to_string(q[3]) + ") is shared by " + std::to_string(faces.size()) + " hexes");
      continue;
    }
    const FaceRef expect0 = faces.size() == 2 ? faces[1] : FaceRef{};
    const FaceRef expect1 = faces.size() == 2 ? faces[0] : FaceRef{};
    if (!(mesh.neighbor(faces[0]) == expect0) || (faces.size() == 2 && !(mesh.neighbor(faces[1]) == expect1)))
      out.push_back(hexName(faces[0].hex) + ": face " + std::to_string(faces[0].face) +
                    " adjacency disagrees with a rebuild");
  }
  std::size_t used = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    std::vector<std::uint32_t> incremental;
    mesh.forEachCorner(v, [&](HexId h, int c) { incremental.push_back(h * 8u + c); });
    if (incremental != stars[v]) out.push_back("vertex " + std::to_string(v) + ": hex incidence disagrees with a rebuild");
    if (!stars[v].empty()) ++used;
    if (mesh.isVertexLive(v) != !stars[v].empty()) out.push_back("vertex " + std::to_string(v) + ": wrong liveness");
  }
  if (used != mesh.liveVertexCount()) out.push_back("live vertex counter is " + std::to_string(mesh.liveVertexCount()) +
                                                    ", there are " + std::to_string(used));
  if (options.rejectCoincidentVertices)
    for (const CoincidentPair& p : findCoincidentVertices(mesh)) out.push_back(coincidenceText(mesh, p));
  return out;
}

}  // namespace hexforge::kernel
