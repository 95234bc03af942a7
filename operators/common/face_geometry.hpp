#pragma once
// Face tests only the topology operators need; the shared face geometry (normals,
// centroids, bilinear projection) is the kernel's, hexforge/kernel/face_geometry.hpp.

#include <array>

#include "hexforge/kernel/face_geometry.hpp"

namespace hexforge::operators {

using kernel::averageEdgeLength;
using kernel::faceCentroid;
using kernel::faceNormal;

// True when p lies on the bilinear patch of quad q within `tolerance`, strictly inside it
// (not on its edges): how the inner hanging vertices of a refinement sit on the coarse
// face next to it.
bool liesInsideQuad(const std::array<kernel::Vec3, 4>& q, const kernel::Vec3& p, double tolerance);

}  // namespace hexforge::operators
