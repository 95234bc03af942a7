// The Target dock edits targets only through events (add a file, remove, a typed move: one
// core.target-transform each), all undoable; Show, colour and opacity are view settings
// (no event). The viewport draws targets from buffers rebuilt only when a target changes.
// core.project of the whole mesh goes to the worker by the mesh's size (its estimate
// reports no growth), and "Project…" opens its panel with the target filled in.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTreeWidget>

#include "hexforge/gui/operator_panel.hpp"
#include "hexforge/gui/operator_runner.hpp"
#include "hexforge/gui/targets_panel.hpp"
#include "hexforge/kernel/document_state.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

// A box from (-1, -1, -1) to (2, 2, 2), around the unit cube: 8 points, 12 triangles.
std::filesystem::path writeBoxObj(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto path = dir / "box.obj";
  std::ofstream f(path);
  for (int i = 0; i < 8; ++i) f << "v " << (i & 1 ? 2 : -1) << ' ' << (i & 2 ? 2 : -1) << ' ' << (i & 4 ? 2 : -1) << '\n';
  const int quads[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
  for (const auto& q : quads) f << "f " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
  return path;
}

class TargetsPanelTest : public WindowFixture {
 protected:
  TargetsPanelTest() : WindowFixture(QSize(1000, 700)) {}
  void SetUp() override {
    WindowFixture::SetUp();
    static std::atomic<int> serial{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("hexforge-targets-panel-" + std::to_string(::getpid()) + "-" + std::to_string(serial++));
    box_ = writeBoxObj(dir_);
    // The Targets tab brought to front, as a user clicks it (a hidden tab does not refresh).
    auto* dock = qobject_cast<QDockWidget*>(panel()->parentWidget());
    ASSERT_NE(dock, nullptr);
    dock->raise();
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->isVisible(); }, 5000));
  }
  void TearDown() override {
    WindowFixture::TearDown();
    std::filesystem::remove_all(dir_);
  }
  TargetsPanel* panel() const { return window->targetsPanel(); }
  // "name triangles shown" per row.
  std::vector<std::string> rows() const {
    std::vector<std::string> out;
    QTreeWidget* list = panel()->list();
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
      const QTreeWidgetItem* item = list->topLevelItem(i);
      out.push_back((item->text(0) + " " + item->text(1) + (item->checkState(0) == Qt::Checked ? " shown" : " hidden"))
                        .toStdString());
    }
    return out;
  }
  std::size_t events() const { return session->document().history().size(); }
  const Target* target(const std::string& name) const { return session->document().state().findTarget(name); }

  std::filesystem::path dir_, box_;
};

TEST_F(TargetsPanelTest, AddRemoveAndUndoThroughEvents) {
  EXPECT_TRUE(rows().empty());
  const std::size_t before = events();
  ASSERT_TRUE(panel()->addFile(QString::fromStdString(box_.string())));
  EXPECT_EQ(rows(), (std::vector<std::string>{"box 12 shown"}));
  EXPECT_EQ(events(), before + 1);
  ASSERT_TRUE(panel()->removeTarget("box"));
  EXPECT_TRUE(rows().empty());
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(rows(), (std::vector<std::string>{"box 12 shown"}));
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(rows().empty());
  key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(rows(), (std::vector<std::string>{"box 12 shown"}));
  // A broken file is refused with its line; nothing changes.
  const auto bad = dir_ / "bad.obj";
  std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n";
  const std::size_t now = events();
  QSignalSpy error(panel(), &TargetsPanel::error);
  EXPECT_FALSE(panel()->addFile(QString::fromStdString(bad.string())));
  ASSERT_EQ(error.count(), 1);
  EXPECT_TRUE(error.at(0).at(0).toString().contains("bad.obj:3")) << error.at(0).at(0).toString().toStdString();
  EXPECT_EQ(events(), now);
}

TEST_F(TargetsPanelTest, ATypedMoveIsOneEventAndChangesThePlacement) {
  ASSERT_TRUE(panel()->addFile(QString::fromStdString(box_.string())));
  panel()->selectTarget("box");
  panel()->translateField(0)->setValue(1);
  panel()->translateField(2)->setValue(-0.5);
  panel()->scaleField()->setValue(2);
  const std::size_t before = events();
  QTest::mouseClick(panel()->findChild<QPushButton*>("targets:move"), Qt::LeftButton);
  EXPECT_EQ(events(), before + 1);
  EXPECT_EQ(session->document().history().event(session->document().head()).operatorId, "core.target-transform");
  Placement expected;
  expected.rows = {2, 0, 0, 1, 0, 2, 0, 0, 0, 0, 2, -0.5};
  ASSERT_NE(target("box"), nullptr);
  EXPECT_EQ(target("box")->placement, expected);
  // The fields are back at "no move": clicking again refuses, no event.
  EXPECT_EQ(panel()->scaleField()->value(), 1.0);
  EXPECT_EQ(panel()->translateField(0)->value(), 0.0);
  EXPECT_FALSE(panel()->moveByFields());
  EXPECT_EQ(events(), before + 1);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_TRUE(target("box")->placement.isIdentity());
}

TEST_F(TargetsPanelTest, ShowColourAndOpacityAreViewSettingsNotEvents) {
  ASSERT_TRUE(panel()->addFile(QString::fromStdString(box_.string())));
  const std::size_t before = events();
  const std::uint32_t id = target("box")->id;
  // Unchecking the row's box, as a click does.
  panel()->list()->topLevelItem(0)->setCheckState(0, Qt::Unchecked);
  EXPECT_FALSE(viewport()->targetDisplay().look(id).shown);
  EXPECT_EQ(rows(), (std::vector<std::string>{"box 12 hidden"}));
  panel()->setColour("box", QColor(200, 40, 40));
  panel()->setOpacity("box", 0.8);
  EXPECT_EQ(viewport()->targetDisplay().look(id).colour, QColor(200, 40, 40));
  EXPECT_EQ(viewport()->targetDisplay().look(id).opacity, 0.8);
  EXPECT_EQ(events(), before);
  // The look stays with the target through an undo and redo of its move.
  ASSERT_TRUE(panel()->moveTarget("box", Vec3(1, 0, 0), Vec3(0, 0, 0), 1));
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(rows(), (std::vector<std::string>{"box 12 hidden"}));
}

TEST_F(TargetsPanelTest, TheViewportDrawsTargetsAndRebuildsThemOnlyWhenTheyChange) {
  viewport()->setStandardView("front");
  ASSERT_TRUE(panel()->addFile(QString::fromStdString(box_.string())));
  viewport()->fitAll();  // the box is three times the cube: fit frames it too
  const QImage withTarget = viewport()->grabFramebuffer();
  const TargetRenderer& renderer = viewport()->targetRenderer();
  EXPECT_EQ(renderer.builds(), 1u);
  // The target veils the background round the cube.
  const QPoint corner(viewport()->width() / 2 - viewport()->height() / 4, viewport()->height() / 2);
  const QColor background = viewport()->style().background;
  EXPECT_NE(withTarget.pixelColor(corner), background);
  // A mesh edit and its undo: no rebuild.
  hoverCentre();
  key(Qt::Key_H);
  viewport()->grabFramebuffer();
  key(Qt::Key_Z, Qt::ControlModifier);
  viewport()->grabFramebuffer();
  EXPECT_EQ(renderer.builds(), 1u);
  // A move: one rebuild.
  ASSERT_TRUE(panel()->moveTarget("box", Vec3(0, 0, 0.25), Vec3(0, 0, 0), 1));
  viewport()->grabFramebuffer();
  EXPECT_EQ(renderer.builds(), 2u);
  // Hidden: the background shows as without it.
  panel()->setShown("box", false);
  viewport()->fitAll();
  const QImage hidden = viewport()->grabFramebuffer();
  EXPECT_EQ(hidden.pixelColor(corner), background);
}

TEST_F(TargetsPanelTest, ProjectOpensItsPanelWithTheTargetFilledIn) {
  // Projection and untangling are operators like the others: in the Mesh menu and Tools.
  for (const char* id : {"core.project", "core.untangle", "core.target-add"}) {
    ASSERT_NE(window->operatorAction(id), nullptr) << id;
    EXPECT_TRUE(window->operatorAction(id)->isEnabled()) << id;
  }
  ASSERT_TRUE(panel()->addFile(QString::fromStdString(box_.string()), "shell"));
  panel()->selectTarget("shell");
  QTest::mouseClick(panel()->findChild<QPushButton*>("targets:project"), Qt::LeftButton);
  OperatorPanel* op = window->operatorPanel();
  ASSERT_NE(op->currentOperator(), nullptr);
  EXPECT_EQ(op->currentOperator()->declaration().id, "core.project");
  EXPECT_EQ(session->activeOperator(), op->currentOperator());
  auto* field = qobject_cast<QLineEdit*>(op->parameterWidget("target"));
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(field->text(), "shell");
  EXPECT_EQ(std::get<std::string>(op->parameters().at("target")), "shell");
  EXPECT_FALSE(op->previewing()) << "filling in the name runs no projection";
}

// core.project's estimate says it makes nothing new; the runner counts the whole mesh for
// it, so a mesh at the threshold projects on the worker (progress, Cancel), not here.
TEST_F(TargetsPanelTest, ProjectingTheWholeMeshGoesToTheWorkerByItsSize) {
  EXPECT_EQ(OperatorRunner::workOf({.newHexes = 0, .newVertices = 0, .liveHexesAfter = 5000}, {}), 5000u);
  EXPECT_EQ(OperatorRunner::workOf({.newHexes = 0, .newVertices = 0, .liveHexesAfter = 5000}, {.hexes = {3}}), 0u);
  EXPECT_EQ(OperatorRunner::workOf({.newHexes = 26, .newVertices = 56, .liveHexesAfter = 5000}, {}), 82u);
  const auto sphere = std::filesystem::path(HEXFORGE_SOURCE_DIR) / "examples/targets/sphere.obj";
  ASSERT_TRUE(session->runner().applyWith(*session->registry().find("core.target-add"),
                                          {{"file", sphere.string()}, {"translate", Vec3(0.5, 0.5, 0.5)}, {"scale", 0.7}},
                                          {}, nullptr));
  settle();
  ASSERT_TRUE(session->runner().applyWith(*session->registry().find("core.pad"), {}, {}, nullptr));
  settle();
  const std::size_t hexes = session->document().mesh().liveHexCount();
  ASSERT_GT(hexes, 1u);
  session->setAsyncThreshold(hexes);
  QSignalSpy busy(session.get(), &Session::busyChanged);
  const std::size_t before = events();
  ASSERT_TRUE(session->runner().applyWith(*session->registry().find("core.project"), {{"iterations", std::int64_t(2)}},
                                          {}, nullptr));
  auto* dialog = window->findChild<QProgressDialog*>("progress");
  ASSERT_NE(dialog, nullptr) << "a worker job shows its progress";
  EXPECT_TRUE(dialog->labelText().startsWith("Running Project onto target")) << dialog->labelText().toStdString();
  EXPECT_NE(dialog->findChild<QPushButton*>(), nullptr) << "and can be cancelled";
  ASSERT_TRUE(QTest::qWaitFor([&] { return busy.count() == 2; }, 60000));
  EXPECT_TRUE(busy.at(0).at(0).toBool());
  EXPECT_EQ(events(), before + 1);
  EXPECT_EQ(session->document().history().event(session->document().head()).operatorId, "core.project");
  // One hex fewer than the threshold: a whole-mesh run stays on the GUI thread.
  session->setAsyncThreshold(hexes + 1);
  QSignalSpy quiet(session.get(), &Session::busyChanged);
  // (Refused or not — nothing may be inverted — it ran here.)
  session->runner().applyWith(*session->registry().find("core.untangle"), {}, {}, nullptr);
  EXPECT_EQ(quiet.count(), 0);
}

}  // namespace
}  // namespace hexforge::gui
