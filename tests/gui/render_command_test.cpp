// `hexforge render` with no display at all (this test runs without DISPLAY): the PNG
// exists, has the requested size and shows the mesh.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <QImage>

namespace {

struct Stats {
  double mesh = 0, green = 0;
};

Stats pixelStats(const QImage& image) {
  const QColor bg = image.pixelColor(0, 0);  // the corner is background
  Stats s;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()) + std::abs(c.blue() - bg.blue()) > 30) ++s.mesh;
      if (c.green() > c.red() + 40 && c.green() > c.blue() + 40) ++s.green;
    }
  const double total = double(image.width()) * image.height();
  s.mesh /= total;
  s.green /= total;
  return s;
}

int run(const std::string& args) {
  const std::string command = std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + HEXFORGE_EXE + " " + args;
  return std::system(command.c_str());
}

TEST(RenderCommand, DrawsAMeshFileWithoutADisplay) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr) << "this test must run without a display";
  const std::string out = "render_cogwheel.png";
  std::filesystem::remove(out);
  ASSERT_EQ(run("render " + std::string(HEXFORGE_SOURCE_DIR) + "/examples/models/Cogwheel1.mesh -o " + out + " --size 640x480 --view iso"),
            0);
  QImage image(QString::fromStdString(out));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.width(), 640);
  EXPECT_EQ(image.height(), 480);
  const Stats s = pixelStats(image);
  EXPECT_GT(s.mesh, 0.08);
  EXPECT_LT(s.mesh, 0.95);
  EXPECT_LT(s.green, 0.01);  // grey shading without --color
}

TEST(RenderCommand, ColoursByScaledJacobianAndRendersProjects) {
  const std::string project = "render_cube.hexf", out = "render_cube.png";
  std::filesystem::remove(project);
  std::filesystem::remove(out);
  ASSERT_EQ(run("new " + project), 0);
  ASSERT_EQ(run("render " + project + " -o " + out + " --size 300x200 --view front --color sj"), 0);
  QImage image(QString::fromStdString(out));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.width(), 300);
  EXPECT_EQ(image.height(), 200);
  const Stats s = pixelStats(image);
  EXPECT_GT(s.green, 0.2);  // the unit cube has SJ 1: green
}

// A project's targets are drawn over the mesh, semi-transparent, and the PNG stays opaque
// (blending must not lower the framebuffer's alpha).
TEST(RenderCommand, DrawsAProjectsTargetsOpaquely) {
  const std::string project = "render_target.hexf", out = "render_target.png";
  for (const auto& f : {project, project + "-wal", project + "-shm", out}) std::filesystem::remove(f);
  ASSERT_EQ(run("new " + project), 0);
  ASSERT_EQ(run("render " + project + " -o plain_" + out + " --size 300x300 --view front"), 0);
  ASSERT_EQ(run("apply " + project + " target-add file=" + std::string(HEXFORGE_SOURCE_DIR) +
                "/examples/targets/sphere.obj translate=0.5,0.5,0.5 scale=1.5"),
            0);
  ASSERT_EQ(run("render " + project + " -o " + out + " --size 300x300 --view front"), 0);
  QImage plain(QString::fromStdString("plain_" + out)), image(QString::fromStdString(out));
  ASSERT_FALSE(image.isNull());
  // The sphere (radius 1.5) is fitted into view: the background remains at the corner,
  // the sphere veils the ring around the much smaller cube.
  const QColor bg = image.pixelColor(0, 0);
  EXPECT_EQ(bg, plain.pixelColor(0, 0));
  const QColor ring = image.pixelColor(150, 40);
  EXPECT_EQ(ring.alpha(), 255);
  EXPECT_GT(ring.blue() - ring.red(), 30) << "blue veil expected, got " << ring.name().toStdString();
  EXPECT_GT(pixelStats(image).mesh, pixelStats(plain).mesh * 0.3);  // the cube still shows
  for (int y = 0; y < image.height(); y += 10)
    for (int x = 0; x < image.width(); x += 10) ASSERT_EQ(image.pixelColor(x, y).alpha(), 255) << x << "," << y;
}

TEST(RenderCommand, RefusesBadArgumentsWithOneLine) {
  EXPECT_NE(run(std::string("render ") + HEXFORGE_SOURCE_DIR + "/examples/models/Cogwheel1.mesh -o x.png --size 12by3"), 0);
  EXPECT_NE(run(std::string("render ") + HEXFORGE_SOURCE_DIR + "/examples/models/Cogwheel1.mesh -o x.png --view sideways"), 0);
  EXPECT_NE(run("render missing.mesh -o x.png"), 0);
  EXPECT_FALSE(std::filesystem::exists("x.png"));
}

}  // namespace

namespace {

TEST(RenderCommand, NoArgumentsWithoutADisplayPrintsHelpInsteadOfTheWindow) {
  const std::string command = std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + HEXFORGE_EXE;
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  EXPECT_EQ(::pclose(pipe), 0);
  EXPECT_NE(out.find("render"), std::string::npos) << out;
  EXPECT_NE(out.find("gui"), std::string::npos) << out;
}

}  // namespace
