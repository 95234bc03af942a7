#pragma once
// The viewport camera: orbit around a target, pan, zoom to the cursor, fit, standard
// views, perspective or orthographic. Pure math (no Qt, no GL) so that the window, the
// offscreen renderer and the tests agree on which pixel sees what.

#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hexforge::gui {

using Vec3 = Eigen::Vector3d;
using Mat4 = Eigen::Matrix4d;

struct Ray {
  Vec3 origin, direction;  // direction has unit length
};

class Camera {
 public:
  void setViewport(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // Looks at the target from `towardEye` (need not be unit) with `up` roughly up.
  void lookFrom(const Vec3& towardEye, const Vec3& up);
  // iso, front, back, left, right, top, bottom; false for an unknown name.
  bool setStandardView(std::string_view name);
  // Frames the box [lo, hi] in the current direction.
  void fit(const Vec3& lo, const Vec3& hi);

  void orbit(double dxPixels, double dyPixels);
  void pan(double dxPixels, double dyPixels);
  // factor < 1 zooms in; the point under the pixel stays under it.
  void zoomAt(double px, double py, double factor);

  void setOrthographic(bool on) { orthographic_ = on; }
  bool orthographic() const { return orthographic_; }

  Mat4 view() const;
  Mat4 projection() const;
  Vec3 eye() const;
  Vec3 viewDirection() const;  // unit, from the eye into the scene
  const Vec3& target() const { return target_; }

  // The ray through pixel (px, py), pixels from the top-left corner (0.5 = centre of
  // the first pixel).
  Ray ray(double px, double py) const;
  // Pixel coordinates (x, y from the top-left) of a world point; z in [-1, 1] is depth.
  Vec3 project(const Vec3& p) const;

 private:
  double halfHeight() const;  // of the view at the target distance

  int width_ = 800, height_ = 600;
  Vec3 target_ = Vec3(0.5, 0.5, 0.5);
  double distance_ = 4.0;
  double radius_ = 1.0;  // of the framed scene, for the clip planes
  double fovY_ = 0.5235987755982988;  // 30°
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();  // rows: view x, y, z in world
  bool orthographic_ = false;
};

}  // namespace hexforge::gui
