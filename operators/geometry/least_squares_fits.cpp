#include "geometry/least_squares_fits.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace hexforge::operators {

using kernel::Vec3;

namespace {

// Relative to the points' spread: below this a singular value counts as zero.
constexpr double kFlat = 1e-9;

struct Principal {
  Vec3 centroid;
  Eigen::Matrix3d axes;  // columns by decreasing spread
  Vec3 spread;           // singular values, decreasing
};

Principal principal(std::span<const Vec3> points) {
  Principal p;
  p.centroid = Vec3::Zero();
  for (const Vec3& x : points) p.centroid += x;
  p.centroid /= double(points.size());
  Eigen::MatrixXd centred(points.size(), 3);
  for (std::size_t i = 0; i < points.size(); ++i) centred.row(Eigen::Index(i)) = (points[i] - p.centroid).transpose();
  // Full V: with fewer than 3 points the thin one has fewer than 3 columns.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeFullV);
  p.axes = svd.matrixV();
  p.spread = Vec3::Zero();
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) p.spread[k] = svd.singularValues()[k];
  return p;
}

void need(std::span<const Vec3> points, std::size_t n, const char* shape) {
  if (points.size() < n)
    throw std::invalid_argument(std::string("a ") + shape + " needs at least " + std::to_string(n) + " distinct points, " +
                                std::to_string(points.size()) + " given");
}

}  // namespace

std::optional<Vec3> ShapeFit::closest(const Vec3& p) const {
  switch (shape) {
    case FitShape::Line: return center + axis * axis.dot(p - center);
    case FitShape::Plane: return p - axis * axis.dot(p - center);
    case FitShape::Circle: {
      const Vec3 inPlane = (p - center) - axis * axis.dot(p - center);
      if (!(inPlane.norm() > 0)) return std::nullopt;
      return center + inPlane.normalized() * radius;
    }
    case FitShape::Sphere: {
      const Vec3 d = p - center;
      if (!(d.norm() > 0)) return std::nullopt;
      return center + d.normalized() * radius;
    }
  }
  return std::nullopt;
}

ShapeFit fitShape(FitShape shape, std::span<const Vec3> points) {
  ShapeFit fit;
  fit.shape = shape;
  const char* name = shape == FitShape::Line ? "line" : shape == FitShape::Plane ? "plane" : shape == FitShape::Circle ? "circle" : "sphere";
  need(points, shape == FitShape::Line ? 2 : shape == FitShape::Sphere ? 4 : 3, name);
  const Principal pc = principal(points);
  const double scale = pc.spread[0];
  if (!(scale > 0)) throw std::invalid_argument("the points are all at one place");
  const bool collinear = pc.spread[1] <= kFlat * scale, coplanar = pc.spread[2] <= kFlat * scale;
  switch (shape) {
    case FitShape::Line:
      fit.center = pc.centroid;
      fit.axis = pc.axes.col(0);
      return fit;
    case FitShape::Plane:
      if (collinear) throw std::invalid_argument("the points lie on one line: no plane is the best one");
      fit.center = pc.centroid;
      fit.axis = pc.axes.col(2);
      return fit;
    case FitShape::Circle: {
      if (collinear) throw std::invalid_argument("the points lie on one line: no circle passes near them");
      // In the best plane: x² + y² + D x + E y + F = 0, linear in D, E, F (Kåsa's fit),
      // in coordinates centred and scaled for conditioning.
      const Vec3 u = pc.axes.col(0), v = pc.axes.col(1);
      Eigen::MatrixXd a(points.size(), 3);
      Eigen::VectorXd b(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3 d = (points[i] - pc.centroid) / scale;
        const double x = d.dot(u), y = d.dot(v);
        a.row(Eigen::Index(i)) << x, y, 1.0;
        b[Eigen::Index(i)] = -(x * x + y * y);
      }
      const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
      const double cx = -s[0] / 2, cy = -s[1] / 2, r2 = cx * cx + cy * cy - s[2];
      if (!(r2 > 0) || !std::isfinite(r2)) throw std::invalid_argument("no circle fits these points");
      fit.center = pc.centroid + scale * (cx * u + cy * v);
      fit.axis = pc.axes.col(2);
      fit.radius = scale * std::sqrt(r2);
      return fit;
    }
    case FitShape::Sphere: {
      if (coplanar) throw std::invalid_argument("the points lie in one plane: no sphere is the best one (fit a circle)");
      Eigen::MatrixXd a(points.size(), 4);
      Eigen::VectorXd b(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3 d = (points[i] - pc.centroid) / scale;
        a.row(Eigen::Index(i)) << d.x(), d.y(), d.z(), 1.0;
        b[Eigen::Index(i)] = -d.squaredNorm();
      }
      const Eigen::Vector4d s = a.colPivHouseholderQr().solve(b);
      const Vec3 c = -0.5 * s.head<3>();
      const double r2 = c.squaredNorm() - s[3];
      if (!(r2 > 0) || !std::isfinite(r2)) throw std::invalid_argument("no sphere fits these points");
      fit.center = pc.centroid + scale * c;
      fit.radius = scale * std::sqrt(r2);
      return fit;
    }
  }
  return fit;
}

}  // namespace hexforge::operators
