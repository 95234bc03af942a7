#include "common/sorted_unique.hpp"
#include "common/interface_vertices.hpp"

#include <algorithm>

#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/statistics.hpp"

namespace hexforge::operators {

using namespace kernel;

std::vector<VertexId> interfaceVertices(const Mesh& mesh) {
  std::vector<VertexId> out;
  for (const HangingVertex& hv : findHangingVertexFaces(mesh)) {
    out.push_back(hv.vertex);
    for (VertexId c : mesh.faceVertices(hv.face)) out.push_back(c);
  }
  return sortedUnique(std::move(out));
}

void refuseAtNonConformingInterface(const Mesh& mesh, const std::vector<VertexId>& touched,
                                    const std::string& operatorId, const std::string& subject) {
  if (touched.empty()) return;
  std::vector<std::uint8_t> isTouched(mesh.vertexCount(), 0);
  Vec3 lo = mesh.position(touched.front()), hi = lo;
  for (VertexId v : touched) {
    isTouched[v] = 1;
    lo = lo.cwiseMin(mesh.position(v)), hi = hi.cwiseMax(mesh.position(v));
  }
  auto touches = [&](VertexId v) { return isTouched[v] != 0; };
  for (const HangingVertex& hv : findHangingVertexFaces(mesh, lo, hi)) {
    const auto q = mesh.faceVertices(hv.face);
    if (touches(hv.vertex) || std::any_of(q.begin(), q.end(), touches))
      throw KernelError(operatorId + ": " + subject + " a non-conforming interface (vertex " +
                        std::to_string(hv.vertex) + " hangs on face " + faceName(hv.face) +
                        "); run make-conforming first");
  }
}

}  // namespace hexforge::operators
