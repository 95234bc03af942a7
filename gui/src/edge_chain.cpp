#include "hexforge/gui/edge_chain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "hexforge/kernel/face_geometry.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

namespace {

using Edge = std::pair<VertexId, VertexId>;

Edge ordered(VertexId a, VertexId b) { return {std::min(a, b), std::max(a, b)}; }

bool holdsEdge(const std::array<VertexId, 4>& q, VertexId a, VertexId b) {
  for (int i = 0; i < 4; ++i)
    if ((q[i] == a && q[(i + 1) % 4] == b) || (q[i] == b && q[(i + 1) % 4] == a)) return true;
  return false;
}

struct SurfaceWalk {
  const Mesh& mesh;
  const SurfacePredicate& surface;
  double cosLimit;

  bool onSurface(FaceRef f) const {
    if (f.hex == kNone || !mesh.isLive(f.hex)) return false;
    return surface ? surface(f) : mesh.isBoundaryFace(f);
  }
  // The surface faces holding edge (a, b).
  std::vector<FaceRef> facesAt(VertexId a, VertexId b) const {
    std::vector<FaceRef> out;
    for (HexId h : mesh.hexesAroundEdge(a, b)) {
      if (!mesh.isLive(h)) continue;
      for (int k = 0; k < 6; ++k) {
        const FaceRef f{h, std::uint8_t(k)};
        if (onSurface(f) && holdsEdge(mesh.faceVertices(f), a, b)) out.push_back(f);
      }
    }
    return out;
  }
  bool sharp(const std::vector<FaceRef>& faces) const {
    if (faces.size() != 2) return !faces.empty();
    return faceNormal(mesh, faces[0]).dot(faceNormal(mesh, faces[1])) < cosLimit;
  }
  // v's other neighbour in face f, whose corner v is next to `from`.
  VertexId otherNeighbour(FaceRef f, VertexId v, VertexId from) const {
    const auto q = mesh.faceVertices(f);
    const int i = int(std::find(q.begin(), q.end(), v) - q.begin());
    const VertexId next = q[(i + 1) % 4], prev = q[(i + 3) % 4];
    return next == from ? prev : next;
  }
  // Arrived at v along (from, v) with the patch on face f's side: turns round v across
  // smooth edges until the next sharp one, (v, w); returns w and the face beside it on
  // the patch's side, or nothing when the turn comes back to (v, from) (no other sharp
  // edge at v) or gets lost (more faces than any fan holds).
  std::optional<std::pair<VertexId, FaceRef>> next(VertexId from, VertexId v, FaceRef f) const {
    VertexId behind = from;
    for (int guard = 0; guard < 256; ++guard) {
      const VertexId w = otherNeighbour(f, v, behind);
      if (w == from) return std::nullopt;
      const std::vector<FaceRef> faces = facesAt(v, w);
      if (sharp(faces)) return std::make_pair(w, f);
      f = faces[0] == f ? faces[1] : faces[0];
      behind = w;
    }
    return std::nullopt;
  }
};

double cosOf(double degrees) { return std::cos(degrees * std::numbers::pi / 180.0); }

}  // namespace

bool isSharpSurfaceEdge(const Mesh& mesh, VertexId a, VertexId b, double angleDegrees, const SurfacePredicate& surface) {
  const SurfaceWalk walk{mesh, surface, cosOf(angleDegrees)};
  return walk.sharp(walk.facesAt(a, b));
}

EdgeChain sharpEdgeChain(const Mesh& mesh, FaceRef face, VertexId a, VertexId b, double angleDegrees,
                         const SurfacePredicate& surface) {
  const SurfaceWalk walk{mesh, surface, cosOf(angleDegrees)};
  EdgeChain chain;
  const std::vector<FaceRef> faces = walk.facesAt(a, b);
  if (faces.empty()) return chain;
  const Edge picked = ordered(a, b);
  chain.edges.push_back(picked);
  if (!walk.sharp(faces)) return chain;
  const FaceRef start = std::find(faces.begin(), faces.end(), face) != faces.end() ? face : faces.front();
  // Walks on from `to` (entered from `from`); true when it came round to the picked edge.
  auto extend = [&](VertexId from, VertexId to, std::vector<Edge>& out) {
    FaceRef f = start;
    for (;;) {
      const auto step = walk.next(from, to, f);
      if (!step) return false;
      const Edge e = ordered(to, step->first);
      if (e == picked) return true;
      // A chain running into itself elsewhere (a figure eight) stops before the repeat.
      if (std::find(out.begin(), out.end(), e) != out.end()) return false;
      out.push_back(e);
      from = to;
      to = step->first;
      f = step->second;
    }
  };
  std::vector<Edge> forward, backward;
  chain.closed = extend(a, b, forward);
  if (!chain.closed) extend(b, a, backward);
  // One end to the other: the backward part reversed, the picked edge, the forward part.
  std::vector<Edge> edges(backward.rbegin(), backward.rend());
  edges.push_back(picked);
  edges.insert(edges.end(), forward.begin(), forward.end());
  chain.edges = std::move(edges);
  return chain;
}

}  // namespace hexforge::gui
