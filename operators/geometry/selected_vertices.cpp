#include "common/sorted_unique.hpp"
#include "geometry/selected_vertices.hpp"

#include <algorithm>

namespace hexforge::operators {

std::vector<kernel::VertexId> selectedVertices(const kernel::Mesh& mesh, const kernel::Selection& s) {
  std::vector<kernel::VertexId> out = s.vertices;
  for (const auto& [a, b] : s.edges) out.insert(out.end(), {a, b});
  for (const kernel::FaceRef& f : s.faces) {
    const auto q = mesh.faceVertices(f);
    out.insert(out.end(), q.begin(), q.end());
  }
  for (kernel::HexId h : s.hexes) {
    const auto& v = mesh.vertices(h);
    out.insert(out.end(), v.begin(), v.end());
  }
  return sortedUnique(std::move(out));
}

}  // namespace hexforge::operators
