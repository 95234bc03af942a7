// The modal transform tools (G / R / S) driven by real key and mouse events: typed
// values become exactly core.transform's parameters, one confirm is one event, Esc and a
// right click leave the mesh bit for bit as it was, a refused value keeps the last valid
// preview; the face loop (Alt+click) and the panel's live preview.

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTest>

#include "hexforge/gui/face_loop.hpp"
#include "hexforge/gui/operator_panel.hpp"
#include "hexforge/gui/selection_geometry.hpp"
#include "hexforge/gui/transform_tool.hpp"
#include "hexforge/kernel/grid.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

class TransformToolTest : public WindowFixture {
 protected:
  TransformToolTest() : WindowFixture(QSize(1000, 700)) {}

  const Mesh& mesh() const { return session->document().mesh(); }
  std::size_t events() const { return session->document().history().size(); }
  ToolMode* tool() const {
    ToolMode* t = viewport()->tool();
    return t && t->active() ? t : nullptr;
  }
  void type(const char* text) {
    for (const char* c = text; *c; ++c) {
      if (*c == '.') key(Qt::Key_Period);
      else if (*c == '-') key(Qt::Key_Minus);
      else key(Qt::Key_0 + (*c - '0'));
    }
  }
  // Until the coalesced preview (one per frame) has run: a software-rendered frame can
  // take longer than the frame timer.
  void waitForPreview() {
    ASSERT_TRUE(QTest::qWaitFor([&] { return !session->runner().previewPending(); }, 5000));
  }
  // Mouse motion while a tool runs, then the preview it asked for.
  void dragTo(QPoint p) {
    QTest::mouseMove(viewport(), p);
    QCoreApplication::processEvents();
    waitForPreview();
  }
  // The top face of the unit cube (f1: vertices 4 5 6 7, z = 1).
  void selectTopFace() { session->setSelection(Selection{.faces = {FaceRef{0, 1}}}); }
};

TEST_F(TransformToolTest, GrabLockXTypeHalfEnterIsOneTranslateEventAndUndoIsBitExact) {
  selectTopFace();
  const std::vector<Vec3> before = mesh().positions();
  const std::uint64_t hash = mesh().stateHash();
  const std::size_t n = events();
  hoverCentre();
  key(Qt::Key_G);
  ASSERT_NE(tool(), nullptr) << "G did not start the grab tool";
  dragTo(centre() + QPoint(40, -25));
  EXPECT_TRUE(session->runner().previewing()) << "the preview does not follow the mouse";
  EXPECT_EQ(events(), n) << "a preview made an event";
  key(Qt::Key_X);
  type("0.5");
  const QString status = tool()->status();
  EXPECT_TRUE(status.contains("Grab") && status.contains("X") && status.contains("0.5")) << status.toStdString();
  key(Qt::Key_Return);
  EXPECT_EQ(tool(), nullptr);
  ASSERT_EQ(events(), n + 1) << "one confirm must be exactly one event";
  const Event& e = session->document().history().event(session->document().head());
  EXPECT_EQ(e.operatorId, "core.transform");
  EXPECT_EQ(std::get<std::string>(e.parameters.at("mode")), "translate");
  EXPECT_EQ(std::get<Vec3>(e.parameters.at("by")), Vec3(0.5, 0, 0));
  const auto top = mesh().faceVertices(FaceRef{0, 1});
  for (VertexId v = 0; v < before.size(); ++v) {
    const bool moved = std::find(top.begin(), top.end(), v) != top.end();
    EXPECT_EQ(mesh().position(v), moved ? Vec3(before[v] + Vec3(0.5, 0, 0)) : before[v]) << "vertex " << v;
  }
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(mesh().positions(), before);
  EXPECT_EQ(mesh().stateHash(), hash);
}

TEST_F(TransformToolTest, EscapeCancelsBitExactWithoutAnEventAndKeepsTheSelection) {
  selectTopFace();
  const std::vector<Vec3> before = mesh().positions();
  const std::uint64_t hash = mesh().stateHash();
  const std::size_t n = events();
  hoverCentre();
  key(Qt::Key_G);
  ASSERT_NE(tool(), nullptr);
  dragTo(centre() + QPoint(37, 21));
  dragTo(centre() + QPoint(61, -13));
  ASSERT_TRUE(session->runner().previewing());
  EXPECT_NE(mesh().positions(), before);
  key(Qt::Key_Escape);  // the tool's, not "clear selection"
  EXPECT_EQ(tool(), nullptr);
  EXPECT_FALSE(session->runner().previewing());
  EXPECT_EQ(mesh().positions(), before);
  EXPECT_EQ(mesh().stateHash(), hash);
  EXPECT_EQ(events(), n);
  EXPECT_EQ(session->selection().faces.size(), 1u) << "Esc in the tool must not clear the selection";
}

TEST_F(TransformToolTest, RightClickCancels) {
  selectTopFace();
  const std::vector<Vec3> before = mesh().positions();
  const std::size_t n = events();
  hoverCentre();
  key(Qt::Key_G);
  ASSERT_NE(tool(), nullptr);
  dragTo(centre() + QPoint(-30, 30));
  ASSERT_TRUE(session->runner().previewing());
  QTest::mouseClick(viewport(), Qt::RightButton, Qt::NoModifier, centre() + QPoint(-30, 30));
  QCoreApplication::processEvents();
  EXPECT_EQ(tool(), nullptr);
  EXPECT_EQ(mesh().positions(), before);
  EXPECT_EQ(events(), n);
}

TEST_F(TransformToolTest, LeftClickConfirmsTheMouseValue) {
  selectTopFace();
  const std::size_t n = events();
  hoverCentre();
  key(Qt::Key_G);
  dragTo(centre() + QPoint(40, 0));
  ASSERT_TRUE(session->runner().previewing());
  QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, centre() + QPoint(40, 0));
  QCoreApplication::processEvents();
  EXPECT_EQ(tool(), nullptr);
  ASSERT_EQ(events(), n + 1);
  // Seen from the front, a move to the right is +x in the view plane.
  const Vec3 by = std::get<Vec3>(session->document().history().event(session->document().head()).parameters.at("by"));
  EXPECT_GT(by.x(), 0.01);
  EXPECT_NEAR(by.y(), 0, 1e-9);
}

TEST_F(TransformToolTest, RotateAboutZTyped90) {
  session->setSelection(Selection{.hexes = {0}});
  key(Qt::Key_R);
  ASSERT_NE(tool(), nullptr);
  key(Qt::Key_Z);
  type("90");
  key(Qt::Key_Enter);
  const Event& e = session->document().history().event(session->document().head());
  ASSERT_EQ(e.operatorId, "core.transform");
  EXPECT_EQ(std::get<std::string>(e.parameters.at("mode")), "rotate");
  EXPECT_EQ(std::get<double>(e.parameters.at("angle")), 90.0);
  EXPECT_EQ(std::get<Vec3>(e.parameters.at("axis")), Vec3(0, 0, 1));
  // Counter-clockwise about +z through the centre (0.5, 0.5, 0.5): (0,0,0) -> (1,0,0).
  const VertexId v0 = mesh().vertices(0)[0];
  EXPECT_LT((mesh().position(v0) - Vec3(1, 0, 0)).norm(), 1e-12);
}

TEST_F(TransformToolTest, ScaleTyped2AboutTheCentroid) {
  session->setSelection(Selection{.hexes = {0}});
  key(Qt::Key_S);
  ASSERT_NE(tool(), nullptr);
  type("2");
  key(Qt::Key_Return);
  const Event& e = session->document().history().event(session->document().head());
  ASSERT_EQ(e.operatorId, "core.transform");
  EXPECT_EQ(std::get<std::string>(e.parameters.at("mode")), "scale");
  EXPECT_EQ(std::get<Vec3>(e.parameters.at("factor")), Vec3(2, 2, 2));
  EXPECT_EQ(mesh().position(mesh().vertices(0)[0]), Vec3(-0.5, -0.5, -0.5));
  EXPECT_EQ(mesh().position(mesh().vertices(0)[6]), Vec3(1.5, 1.5, 1.5));
}

TEST_F(TransformToolTest, ARefusedValueKeepsTheLastValidPreviewAndCannotBeConfirmed) {
  selectTopFace();
  const std::size_t n = events();
  const auto top = mesh().faceVertices(FaceRef{0, 1});
  key(Qt::Key_G);
  ASSERT_NE(tool(), nullptr);
  key(Qt::Key_Z);
  type("2");
  waitForPreview();
  EXPECT_EQ(mesh().position(top[0]).z(), 3.0);
  type("-");  // -2: the top below the bottom, every hex corner inverted
  waitForPreview();
  EXPECT_FALSE(session->runner().previewError().empty());
  EXPECT_TRUE(session->runner().previewing());
  EXPECT_EQ(mesh().position(top[0]).z(), 3.0) << "the last valid preview must stay on screen";
  EXPECT_TRUE(tool()->status().contains("refused")) << tool()->status().toStdString();
  key(Qt::Key_Return);
  ASSERT_NE(tool(), nullptr) << "a refused value was confirmed";
  EXPECT_EQ(events(), n);
  type("-");  // 2 again
  key(Qt::Key_Return);
  EXPECT_EQ(tool(), nullptr);
  ASSERT_EQ(events(), n + 1);
  EXPECT_EQ(std::get<Vec3>(session->document().history().event(session->document().head()).parameters.at("by")),
            Vec3(0, 0, 2));
}

TEST_F(TransformToolTest, SameAxisKeyCyclesWorldLocalFree) {
  selectTopFace();
  key(Qt::Key_G);
  auto* t = dynamic_cast<TransformTool*>(tool());
  ASSERT_NE(t, nullptr);
  key(Qt::Key_Z);
  EXPECT_EQ(t->axis(), 2);
  EXPECT_FALSE(t->localAxis());
  key(Qt::Key_Z);
  EXPECT_TRUE(t->localAxis());
  key(Qt::Key_Z);
  EXPECT_EQ(t->axis(), -1);
  // Local Z of a face is its normal: for the top face, +z.
  key(Qt::Key_X);
  key(Qt::Key_X);
  EXPECT_TRUE(t->localAxis());
  key(Qt::Key_Escape);
  const Eigen::Matrix3d frame = localAxes(mesh(), selectionVertices(mesh(), session->selection()));
  EXPECT_LT((frame.col(2) - Vec3(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT(std::abs(frame.determinant() - 1), 1e-12);
}

TEST_F(TransformToolTest, NothingSelectedOrHoveredRefusesToStart) {
  session->clearSelection();
  moveMouseTo(QPoint(5, 5));  // empty background
  session->setHover(std::nullopt);
  key(Qt::Key_G);
  EXPECT_EQ(tool(), nullptr);
}

TEST_F(TransformToolTest, ShortcutsListTheModalKeys) {
  bool grab = false, rotate = false, scale = false, typed = false;
  for (const auto& [keys, what] : window->shortcutRows()) {
    grab |= keys == "G" && what.contains("Grab");
    rotate |= keys == "R" && what.contains("Rotate");
    scale |= keys == "S" && what.contains("Scale");
    typed |= what.contains("type the exact");
  }
  EXPECT_TRUE(grab && rotate && scale && typed);
}

TEST_F(TransformToolTest, AltClickSelectsTheFaceLoopAroundTheCube) {
  hoverCentre();
  QTest::mouseClick(viewport(), Qt::LeftButton, Qt::AltModifier, centre());
  QCoreApplication::processEvents();
  EXPECT_EQ(session->selection().faces.size(), 4u);
  EXPECT_EQ(session->selection().vertices.size(), 8u);
}

// The same loop from the keyboard: window managers take Alt+click for moving windows.
TEST_F(TransformToolTest, TheLKeySelectsTheFaceLoopUnderTheCursorAndShiftLAddsOne) {
  hoverCentre();
  key(Qt::Key_L);
  EXPECT_EQ(session->selection().faces.size(), 4u);
  EXPECT_EQ(session->selection().vertices.size(), 8u);
  key(Qt::Key_L, Qt::ShiftModifier);  // the same loop again: nothing new
  EXPECT_EQ(session->selection().faces.size(), 4u);
}

TEST_F(TransformToolTest, PanelPreviewsWhileItsFieldsChangeAndApplyConfirmsIt) {
  auto* tools = window->findChild<QListWidget*>("tools");
  for (int i = 0; i < tools->count(); ++i)
    if (tools->item(i)->data(Qt::UserRole).toString() == "core.transform") tools->setCurrentRow(i);
  OperatorPanel* panel = window->operatorPanel();
  ASSERT_TRUE(panel->previewBox()->isChecked());
  session->setSelection(Selection{.hexes = {0}});
  const std::vector<Vec3> before = mesh().positions();
  const std::size_t n = events();
  panel->parameterWidget("by")->findChild<QDoubleSpinBox*>("z")->setValue(0.25);
  waitForPreview();
  EXPECT_TRUE(panel->previewing()) << panel->findChild<QLabel*>("preview-note")->text().toStdString() << " / "
                                  << session->runner().previewError();
  EXPECT_EQ(mesh().position(mesh().vertices(0)[0]).z(), 0.25);
  EXPECT_EQ(events(), n);
  // Another selection: the preview was of the old one, and goes.
  session->setSelection(Selection{.vertices = {mesh().vertices(0)[0]}});
  EXPECT_FALSE(session->runner().previewing());
  EXPECT_EQ(mesh().positions(), before);
  session->setSelection(Selection{.hexes = {0}});
  panel->parameterWidget("by")->findChild<QDoubleSpinBox*>("z")->setValue(0.5);
  waitForPreview();
  QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
  ASSERT_EQ(events(), n + 1);
  EXPECT_EQ(std::get<Vec3>(session->document().history().event(session->document().head()).parameters.at("by")),
            Vec3(0, 0, 0.5));
  EXPECT_EQ(mesh().position(mesh().vertices(0)[0]).z(), 0.5);
}

// ---- face loops on a grid (no window needed, but cheap here) ----

TEST(FaceLoop, RingsOfA3x2x1GridHaveExactCounts) {
  const Document d(makeGrid(3, 2, 1));
  const Mesh& m = d.mesh();
  const FaceRef front{0, 2};  // hex 0's y = 0 face: corners 0 1 5 4
  const auto& hv = m.vertices(0);
  // Across the bottom edge (corners 0-1, along x): the ring around the x axis.
  const FaceLoop aroundX = faceLoop(m, front, hv[0], hv[1]);
  EXPECT_TRUE(aroundX.closed);
  EXPECT_EQ(aroundX.faces.size(), 6u);  // front 1 + bottom 2 + back 1 + top 2
  EXPECT_EQ(aroundX.vertices.size(), 12u);
  // Across the vertical edge (corners 1-5): the band around the z axis.
  const FaceLoop aroundZ = faceLoop(m, front, hv[1], hv[5]);
  EXPECT_TRUE(aroundZ.closed);
  EXPECT_EQ(aroundZ.faces.size(), 10u);  // front 3 + right 2 + back 3 + left 2
  EXPECT_EQ(aroundZ.vertices.size(), 20u);
  for (const FaceRef& f : aroundZ.faces) EXPECT_TRUE(m.isBoundaryFace(f));
  // Not an edge of the face: nothing.
  EXPECT_TRUE(faceLoop(m, front, hv[0], hv[6]).faces.empty());
  // An open strip: only the front faces count as surface; it stops at their ends.
  const FaceLoop strip = faceLoop(m, front, hv[1], hv[5], [&](FaceRef f) {
    if (!m.isBoundaryFace(f)) return false;
    const auto q = m.faceVertices(f);
    for (VertexId v : q)
      if (m.position(v).y() != 0) return false;
    return true;
  });
  EXPECT_FALSE(strip.closed);
  EXPECT_EQ(strip.faces.size(), 3u);
  EXPECT_EQ(strip.vertices.size(), 8u);
}

}  // namespace
}  // namespace hexforge::gui
