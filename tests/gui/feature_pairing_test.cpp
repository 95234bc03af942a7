// Feature curves in the window: a cylinder target's sharp rims are listed in the Target
// dock and drawn in their colours; C (or a double-click) on the padded cube's top face at
// its rim selects the rim square; "Pair with selection" makes one core.feature-pair event
// with the rim's vertices, listed with its colour, undone and redone with the dock
// following; Unpair ends it. The curves' line buffers are built once per target change,
// never by a mesh edit, and the sharp curves are computed once per blob.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <QDockWidget>
#include <QPushButton>
#include <QTest>
#include <QTreeWidget>

#include "hexforge/gui/feature_geometry.hpp"
#include "hexforge/gui/targets_panel.hpp"
#include "hexforge/kernel/document_state.hpp"
#include "target_shapes.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

// A closed cylinder of radius 1, z in [0, 2], 16 around (its side is smooth at 30°: the two
// rims are its only sharp curves), as OBJ.
std::filesystem::path writeCylinderObj(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto path = dir / "cylinder.obj";
  const TriangleSurface s = test::cylinder(1, 2, 16, 2, 2);
  std::ofstream f(path);
  f.precision(17);
  for (const Vec3& p : s.points) f << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& t : s.triangles) f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return path;
}

class FeaturePairingTest : public WindowFixture {
 protected:
  FeaturePairingTest() : WindowFixture(QSize(1000, 800)) {}
  void SetUp() override {
    WindowFixture::SetUp();
    static std::atomic<int> serial{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("hexforge-feature-pairing-" + std::to_string(::getpid()) + "-" + std::to_string(serial++));
    cylinder_ = writeCylinderObj(dir_);
    auto* dock = qobject_cast<QDockWidget*>(panel()->parentWidget());
    ASSERT_NE(dock, nullptr);
    dock->raise();
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->isVisible(); }, 5000));
    // The HexBox set-up: the unit cube padded, inside the cylinder (radius 0.8 about the
    // cube's axis, z from -0.3 to 1.3).
    ASSERT_TRUE(session->runner().applyWith(*session->registry().find("core.pad"), {}, {}, nullptr));
    settle();
    ASSERT_TRUE(session->runner().applyWith(
        *session->registry().find("core.target-add"),
        {{"file", cylinder_.string()}, {"translate", Vec3(0.5, 0.5, -0.3)}, {"scale", 0.8}}, {}, nullptr));
    settle();
  }
  void TearDown() override {
    WindowFixture::TearDown();
    std::filesystem::remove_all(dir_);
  }
  TargetsPanel* panel() const { return window->targetsPanel(); }
  std::size_t events() const { return session->document().history().size(); }
  std::vector<std::string> rows(QTreeWidget* list) const {
    std::vector<std::string> out;
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
      const QTreeWidgetItem* item = list->topLevelItem(i);
      std::string row;
      for (int c = 0; c < list->columnCount(); ++c) row += (c ? " | " : "") + item->text(c).toStdString();
      out.push_back(row);
    }
    return out;
  }
  // The widget pixel where a model point is drawn.
  QPoint pixelOf(const Vec3& p) {
    Camera c = viewport()->camera();
    c.setViewport(viewport()->width(), viewport()->height());
    const Vec3 s = c.project(p);
    return QPoint(int(std::lround(s.x())), int(std::lround(s.y())));
  }
  // C over the top face just inside its front rim: the rim square.
  void selectTopRim() {
    viewport()->setStandardView("iso");
    hoverAt(pixelOf(Vec3(0.5, 0.04, 1)));
    key(Qt::Key_C);
  }

  std::filesystem::path dir_, cylinder_;
};

TEST_F(FeaturePairingTest, TheDockListsTheCurvesAndPairsTheSelectedChain) {
  panel()->selectTarget("cylinder");
  EXPECT_EQ(rows(panel()->curveList()),
            (std::vector<std::string>{"nearest to the selection |  | ", "0 | closed | 16", "1 | closed | 16"}));
  selectTopRim();
  const Selection& s = session->selection();
  ASSERT_EQ(s.edges.size(), 4u) << "the padded cube's top rim: one edge a side";
  for (const auto& [a, b] : s.edges) {
    EXPECT_DOUBLE_EQ(session->document().mesh().position(a).z(), 1.0);
    EXPECT_DOUBLE_EQ(session->document().mesh().position(b).z(), 1.0);
  }
  // Pair with the nearest curve: the top rim.
  panel()->selectCurve(-1);
  const std::size_t before = events();
  QTest::mouseClick(panel()->findChild<QPushButton*>("targets:pair"), Qt::LeftButton);
  settle();
  ASSERT_EQ(events(), before + 1);
  const Event& e = session->document().history().event(session->document().head());
  EXPECT_EQ(e.operatorId, "core.feature-pair");
  ASSERT_EQ(session->document().state().featurePairs().size(), 1u);
  const FeaturePair pair = session->document().state().featurePairs()[0];
  EXPECT_EQ(pair.target, "cylinder");
  EXPECT_EQ(session->document().state().members(pair.vertexSet()).size(), 4u);
  // The nearest curve to z = 1 is the top rim (z = 1.3), not the bottom one (z = -0.3).
  const auto features = viewport()->featureCurves().features(*session->document().state().findTarget("cylinder"));
  const Vec3 onCurve = session->document().state().findTarget("cylinder")->placedPoints()[features->curves[pair.curve].points[0]];
  EXPECT_NEAR(onCurve.z(), 1.3, 1e-9);
  const std::string paired = "feature " + std::to_string(pair.id) + " | curve " + std::to_string(pair.curve) + " of cylinder | 4";
  EXPECT_EQ(rows(panel()->pairingList()), (std::vector<std::string>{paired}));
  // Undo removes it and the dock follows; redo brings it back.
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(session->document().state().featurePairs().empty());
  EXPECT_TRUE(rows(panel()->pairingList()).empty());
  key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(rows(panel()->pairingList()), (std::vector<std::string>{paired}));
  // Unpair: one event, the list empty again.
  const std::size_t paired_events = events();
  QTest::mouseClick(panel()->findChild<QPushButton*>("targets:unpair"), Qt::LeftButton);
  settle();
  EXPECT_EQ(events(), paired_events + 1);
  EXPECT_EQ(session->document().history().event(session->document().head()).operatorId, "core.feature-unpair");
  EXPECT_TRUE(rows(panel()->pairingList()).empty());
  // With nothing selected the button refuses: no event.
  session->clearSelection();
  EXPECT_FALSE(panel()->pairByList());
  EXPECT_EQ(events(), paired_events + 1);
}

TEST_F(FeaturePairingTest, CurvesAreDrawnAndNotRebuiltByAMeshEdit) {
  viewport()->setStandardView("front");
  viewport()->fitAll();
  const QImage image = viewport()->grabFramebuffer();
  const FeatureRenderer& renderer = viewport()->featureRenderer();
  EXPECT_EQ(renderer.builds(), 1u);
  EXPECT_EQ(viewport()->featureCurves().computations(), 1u);
  // The rims are drawn in the palette's first two colours (curves 0 and 1), over the veil.
  auto count = [&](const QImage& img, std::size_t paletteIndex) {
    const auto rgb = featurePaletteColour(paletteIndex);
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const QColor c = img.pixelColor(x, y);
        if (std::abs(c.red() - rgb[0]) < 8 && std::abs(c.green() - rgb[1]) < 8 && std::abs(c.blue() - rgb[2]) < 8) ++n;
      }
    return n;
  };
  EXPECT_GT(count(image, 0), 100);
  EXPECT_GT(count(image, 1), 100);
  // A mesh edit and its undo: neither a line buffer nor a curve computation.
  hoverCentre();
  key(Qt::Key_H);
  viewport()->grabFramebuffer();
  key(Qt::Key_Z, Qt::ControlModifier);
  viewport()->grabFramebuffer();
  EXPECT_EQ(renderer.builds(), 1u);
  EXPECT_EQ(viewport()->featureCurves().computations(), 1u);
  // A move: the lines again (placed points), the curves not (same blob).
  ASSERT_TRUE(panel()->moveTarget("cylinder", Vec3(0, 0, 0.1), Vec3(0, 0, 0), 1));
  viewport()->grabFramebuffer();
  EXPECT_EQ(renderer.builds(), 2u);
  EXPECT_EQ(viewport()->featureCurves().computations(), 1u);
  // Hidden target: its curves go too.
  panel()->setShown("cylinder", false);
  const QImage hidden = viewport()->grabFramebuffer();
  EXPECT_EQ(count(hidden, 0), 0);
}

}  // namespace
}  // namespace hexforge::gui
