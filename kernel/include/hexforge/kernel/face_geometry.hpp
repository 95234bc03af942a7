#pragma once
// Geometry of quad faces, shared by the statistics (hanging vertices), the operators
// (extrusion, refinement interfaces) and the tests. Quads may be non-planar: points on
// them are points of the bilinear patch through their four corners.

#include <array>
#include <optional>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

class Mesh;

// Unit normal by Newell's method (robust for non-planar quads); faces wind
// counter-clockwise seen from outside their hex, so it points out of the hex. Zero for a
// degenerate face.
Vec3 faceNormal(const Mesh& mesh, FaceRef face);
Vec3 faceCentroid(const Mesh& mesh, FaceRef face);
double averageEdgeLength(const Mesh& mesh, FaceRef face);

// The point of the bilinear patch at parameters (u, v): q[0] at (0,0), q[1] (1,0),
// q[2] (1,1), q[3] (0,1).
Vec3 bilinearPoint(const std::array<Vec3, 4>& q, double u, double v);

// Parameters (u, v) of the patch point closest to p (Newton on the least-squares
// problem, iterates kept within [-0.5, 1.5]); nullopt when the patch is degenerate.
// Callers decide what counts as "on" the quad: its interior only, or its edges too.
std::optional<std::array<double, 2>> closestBilinearParameters(const std::array<Vec3, 4>& q, const Vec3& p);

}  // namespace hexforge::kernel
