#include "geometry/smoothing_roles.hpp"

#include "common/sorted_unique.hpp"
#include "common/interface_vertices.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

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

}  // namespace

std::vector<SmoothingVertex> smoothingRoles(const Mesh& mesh, const std::vector<VertexId>& candidates,
                                            const SmoothingRolesOptions& options) {
  // A non-conforming interface stays as it is: what hangs on a face, and its corners.
  const std::vector<VertexId> pinned = interfaceVertices(mesh);
  const double cosSharp = std::cos(options.sharpAngleDegrees * std::numbers::pi / 180.0);

  std::vector<SmoothingVertex> out;
  out.reserve(candidates.size());
  for (VertexId v : candidates) {
    SmoothingVertex sv{.vertex = v, .role = SmoothingRole::Fixed, .neighbours = {}};
    const BoundaryStar star = boundaryStar(mesh, v);
    if (std::binary_search(pinned.begin(), pinned.end(), v)) {
      out.push_back(std::move(sv));
      continue;
    }
    if (star.normals.empty()) {
      if (options.interior) {
        sv.role = SmoothingRole::Interior;
        mesh.forEachCorner(v, [&](HexId h, int c) {
          for (int n : hex::kCornerFrame[c]) sv.neighbours.push_back(mesh.vertices(h)[n]);
        });
        sv.neighbours = sortedUnique(std::move(sv.neighbours));
      }
      out.push_back(std::move(sv));
      continue;
    }
    if (!options.surface) {
      out.push_back(std::move(sv));
      continue;
    }
    // Sharp edges: a dihedral angle past the threshold, or not two faces (non-manifold).
    std::vector<VertexId> creaseEnds, surfaceNeighbours;
    for (const auto& [w, normals] : star.edges) {
      surfaceNeighbours.push_back(w);
      if (normals.size() != 2 || normals[0].dot(normals[1]) < cosSharp) creaseEnds.push_back(w);
    }
    if (creaseEnds.empty()) {
      sv.role = SmoothingRole::Surface;
      sv.neighbours = std::move(surfaceNeighbours);
      Vec3 n = Vec3::Zero();
      for (const Vec3& x : star.normals) n += x;
      sv.direction = n.normalized();
      if (!sv.direction.allFinite()) sv.role = SmoothingRole::Fixed, sv.neighbours.clear();
    } else if (creaseEnds.size() == 2) {
      const Vec3 t = mesh.position(creaseEnds[1]) - mesh.position(creaseEnds[0]);
      if (t.norm() > 0) {
        sv.role = SmoothingRole::Crease;
        sv.neighbours = creaseEnds;
        sv.direction = t.normalized();
      }
    }
    out.push_back(std::move(sv));
  }
  return out;
}

}  // namespace hexforge::operators
