#pragma once
// Where a selection is: its vertices (those of the selected vertices, edges, faces and
// hexes, as core.transform moves them), their centroid (the pivot the tools show and
// core.transform's pivot=centroid uses) and the selection's local axes. Qt-free.

#include <vector>

#include <Eigen/Core>

#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/parameters.hpp"

namespace hexforge::gui {

// Live vertices of every selected element, ascending, each once.
std::vector<kernel::VertexId> selectionVertices(const kernel::Mesh& mesh, const kernel::Selection& selection);
kernel::Vec3 centroidOf(const kernel::Mesh& mesh, const std::vector<kernel::VertexId>& vertices);

// The selection's local frame (columns X, Y, Z; right-handed, orthonormal): the principal
// axes of its vertex positions. Z is the direction of least spread (a selected face's
// normal, a flat patch's), X that of greatest spread (an edge's direction), Y = Z × X.
// Each of X and Z points the way its largest component is positive, and X breaks a tie
// of spreads (a square face) by the world axis that lies most in the tied plane, so the
// frame is the same whenever the positions are. Too few or coincident vertices: the
// world axes.
Eigen::Matrix3d localAxes(const kernel::Mesh& mesh, const std::vector<kernel::VertexId>& vertices);

}  // namespace hexforge::gui
