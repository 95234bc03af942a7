#pragma once
// The vertices of non-conforming interfaces — each vertex hanging on a boundary quad and
// that quad's corners — for the operators that must leave them alone (smoothing pins
// them) or refuse to touch them (loop cut, pad). One whole-mesh scan of the boundary
// (kernel findHangingVertexFaces).

#include <functional>
#include <string>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

// Ascending, each once.
std::vector<kernel::VertexId> interfaceVertices(const kernel::Mesh& mesh);

// Throws KernelError "<operatorId>: <subject> a non-conforming interface (vertex V hangs on
// face H:F); run make-conforming first" (subject: "the sheet meets") for the first hanging
// vertex whose vertex or face corner `touches` says is used.
void refuseAtNonConformingInterface(const kernel::Mesh& mesh, const std::function<bool(kernel::VertexId)>& touches,
                                    const std::string& operatorId, const std::string& subject);

}  // namespace hexforge::operators
