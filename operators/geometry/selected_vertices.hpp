#pragma once
// The vertices a selection stands for: selected vertices, the ends of selected edges,
// the corners of selected faces and hexes. What the geometry operators move.

#include <vector>

#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/parameters.hpp"

namespace hexforge::operators {

// Ascending, each once.
std::vector<kernel::VertexId> selectedVertices(const kernel::Mesh& mesh, const kernel::Selection& selection);

}  // namespace hexforge::operators
