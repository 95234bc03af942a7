#pragma once
// Geometry of quad faces, as the topology operators need it.

#include <array>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

// Unit normal by Newell's method (robust for non-planar quads). Faces wind
// counter-clockwise seen from outside their hex, so this points out of the hex.
kernel::Vec3 faceNormal(const kernel::Mesh& mesh, kernel::FaceRef face);
kernel::Vec3 faceCentroid(const kernel::Mesh& mesh, kernel::FaceRef face);
double averageEdgeLength(const kernel::Mesh& mesh, kernel::FaceRef face);

// True when p lies on the bilinear patch of quad q within `tolerance`, strictly inside it
// (not on its edges): how the inner hanging vertices of a refinement sit on the coarse
// face next to it.
bool liesInsideQuad(const std::array<kernel::Vec3, 4>& q, const kernel::Vec3& p, double tolerance);

}  // namespace hexforge::operators
