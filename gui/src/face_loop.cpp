#include "hexforge/gui/face_loop.hpp"

#include <algorithm>
#include <optional>

namespace hexforge::gui {

using namespace hexforge::kernel;

namespace {

// The position of edge (a, b) in the face's cycle of corners, or -1.
int edgeIndex(const std::array<VertexId, 4>& q, VertexId a, VertexId b) {
  for (int i = 0; i < 4; ++i) {
    const VertexId u = q[i], v = q[(i + 1) % 4];
    if ((u == a && v == b) || (u == b && v == a)) return i;
  }
  return -1;
}

}  // namespace

FaceLoop faceLoop(const Mesh& mesh, FaceRef start, VertexId a, VertexId b,
                  const std::function<bool(FaceRef)>& surface) {
  auto onSurface = [&](FaceRef f) {
    if (!mesh.isLive(f.hex)) return false;
    return surface ? surface(f) : mesh.isBoundaryFace(f);
  };
  FaceLoop loop;
  if (!onSurface(start) || edgeIndex(mesh.faceVertices(start), a, b) < 0) return loop;
  // The one other surface face holding edge (a, b), if there is exactly one.
  auto across = [&](FaceRef from, VertexId u, VertexId v) -> std::optional<FaceRef> {
    std::optional<FaceRef> found;
    int count = 0;
    for (HexId h : mesh.hexesAroundEdge(u, v)) {
      if (!mesh.isLive(h)) continue;
      for (int k = 0; k < 6; ++k) {
        const FaceRef f{h, std::uint8_t(k)};
        if (f == from || !onSurface(f) || edgeIndex(mesh.faceVertices(f), u, v) < 0) continue;
        found = f;
        ++count;
      }
    }
    return count == 1 ? found : std::nullopt;
  };
  auto holds = [&](FaceRef f) { return std::find(loop.faces.begin(), loop.faces.end(), f) != loop.faces.end(); };
  loop.faces.push_back(start);
  // Leaves `from` through its edge (u, v), then keeps going through opposite edges.
  auto walk = [&](FaceRef from, VertexId u, VertexId v) {
    for (;;) {
      const auto next = across(from, u, v);
      if (!next) return;
      if (*next == start) {
        loop.closed = true;
        return;
      }
      if (holds(*next)) return;
      loop.faces.push_back(*next);
      const auto q = mesh.faceVertices(*next);
      const int i = edgeIndex(q, u, v);
      u = q[(i + 2) % 4];
      v = q[(i + 3) % 4];
      from = *next;
    }
  };
  walk(start, a, b);
  if (!loop.closed) {
    const auto q = mesh.faceVertices(start);
    const int i = edgeIndex(q, a, b);
    walk(start, q[(i + 2) % 4], q[(i + 3) % 4]);
  }
  for (const FaceRef& f : loop.faces)
    for (VertexId v : mesh.faceVertices(f)) loop.vertices.push_back(v);
  std::sort(loop.vertices.begin(), loop.vertices.end());
  loop.vertices.erase(std::unique(loop.vertices.begin(), loop.vertices.end()), loop.vertices.end());
  return loop;
}

}  // namespace hexforge::gui
