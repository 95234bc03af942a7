#pragma once
// The fidelity measure projections are judged by: the symmetric Hausdorff distance between
// the hex surface and a target, sampled at vertices, edge midpoints and face centres on
// both sides.

#include <algorithm>
#include <cmath>

#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/triangle_surface.hpp"
#include "hexforge/spatial/boundary_surface.hpp"
#include "hexforge/spatial/surface_bvh.hpp"
#include "hexforge/spatial/triangle_bvh.hpp"

namespace hexforge::test {

using kernel::TriangleSurface;
using kernel::Vec3;

// Symmetric Hausdorff distance, sampled: target vertices, edge midpoints and centroids to
// the hex surface; hex surface vertices, edge midpoints and face centres to the target.
inline double hausdorff(const kernel::Mesh& mesh, const TriangleSurface& target) {
  std::vector<Vec3> targetSamples = target.points;
  for (const auto& [a, b, c] : target.triangles) {
    const Vec3 &pa = target.points[a], &pb = target.points[b], &pc = target.points[c];
    targetSamples.insert(targetSamples.end(), {(pa + pb + pc) / 3, (pa + pb) / 2, (pb + pc) / 2, (pc + pa) / 2});
  }
  spatial::BoundarySurface boundary(mesh);
  spatial::SurfaceBvh hexBvh(boundary);
  hexBvh.reset();
  double d = 0;
  for (const auto& hit : hexBvh.closestPoints(targetSamples)) d = std::max(d, hit ? hit->distance : INFINITY);
  std::vector<Vec3> hexSamples;
  for (const kernel::FaceRef f : mesh.boundaryFaces()) {
    const auto q = mesh.faceVertices(f);
    Vec3 c = Vec3::Zero();
    for (int i = 0; i < 4; ++i) {
      hexSamples.push_back(mesh.position(q[i]));
      hexSamples.push_back((mesh.position(q[i]) + mesh.position(q[(i + 1) % 4])) / 2);
      c += mesh.position(q[i]) / 4;
    }
    hexSamples.push_back(c);
  }
  spatial::TriangleBvh targetBvh(target.points, target.triangles);
  for (const auto& hit : targetBvh.closestPoints(hexSamples)) d = std::max(d, hit.distance);
  return d;
}

}  // namespace hexforge::test
