#pragma once
// Least-squares lines, planes, circles and spheres through points, and the closest point
// of each: what core.fit moves vertices onto. Degenerate input (too few points, all on
// one point, a line or a plane where more is needed) gets a message, not a shape.

#include <optional>
#include <span>
#include <string>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::operators {

enum class FitShape { Line, Plane, Circle, Sphere };

struct ShapeFit {
  FitShape shape = FitShape::Plane;
  kernel::Vec3 center = kernel::Vec3::Zero();  // a point of the line/plane; the centre otherwise
  kernel::Vec3 axis = kernel::Vec3::UnitZ();   // line direction; plane and circle normal (unit)
  double radius = 0;                           // circle, sphere
  // The closest point of the shape to p; nullopt where it has none (p on a circle's axis,
  // at a sphere's centre).
  std::optional<kernel::Vec3> closest(const kernel::Vec3& p) const;
};

// Throws std::invalid_argument saying why no shape fits.
ShapeFit fitShape(FitShape shape, std::span<const kernel::Vec3> points);

}  // namespace hexforge::operators
