// The camera: the ray through a pixel and the projection of a point agree (so picking
// hits what is drawn there), fit frames the whole box, zoom keeps the cursor's point.

#include <gtest/gtest.h>

#include "hexforge/gui/camera.hpp"

namespace hexforge::gui {
namespace {

class CameraTest : public ::testing::TestWithParam<bool> {};

TEST_P(CameraTest, RayThroughAPixelProjectsBackOntoThatPixel) {
  Camera c;
  c.setViewport(640, 480);
  c.setOrthographic(GetParam());
  for (const char* view : {"iso", "front", "top", "left", "bottom"}) {
    ASSERT_TRUE(c.setStandardView(view));
    c.fit({0, 0, 0}, {2, 1, 0.5});
    for (const auto& [px, py] : {std::pair{320.0, 240.0}, {10.5, 20.5}, {600.0, 470.0}}) {
      const Ray r = c.ray(px, py);
      EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
      for (double t : {0.5, 1.0, 3.0}) {
        const Vec3 p = c.project(r.origin + t * r.direction);
        EXPECT_NEAR(p.x(), px, 1e-6) << view;
        EXPECT_NEAR(p.y(), py, 1e-6) << view;
      }
    }
  }
}

TEST_P(CameraTest, FitShowsEveryCornerOfTheBoxInsideTheDepthRange) {
  Camera c;
  c.setViewport(800, 300);
  c.setOrthographic(GetParam());
  c.setStandardView("iso");
  const Vec3 lo(-3, 0, 1), hi(5, 0.2, 2);
  c.fit(lo, hi);
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    const Vec3 p = c.project(corner);
    EXPECT_GE(p.x(), 0);
    EXPECT_LE(p.x(), 800);
    EXPECT_GE(p.y(), 0);
    EXPECT_LE(p.y(), 300);
    EXPECT_GT(p.z(), -1);
    EXPECT_LT(p.z(), 1);
  }
}

TEST_P(CameraTest, ZoomKeepsThePointUnderTheCursor) {
  Camera c;
  c.setViewport(640, 480);
  c.setOrthographic(GetParam());
  c.setStandardView("front");
  c.fit({0, 0, 0}, {1, 1, 1});
  const Vec3 onTargetPlane = [&] {
    const Ray r = c.ray(100, 80);
    return Vec3(r.origin + r.direction * ((c.target() - r.origin).dot(c.viewDirection()) / r.direction.dot(c.viewDirection())));
  }();
  c.zoomAt(100, 80, 0.5);
  const Vec3 p = c.project(onTargetPlane);
  EXPECT_NEAR(p.x(), 100, 1e-6);
  EXPECT_NEAR(p.y(), 80, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Projection, CameraTest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "orthographic" : "perspective"; });

}  // namespace
}  // namespace hexforge::gui
