#include "hexforge/gui/camera.hpp"

#include <algorithm>
#include <cmath>

namespace hexforge::gui {

void Camera::setViewport(int width, int height) {
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
}

void Camera::lookFrom(const Vec3& towardEye, const Vec3& up) {
  const Vec3 z = towardEye.normalized();
  Vec3 x = up.cross(z);
  if (x.norm() < 1e-9) x = Vec3::UnitX().cross(z);
  x.normalize();
  const Vec3 y = z.cross(x);
  rotation_.row(0) = x;
  rotation_.row(1) = y;
  rotation_.row(2) = z;
}

bool Camera::setStandardView(std::string_view name) {
  // "iso" is deliberately not the exact (1,1,1) diagonal: no edge or vertex hides exactly
  // behind another, which keeps picking and visibility tests unambiguous.
  if (name == "iso") lookFrom({0.55, -1.0, 0.7}, Vec3::UnitZ());
  else if (name == "front") lookFrom(-Vec3::UnitY(), Vec3::UnitZ());
  else if (name == "back") lookFrom(Vec3::UnitY(), Vec3::UnitZ());
  else if (name == "left") lookFrom(-Vec3::UnitX(), Vec3::UnitZ());
  else if (name == "right") lookFrom(Vec3::UnitX(), Vec3::UnitZ());
  else if (name == "top") lookFrom(Vec3::UnitZ(), Vec3::UnitY());
  else if (name == "bottom") lookFrom(-Vec3::UnitZ(), -Vec3::UnitY());
  else return false;
  return true;
}

double Camera::halfHeight() const { return distance_ * std::tan(fovY_ / 2); }

void Camera::fit(const Vec3& lo, const Vec3& hi) {
  target_ = (lo + hi) / 2;
  radius_ = std::max((hi - lo).norm() / 2, 1e-9);
  // The box's corners in view space decide the distance: a flat part seen from above
  // fills the view instead of its bounding sphere.
  const double aspect = double(width_) / height_;
  const double t = std::tan(fovY_ / 2);
  double need = 0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    const Vec3 v = rotation_ * (corner - target_);
    // Perspective: the corner at depth z (towards the eye) must fit at distance d - z.
    need = std::max(need, std::max(std::abs(v.x()) / (t * aspect), std::abs(v.y()) / t) + v.z());
  }
  distance_ = std::max(need * 1.08, radius_ * 0.1);
}

void Camera::orbit(double dx, double dy) {
  const double k = 0.008;
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(k * dy, Vec3::UnitX()) * Eigen::AngleAxisd(k * dx, Vec3::UnitY())).toRotationMatrix();
  rotation_ = r * rotation_;
}

void Camera::pan(double dx, double dy) {
  const double perPixel = 2 * halfHeight() / height_;
  target_ += (-dx * perPixel) * Vec3(rotation_.row(0)) + (dy * perPixel) * Vec3(rotation_.row(1));
}

void Camera::zoomAt(double px, double py, double factor) {
  // Keep the point on the target plane under the cursor fixed.
  const double ndcX = 2 * px / width_ - 1, ndcY = 1 - 2 * py / height_;
  const double aspect = double(width_) / height_;
  const Vec3 offset = ndcX * halfHeight() * aspect * Vec3(rotation_.row(0)) + ndcY * halfHeight() * Vec3(rotation_.row(1));
  target_ += offset * (1 - factor);
  distance_ *= factor;
}

Vec3 Camera::eye() const { return target_ + distance_ * Vec3(rotation_.row(2)); }
Vec3 Camera::viewDirection() const { return -Vec3(rotation_.row(2)); }

Mat4 Camera::view() const {
  Mat4 m = Mat4::Identity();
  m.block<3, 3>(0, 0) = rotation_;
  m.block<3, 1>(0, 3) = -rotation_ * eye();
  return m;
}

Mat4 Camera::projection() const {
  const double aspect = double(width_) / height_;
  const double farPlane = distance_ + 2 * radius_;
  Mat4 m = Mat4::Zero();
  if (orthographic_) {
    const double nearPlane = distance_ - 2 * radius_;
    const double t = halfHeight(), r = t * aspect;
    m(0, 0) = 1 / r;
    m(1, 1) = 1 / t;
    m(2, 2) = -2 / (farPlane - nearPlane);
    m(2, 3) = -(farPlane + nearPlane) / (farPlane - nearPlane);
    m(3, 3) = 1;
  } else {
    const double nearPlane = std::max(distance_ - 2 * radius_, distance_ * 0.01);
    const double f = 1 / std::tan(fovY_ / 2);
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
    m(2, 3) = 2 * farPlane * nearPlane / (nearPlane - farPlane);
    m(3, 2) = -1;
  }
  return m;
}

Ray Camera::ray(double px, double py) const {
  const double ndcX = 2 * px / width_ - 1, ndcY = 1 - 2 * py / height_;
  const double aspect = double(width_) / height_;
  const Vec3 x = rotation_.row(0), y = rotation_.row(1), z = rotation_.row(2);
  const double t = std::tan(fovY_ / 2);
  if (orthographic_) {
    const Vec3 onPlane = target_ + ndcX * halfHeight() * aspect * x + ndcY * halfHeight() * y;
    return {onPlane + (distance_ + 2 * radius_) * z, -z};
  }
  return {eye(), (ndcX * t * aspect * x + ndcY * t * y - z).normalized()};
}

Vec3 Camera::project(const Vec3& p) const {
  const Eigen::Vector4d c = projection() * view() * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  const Vec3 ndc = c.head<3>() / c.w();
  return {(ndc.x() + 1) / 2 * width_, (1 - ndc.y()) / 2 * height_, ndc.z()};
}

}  // namespace hexforge::gui
