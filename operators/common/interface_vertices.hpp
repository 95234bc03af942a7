#pragma once
// The vertices of non-conforming interfaces — each vertex hanging on a boundary quad and
// that quad's corners — for the operators that must leave them alone (smoothing pins
// them) or refuse to touch them (loop cut, pad). One whole-mesh scan of the boundary
// (kernel findHangingVertexFaces).

#include <string>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

// Ascending, each once.
std::vector<kernel::VertexId> interfaceVertices(const kernel::Mesh& mesh);

// Throws KernelError "<operatorId>: <subject> a non-conforming interface (vertex V hangs on
// face H:F); run make-conforming first" (subject: "the sheet meets") for the first hanging
// vertex that is, or whose face has a corner, among `touched`. Scans only the boundary
// quads near them (their bounding box).
void refuseAtNonConformingInterface(const kernel::Mesh& mesh, const std::vector<kernel::VertexId>& touched,
                                    const std::string& operatorId, const std::string& subject);

}  // namespace hexforge::operators
