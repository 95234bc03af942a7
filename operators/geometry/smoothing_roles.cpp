#include "geometry/smoothing_roles.hpp"

#include "common/interface_vertices.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/huge_pages.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

// Candidates per block: the unit of parallel work, fixed so that the joined result is the
// same whatever the number of threads.
constexpr std::size_t kBlock = 4096;

// True when a boundary face has v as a corner: one of the three faces at v's corner of a
// hex around it is on the boundary.
bool onBoundary(const Mesh& mesh, VertexId v) {
  bool found = false;
  mesh.forEachCorner(v, [&](HexId h, int c) {
    if (found) return;
    for (int f : hex::kCornerFaces[c])
      if (mesh.isBoundaryFace({h, std::uint8_t(f)})) {
        found = true;
        return;
      }
  });
  return found;
}

// The boundary faces at v, each with v's two neighbours along the quad.
struct BoundaryStar {
  std::vector<Vec3> normals;
  // Boundary edge (v, w) -> normals of the boundary faces sharing it.
  std::map<VertexId, std::vector<Vec3>> edges;
};

BoundaryStar boundaryStar(const Mesh& mesh, VertexId v) {
  BoundaryStar star;
  mesh.forEachCorner(v, [&](HexId h, int) {
    for (std::uint8_t f = 0; f < 6; ++f) {
      const FaceRef face{h, f};
      if (!mesh.isBoundaryFace(face)) continue;
      const auto q = mesh.faceVertices(face);
      const auto at = std::find(q.begin(), q.end(), v);
      if (at == q.end()) continue;
      const int k = int(at - q.begin());
      const Vec3 n = faceNormal(mesh, face);
      star.normals.push_back(n);
      star.edges[q[(k + 1) % 4]].push_back(n);
      star.edges[q[(k + 3) % 4]].push_back(n);
    }
  });
  return star;
}

// Below this (relative to the lengths involved) a star is planar and a crease straight:
// rounding, not shape.
constexpr double kFlat = 1e-12;

// One block's share of the result, slots and neighbour offsets relative to the block.
struct Part {
  SmoothingRoles r;
  void addInterior(VertexId v) {
    r.vertices.push_back(v);
    r.slots.push_back(SmoothingRoles::kInterior);
  }
  void addSurface(VertexId v, SmoothingRole role, const Vec3& direction, const std::vector<VertexId>& neighbours,
                  bool flat) {
    r.vertices.push_back(v);
    r.slots.push_back(std::uint32_t(r.surfaceRoles.size()));
    r.surfaceRoles.push_back(role);
    r.directions.push_back(direction);
    r.flat.push_back(flat ? 1 : 0);
    r.neighbourIds.insert(r.neighbourIds.end(), neighbours.begin(), neighbours.end());
    r.neighbourStart.push_back(std::uint32_t(r.neighbourIds.size()));
  }
};

// Every vertex of a non-conforming interface is on the boundary (a corner of an unpaired
// face): the interface is left out when the blocks are joined.
void rolesOfBlock(const Mesh& mesh, std::span<const VertexId> candidates, double cosSharp,
                  const SmoothingRolesOptions& options, Part& part) {
  part.r.neighbourStart.push_back(0);
  for (VertexId v : candidates) {
    if (!onBoundary(mesh, v)) {
      if (options.interior) part.addInterior(v);
      continue;
    }
    if (!options.surface) continue;
    const BoundaryStar star = boundaryStar(mesh, v);
    // Sharp edges: a dihedral angle past the threshold, or not two faces (non-manifold).
    std::vector<VertexId> creaseEnds, surfaceNeighbours;
    for (const auto& [w, normals] : star.edges) {
      surfaceNeighbours.push_back(w);
      if (normals.size() != 2 || normals[0].dot(normals[1]) < cosSharp) creaseEnds.push_back(w);
    }
    const Vec3& at = mesh.position(v);
    if (creaseEnds.empty()) {
      Vec3 n = Vec3::Zero();
      for (const Vec3& x : star.normals) n += x;
      const Vec3 direction = n.normalized();
      // Planar: every corner of the star's faces in the plane through v.
      bool flat = true;
      mesh.forEachCorner(v, [&](HexId h, int c) {
        for (int f : hex::kCornerFaces[c]) {
          if (!flat || !mesh.isBoundaryFace({h, std::uint8_t(f)})) continue;
          for (VertexId w : mesh.faceVertices({h, std::uint8_t(f)})) {
            const Vec3 d = mesh.position(w) - at;
            if (std::abs(d.dot(direction)) > kFlat * d.norm()) flat = false;
          }
        }
      });
      if (direction.allFinite()) part.addSurface(v, SmoothingRole::Surface, direction, surfaceNeighbours, flat);
    } else if (creaseEnds.size() == 2) {
      const Vec3 t = mesh.position(creaseEnds[1]) - mesh.position(creaseEnds[0]);
      const Vec3 a = mesh.position(creaseEnds[0]) - at, b = mesh.position(creaseEnds[1]) - at;
      const bool straight = a.cross(b).norm() <= kFlat * a.norm() * b.norm() && a.dot(b) < 0;
      if (t.norm() > 0) part.addSurface(v, SmoothingRole::Crease, t.normalized(), creaseEnds, straight);
    }
  }
}

}  // namespace

void edgeNeighbours(const Mesh& mesh, VertexId v, std::vector<VertexId>& out) {
  out.clear();
  mesh.forEachCorner(v, [&](HexId h, int c) {
    for (int n : hex::kCornerFrame[c]) out.push_back(mesh.vertices(h)[n]);
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

SmoothingRoles smoothingRoles(const Mesh& mesh, const std::vector<VertexId>& candidates,
                              const SmoothingRolesOptions& options) {
  // A non-conforming interface stays as it is: what hangs on a face, and its corners.
  // (One whole-boundary scan, while the blocks run.)
  std::vector<VertexId> pinned;
  const double cosSharp = std::cos(options.sharpAngleDegrees * std::numbers::pi / 180.0);
  const std::size_t blocks = (candidates.size() + kBlock - 1) / kBlock;
  std::vector<Part> parts(blocks);
  tbb::parallel_invoke([&] { pinned = interfaceVertices(mesh); },
                       [&] {
                         tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1),
                                           [&](const tbb::blocked_range<std::size_t>& range) {
                                             for (std::size_t b = range.begin(); b != range.end(); ++b) {
                                               const std::size_t first = b * kBlock;
                                               const std::size_t last = std::min(candidates.size(), first + kBlock);
                                               rolesOfBlock(mesh, std::span(candidates.data() + first, last - first),
                                                            cosSharp, options, parts[b]);
                                             }
                                           });
                       });

  // Joined in block order.
  SmoothingRoles out;
  std::size_t n = 0, surface = 0, neighbours = 0;
  for (const Part& p : parts)
    n += p.r.vertices.size(), surface += p.r.surfaceRoles.size(), neighbours += p.r.neighbourIds.size();
  reserveHuge(out.vertices, n);
  reserveHuge(out.slots, n);
  out.surfaceRoles.reserve(surface);
  out.directions.reserve(surface);
  out.flat.reserve(surface);
  out.neighbourStart.reserve(surface + 1);
  out.neighbourIds.reserve(neighbours);
  out.neighbourStart.push_back(0);
  for (Part& p : parts) {
    const std::uint32_t slotBase = std::uint32_t(out.surfaceRoles.size());
    const std::uint32_t base = std::uint32_t(out.neighbourIds.size());
    for (std::size_t i = 0; i < p.r.vertices.size(); ++i) {
      const std::uint32_t s = p.r.slots[i];
      if (s != SmoothingRoles::kInterior && std::binary_search(pinned.begin(), pinned.end(), p.r.vertices[i])) continue;
      out.vertices.push_back(p.r.vertices[i]);
      out.slots.push_back(s == SmoothingRoles::kInterior ? s : slotBase + s);
    }
    out.surfaceRoles.insert(out.surfaceRoles.end(), p.r.surfaceRoles.begin(), p.r.surfaceRoles.end());
    out.directions.insert(out.directions.end(), p.r.directions.begin(), p.r.directions.end());
    out.flat.insert(out.flat.end(), p.r.flat.begin(), p.r.flat.end());
    for (std::size_t i = 1; i < p.r.neighbourStart.size(); ++i) out.neighbourStart.push_back(base + p.r.neighbourStart[i]);
    out.neighbourIds.insert(out.neighbourIds.end(), p.r.neighbourIds.begin(), p.r.neighbourIds.end());
    p = Part{};
  }
  return out;
}

}  // namespace hexforge::operators
