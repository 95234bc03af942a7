// Hover is picked again at the cursor after every change that moves what lies under it
// — the view, the camera, the mesh — before the next shortcut acts (issue 11, GUI): the
// cursor never moves in these tests after the first hover.

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include "hexforge/kernel/mesh.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

class HoverRepickTest : public WindowFixture {
 protected:
  HoverRepickTest() : WindowFixture(QSize(1000, 700)) {}
  std::size_t hexes() const { return session->document().mesh().liveHexCount(); }
  double maxCoordinate(int axis) const {
    const Mesh& m = session->document().mesh();
    double out = -1e300;
    for (VertexId v = 0; v < m.vertexCount(); ++v)
      if (m.isVertexLive(v)) out = std::max(out, m.position(v)[axis]);
    return out;
  }
  // Real wheel events at the cursor: zooms out so that a column of new hexes stays in
  // front of the eye.
  void wheelOut(int steps) {
    for (int i = 0; i < steps; ++i) {
      const QPointF at = centre();
      QWheelEvent e(at, viewport()->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
      QCoreApplication::sendEvent(viewport(), &e);
    }
  }
};

TEST_F(HoverRepickTest, AViewChangeByKeyRepicksUnderTheStillCursor) {
  hoverCentre();
  ASSERT_EQ(session->hover()->face, (FaceRef{0, 2}));  // front view: the front face
  key(Qt::Key_6, Qt::AltModifier);                     // top view, the mouse does not move
  ASSERT_TRUE(session->hover());
  EXPECT_EQ(session->hover()->face, (FaceRef{0, 1}));
  key(Qt::Key_E);
  ASSERT_EQ(hexes(), 2u);
  // The top face was extruded (upwards), not the front one.
  EXPECT_NEAR(maxCoordinate(2), 2.0, 1e-9);
  EXPECT_NEAR(maxCoordinate(1), 1.0, 1e-9);
}

TEST_F(HoverRepickTest, EEEExtrudesAColumnWithoutMovingTheMouse) {
  key(Qt::Key_6, Qt::AltModifier);
  wheelOut(10);
  hoverCentre();
  ASSERT_EQ(session->hover()->face, (FaceRef{0, 1}));
  key(Qt::Key_E);
  ASSERT_TRUE(session->hover()) << "after the first extrusion, the new top face is under the cursor";
  key(Qt::Key_E);
  key(Qt::Key_E);
  EXPECT_EQ(hexes(), 4u);
  EXPECT_NEAR(maxCoordinate(2), 4.0, 1e-9);  // a column of three on the top face
  EXPECT_NEAR(maxCoordinate(0), 1.0, 1e-9);
  // Undo by key: the hover follows the mesh back down.
  key(Qt::Key_Z, Qt::ControlModifier);
  ASSERT_TRUE(session->hover());
  key(Qt::Key_E);
  EXPECT_EQ(hexes(), 4u);
  EXPECT_NEAR(maxCoordinate(2), 4.0, 1e-9);
}

TEST_F(HoverRepickTest, FitOrthographicResizeAndLeavingRepick) {
  wheelOut(12);  // the cube shrinks to the centre of the view
  const QPoint off = centre() + QPoint(0, 150);
  moveMouseTo(off);
  EXPECT_FALSE(session->hover());
  key(Qt::Key_Home);  // fit: the cube fills the view again, under the still cursor
  ASSERT_TRUE(session->hover());
  key(Qt::Key_O);  // orthographic
  ASSERT_TRUE(session->hover());
  EXPECT_EQ(session->hover()->slot, viewport()->pickAt(off)->slot);
  QSignalSpy hovers(session.get(), &Session::hoverChanged);
  window->resize(500, 400);  // the viewport shrinks: the same pixel is now off the cube's bottom
  ASSERT_TRUE(QTest::qWaitFor([&] { return hovers.count() > 0; }, 10000));
  QEvent leave(QEvent::Leave);
  QCoreApplication::sendEvent(viewport(), &leave);
  EXPECT_FALSE(session->hover());
  EXPECT_FALSE(viewport()->cursor());
}

}  // namespace
}  // namespace hexforge::gui
