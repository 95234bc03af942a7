#include "topology/extrude_checks.hpp"

#include <algorithm>

#include "common/face_geometry.hpp"
#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

// Matches the hanging-vertex search of the statistics: 1e-6 of the quad's size.
constexpr double kOnFaceTolerance = 1e-6;

std::array<Vec3, 4> positions(const Mesh& mesh, const std::array<VertexId, 4>& q) {
  return {mesh.position(q[0]), mesh.position(q[1]), mesh.position(q[2]), mesh.position(q[3])};
}

double size(const std::array<Vec3, 4>& q) {
  double s = 0;
  for (int k = 0; k < 4; ++k) s = std::max(s, (q[k] - q[(k + 1) % 4]).norm());
  return s;
}

bool isCorner(const std::array<VertexId, 4>& q, VertexId v) { return std::find(q.begin(), q.end(), v) != q.end(); }

template <class Range>
std::vector<HexId> hexesAround(const Mesh& mesh, const Range& vertices) {
  std::vector<HexId> out;
  for (VertexId v : vertices) mesh.forEachCorner(v, [&](HexId h, int) { out.push_back(h); });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<VertexId> verticesOf(const Mesh& mesh, const std::vector<HexId>& hexes) {
  std::vector<VertexId> out;
  for (HexId h : hexes)
    for (VertexId v : mesh.vertices(h)) out.push_back(v);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

[[noreturn]] void refuseInterior(FaceRef face) {
  throw KernelError("core.extrude: face " + faceName(face) +
                    " is interior: it borders refined hexes that cover its other side (hanging vertices); only "
                    "boundary faces can be extruded");
}

// The face (as a vertex set) among the faces of the hexes at `a`, or an invalid ref.
FaceRef findFace(const Mesh& mesh, std::array<VertexId, 4> quad) {
  std::sort(quad.begin(), quad.end());
  FaceRef found;
  mesh.forEachCorner(quad[0], [&](HexId h, int corner) {
    for (int f : hex::kCornerFaces[corner]) {
      auto q = mesh.faceVertices({h, std::uint8_t(f)});
      std::sort(q.begin(), q.end());
      if (q == quad) found = {h, std::uint8_t(f)};
    }
  });
  return found;
}

}  // namespace

void refuseInterfaceFace(const Mesh& mesh, FaceRef face) {
  const auto q = mesh.faceVertices(face);
  const auto quad = positions(mesh, q);
  const auto ring1 = verticesOf(mesh, hexesAround(mesh, q));
  for (VertexId w : ring1)
    if (!isCorner(q, w) && liesInsideQuad(quad, mesh.position(w), kOnFaceTolerance * size(quad))) refuseInterior(face);
  for (HexId h : hexesAround(mesh, ring1))
    for (std::uint8_t f = 0; f < 6; ++f) {
      const FaceRef other{h, f};
      if (other == face || !mesh.isBoundaryFace(other)) continue;
      const auto q2 = mesh.faceVertices(other);
      const auto quad2 = positions(mesh, q2);
      for (VertexId v : q)
        if (!isCorner(q2, v) && liesInsideQuad(quad2, mesh.position(v), kOnFaceTolerance * size(quad2)))
          refuseInterior(face);
    }
}

void refuseOverlap(const Mesh& mesh, const ExtrudePlan& plan) {
  for (const PlannedHex& h : plan.hexes) {
    HexVertices hv;
    const auto base = mesh.faceVertices(h.base);
    for (int k = 0; k < 4; ++k) hv[k] = base[k], hv[k + 4] = plan.vertices[h.top[k]].existing;
    for (int f = 1; f < 6; ++f) {  // face 0 is the base, a boundary face
      std::array<VertexId, 4> quad;
      for (int k = 0; k < 4; ++k) quad[k] = hv[hex::kFaceCorners[f][k]];
      if (std::find(quad.begin(), quad.end(), kNone) != quad.end()) continue;  // has a new vertex
      const FaceRef there = findFace(mesh, quad);
      if (there.valid() && !mesh.isBoundaryFace(there))
        throw KernelError("core.extrude: the new hex on face " + faceName(h.base) +
                          " would overlap the hexes on both sides of face " + faceName(there) +
                          "; extrude a smaller distance");
    }
  }
}

}  // namespace hexforge::operators
