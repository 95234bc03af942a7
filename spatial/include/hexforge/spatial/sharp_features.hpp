#pragma once
// Sharp features of a target surface (HexBox §3.2.2): its edges whose two triangles meet
// at more than a dihedral angle (plus the edges of holes and non-manifold edges), chained
// into curves between corners (points where other than two sharp edges meet). The hex
// surface's vertices paired with a curve are held on it by the projection (docs/projection.md).
//
// Deterministic: curves are listed from the corners in ascending order, each corner's
// sharp edges by their other end, then the closed curves by their smallest point.

#include <cstdint>
#include <span>
#include <vector>

#include "hexforge/kernel/ids.hpp"
#include "hexforge/kernel/triangle_surface.hpp"

namespace hexforge::spatial {

struct FeatureCurve {
  std::vector<std::uint32_t> points;  // along the curve; a closed one does not repeat its first
  bool closed = false;
};

struct SharpFeatures {
  std::vector<FeatureCurve> curves;
  std::vector<std::uint32_t> corners;  // ascending
  std::size_t sharpEdges = 0;
};

SharpFeatures sharpFeatures(const kernel::TriangleSurface& surface, double angleDegrees);

struct CurvePoint {
  kernel::Vec3 point = kernel::Vec3::Zero();
  double distance = 0;
};
// The closest point of the curve's polyline (through `points`, e.g. placed) to p.
CurvePoint closestPointOnCurve(std::span<const kernel::Vec3> points, const FeatureCurve& curve, const kernel::Vec3& p);

// The curve's length through `points`.
double curveLength(std::span<const kernel::Vec3> points, const FeatureCurve& curve);

}  // namespace hexforge::spatial
