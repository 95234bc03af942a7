#include "project/hex_surface.hpp"

#include <algorithm>

namespace hexforge::operators {

using namespace kernel;

HexSurface hexSurface(const Mesh& mesh) {
  HexSurface s;
  s.faces = mesh.boundaryFaces();
  s.quads.reserve(s.faces.size());
  for (const FaceRef f : s.faces) s.quads.push_back(mesh.faceVertices(f));
  s.slotOf.assign(mesh.vertexCount(), kNone);
  for (const auto& q : s.quads)
    for (VertexId v : q) s.slotOf[v] = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (s.slotOf[v] == 0) {
      s.slotOf[v] = std::uint32_t(s.vertices.size());
      s.vertices.push_back(v);
    }
  // Edges of the quads, both directions, grouped by their first slot (counting sort).
  std::vector<std::uint32_t> count(s.vertices.size() + 1, 0);
  for (const auto& q : s.quads)
    for (int i = 0; i < 4; ++i) count[s.slotOf[q[i]] + 1] += 2;
  s.neighbourStart.assign(s.vertices.size() + 1, 0);
  for (std::size_t i = 0; i < s.vertices.size(); ++i) s.neighbourStart[i + 1] = s.neighbourStart[i] + count[i + 1];
  std::vector<std::uint32_t> fill(s.neighbourStart.begin(), s.neighbourStart.end() - 1);
  std::vector<std::uint32_t> all(s.neighbourStart.back());
  for (const auto& q : s.quads)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t a = s.slotOf[q[i]], b = s.slotOf[q[(i + 1) % 4]], c = s.slotOf[q[(i + 3) % 4]];
      all[fill[a]++] = b;
      all[fill[a]++] = c;
    }
  // Sorted and deduplicated per vertex (an edge is shared by two quads).
  s.neighbourStart[0] = 0;
  std::uint32_t out = 0;
  std::uint32_t begin = 0;
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    const std::uint32_t end = begin + count[i + 1];
    std::sort(all.begin() + begin, all.begin() + end);
    const auto last = std::unique(all.begin() + begin, all.begin() + end);
    for (auto it = all.begin() + begin; it != last; ++it) all[out++] = *it;
    s.neighbourStart[i + 1] = out;
    begin = end;
  }
  all.resize(out);
  s.neighbours = std::move(all);
  return s;
}

}  // namespace hexforge::operators
