// Edges drawn by the fragment shader (no line geometry): thin dark lines exactly where
// the shown quads meet, none across a quad.

#include <gtest/gtest.h>

#include <QImage>

#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

class RenderEdgesTest : public WindowFixture {
 protected:
  RenderEdgesTest() : WindowFixture(QSize(1000, 700)) {}
};

TEST_F(RenderEdgesTest, TheFrontFaceOfARefinedCubeShowsItsThreeByThreeGrid) {
  hoverCentre();
  key(Qt::Key_H);  // the front face becomes 3×3 quads
  ASSERT_EQ(session->document().mesh().liveHexCount(), 27u);
  session->setHover(std::nullopt);
  const QImage img = viewport()->grabFramebuffer();
  const int y = img.height() / 2 + img.height() / 12;  // the middle row of quads, off the hover
  const QColor bg = viewport()->style().background;
  auto isBackground = [&](const QColor& c) {
    return std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()) + std::abs(c.blue() - bg.blue()) < 12;
  };
  int left = 0, right = img.width() - 1;
  while (left < img.width() && isBackground(img.pixelColor(left, y))) ++left;
  while (right > left && isBackground(img.pixelColor(right, y))) --right;
  ASSERT_GT(right - left, img.width() / 4) << "the cube is in view";
  // Dark runs strictly inside the silhouette: the two inner vertical edges.
  std::vector<int> widths;
  int run = 0;
  for (int x = left + 4; x <= right - 4; ++x) {
    const bool dark = img.pixelColor(x, y).lightness() < 110;
    if (dark) ++run;
    else if (run) widths.push_back(run), run = 0;
  }
  if (run) widths.push_back(run);
  ASSERT_EQ(widths.size(), 2u);
  for (int w : widths) EXPECT_LE(w, 3) << "a thin line";
}

}  // namespace
}  // namespace hexforge::gui
