// The window driven like a user: hover a known pixel of a known camera, press the
// HexBox shortcuts, undo/redo, rectangle selection, the clipping plane, the generated
// operator panel of a third-party plugin, and a screenshot checked by pixel statistics.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>
#include <memory>

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QListWidget>
#include <QTimer>
#include <QMenu>
#include <QMessageBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QDoubleSpinBox>
#include <QImage>
#include <QPushButton>
#include <QSlider>
#include <QSignalSpy>
#include <QTest>

#include "hexforge/gui/history_panel.hpp"
#include "hexforge/gui/main_window.hpp"
#include "hexforge/gui/operator_panel.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/gui/statistics_panel.hpp"
#include "hexforge/gui/viewport.hpp"
#include "hexforge/kernel/journal_replay.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "../../gui/src/elided_label.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

class GuiTest : public WindowFixture {
 protected:
  GuiTest() : WindowFixture(QSize(1000, 700)) {}
  std::size_t hexes() const { return session->document().mesh().liveHexCount(); }
};

TEST_F(GuiTest, StartsOnTheUnitCubeInAnUnnamedProjectWithTheCoreOperators) {
  EXPECT_EQ(hexes(), 1u);
  EXPECT_TRUE(session->unnamed());
  ASSERT_NE(session->project(), nullptr);
  EXPECT_TRUE(std::filesystem::exists(session->project()->path()));
  for (const char* id : {"core.extrude", "core.refine3", "core.face-refine", "core.subdivide2", "core.remove"}) {
    ASSERT_NE(window->operatorAction(id), nullptr) << id;
    EXPECT_TRUE(window->operatorAction(id)->isEnabled()) << id;
  }
  // Q is bound to make-conforming by id: enabled exactly when a plugin provides it.
  ASSERT_NE(window->operatorAction("core.make-conforming"), nullptr);
  EXPECT_EQ(window->operatorAction("core.make-conforming")->isEnabled(),
            session->registry().find("core.make-conforming") != nullptr);
  EXPECT_EQ(window->operatorAction("core.extrude")->shortcut(), QKeySequence("E"));
  EXPECT_EQ(window->operatorAction("core.subdivide2")->shortcut(), QKeySequence("Ctrl+0"));
  EXPECT_EQ(window->operatorAction("core.remove")->shortcut(), QKeySequence(Qt::Key_Delete));
  EXPECT_TRUE(window->statusText().startsWith("1 hexes · 6 boundary faces · 0 hanging vertices · min SJ 1.000"))
      << window->statusText().toStdString();
}

TEST_F(GuiTest, PickFrontFaceAtTheCentrePixelThenExtrudeUndoRedoByKeys) {
  const auto hit = viewport()->pickAt(centre());
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->face, (FaceRef{0, 2}));  // the front view looks at f2 (y = 0)
  hoverCentre();
  ASSERT_TRUE(session->hover());
  EXPECT_EQ(session->hover()->face, (FaceRef{0, 2}));

  key(Qt::Key_E);
  EXPECT_EQ(hexes(), 2u);
  EXPECT_EQ(session->document().history().event(session->document().head()).operatorId, "core.extrude");
  // The new hex sits in front of the face (y < 0), and the surface followed the delta.
  EXPECT_EQ(session->scene().surface().quadCount(), 10u);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(hexes(), 1u);
  EXPECT_EQ(session->scene().surface().quadCount(), 6u);
  key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(hexes(), 2u);
  key(Qt::Key_Z, Qt::ControlModifier);
  key(Qt::Key_Y, Qt::ControlModifier);
  EXPECT_EQ(hexes(), 2u);
  window->refreshSummary();
  EXPECT_TRUE(window->statusText().startsWith("2 hexes · 10 boundary faces")) << window->statusText().toStdString();
  EXPECT_EQ(window->historyPanel()->layout().headPathLength(), 2u);
}

TEST_F(GuiTest, HoverAndSelectionAreHighlightedInTheImage) {
  auto centrePixel = [&] {
    const QImage img = viewport()->grabFramebuffer();
    return img.pixelColor(img.width() / 2, img.height() / 2);
  };
  session->setHover(std::nullopt);
  const QColor plain = centrePixel();
  EXPECT_LT(std::abs(plain.red() - plain.blue()), 40);  // grey-blue shading
  hoverCentre();
  const QColor hovered = centrePixel();
  EXPECT_GT(hovered.blue() - hovered.red(), 40);  // tinted blue
  QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, centre());  // no active operator: a face
  ASSERT_EQ(session->selection().faces.size(), 1u);
  EXPECT_EQ(session->selection().faces[0], (FaceRef{0, 2}));
  session->setHover(std::nullopt);
  const QColor selected = centrePixel();
  EXPECT_GT(selected.red() - selected.blue(), 80);  // orange
  // Ctrl+click removes it again.
  QTest::mouseClick(viewport(), Qt::LeftButton, Qt::ControlModifier, centre());
  EXPECT_TRUE(session->selection().empty());
}

TEST_F(GuiTest, HelpShortcutsListsTheOperatorKeys) {
  window->action("help:shortcuts")->trigger();
  auto* box = window->findChild<QMessageBox*>("shortcuts");
  ASSERT_NE(box, nullptr);
  const QString text = box->text();
  for (const char* needle : {"core.extrude", "core.refine3", "core.face-refine", "core.make-conforming", "core.subdivide2",
                             "core.remove", "Ctrl+Z", "Ctrl+Shift+Z", "Ctrl+Y", "Ctrl+O", "Ctrl+S"})
    EXPECT_TRUE(text.contains(needle)) << needle;
}

TEST_F(GuiTest, ShortcutsDialogIsGeneratedFromEveryBoundActionAndGesture) {
  window->action("help:shortcuts")->trigger();
  auto* box = window->findChild<QMessageBox*>("shortcuts");
  ASSERT_NE(box, nullptr);
  const QString text = box->text();
  // Every action the window binds a key to is listed with that key: nothing can be
  // bound without the dialog knowing.
  int bound = 0;
  for (const QAction* a : window->findChildren<QAction*>())
    for (const QKeySequence& k : a->shortcuts()) {
      ++bound;
      EXPECT_TRUE(text.contains(k.toString(QKeySequence::NativeText).toHtmlEscaped()))
          << a->objectName().toStdString() << " " << k.toString().toStdString();
    }
  EXPECT_GT(bound, 25);  // a sanity bound: the loop really saw the window's keys
  for (const char* needle : {"Alt+1", "Alt+7", "Ctrl+Shift+S", "Save project as", "Alt+drag", "clip handle", "[", "]",
                             "Clip plane forward"})
    EXPECT_TRUE(text.contains(needle)) << needle;
  for (const auto& [gesture, what] : Viewport::gestures()) EXPECT_TRUE(text.contains(gesture)) << gesture.toStdString();
}

TEST_F(GuiTest, CtrlShiftSOpensSaveAs) {
  // Ctrl+Shift+S must reach Save As whatever the platform theme says QKeySequence::SaveAs
  // is (empty on plain X11). Its file dialog is modal: a timer closes it once it is up.
  QString seen;
  QTimer closer;
  QObject::connect(&closer, &QTimer::timeout, [&] {
    if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
      seen = dialog->windowTitle();
      dialog->reject();
    }
  });
  closer.start(20);
  key(Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);  // returns when the dialog closed
  closer.stop();
  EXPECT_EQ(seen, "Save project as");
  EXPECT_TRUE(session->unnamed());  // cancelled: nothing saved
}

TEST_F(GuiTest, PanelCountsTheHoveredElementAsHoveredNotSelected) {
  auto* tools = window->findChild<QListWidget*>("tools");
  for (int i = 0; i < tools->count(); ++i)
    if (tools->item(i)->data(Qt::UserRole).toString() == "core.extrude") tools->setCurrentRow(i);
  auto* needs = window->operatorPanel()->findChild<QLabel*>("needs");
  ASSERT_NE(needs, nullptr);
  session->setHover(std::nullopt);
  EXPECT_TRUE(needs->text().endsWith("nothing selected")) << needs->text().toStdString();
  hoverCentre();
  ASSERT_TRUE(session->hover());
  EXPECT_TRUE(needs->text().contains("nothing selected, 1 hovered")) << needs->text().toStdString();
  EXPECT_FALSE(needs->text().contains("1 selected")) << needs->text().toStdString();
  QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, centre());
  ASSERT_EQ(session->selection().faces.size(), 1u);
  EXPECT_TRUE(needs->text().endsWith("1 selected")) << needs->text().toStdString();
}

TEST_F(GuiTest, OperatorPanelTitleWrapsInsteadOfBeingCutInTheNarrowDock) {
  auto* tools = window->findChild<QListWidget*>("tools");
  for (int i = 0; i < tools->count(); ++i)
    if (tools->item(i)->data(Qt::UserRole).toString() == "core.refine3") tools->setCurrentRow(i);
  auto* title = window->operatorPanel()->findChild<QLabel*>("title");
  ASSERT_NE(title, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return title->width() > 50; }, 5000));
  const QFontMetrics fm(title->font());
  ASSERT_GT(fm.horizontalAdvance(title->text()), title->contentsRect().width()) << "the dock is narrower than the title";
  // A label that cannot wrap needs its whole text's width and is cut when it gets less.
  EXPECT_LE(title->minimumSizeHint().width(), title->width());
  const int needed = fm.boundingRect(QRect(0, 0, title->contentsRect().width(), 10000), Qt::TextWordWrap, title->text()).height();
  EXPECT_TRUE(QTest::qWaitFor([&] { return title->contentsRect().height() >= needed; }, 5000))
      << title->contentsRect().height() << " < " << needed;
}

TEST_F(GuiTest, TheViewStaysFittedAsTheWindowChangesUntilTheUserNavigates) {
  viewport()->setStandardView("iso");
  auto cornersInside = [&] {
    Camera c = viewport()->camera();
    c.setViewport(viewport()->width(), viewport()->height());
    for (int i = 0; i < 8; ++i) {
      const Vec3 p = c.project(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
      if (p.x() < 0 || p.y() < 0 || p.x() > viewport()->width() || p.y() > viewport()->height()) return false;
    }
    return true;
  };
  ASSERT_TRUE(cornersInside());
  const int wide = viewport()->width();
  // Narrower: still the whole cube (fitted again, not cut at the sides).
  window->resize(window->width() - wide / 2 - 60, window->height());
  ASSERT_TRUE(QTest::qWaitFor([&] { return viewport()->width() < wide / 2; }, 5000));
  EXPECT_TRUE(QTest::qWaitFor(cornersInside, 5000));
  // After an orbit the user owns the view: resizing leaves the camera alone.
  QTest::mousePress(viewport(), Qt::LeftButton, Qt::NoModifier, centre());
  QTest::mouseMove(viewport(), centre() + QPoint(10, 0));
  QTest::mouseMove(viewport(), centre() + QPoint(30, 0));
  QTest::mouseRelease(viewport(), Qt::LeftButton, Qt::NoModifier, centre() + QPoint(30, 0));
  const Vec3 eye = viewport()->camera().eye();
  window->resize(window->width() + 200, window->height());
  ASSERT_TRUE(QTest::qWaitFor([&] { return viewport()->width() > wide / 2 + 150; }, 5000));
  EXPECT_TRUE(viewport()->camera().eye().isApprox(eye));
}

TEST_F(GuiTest, HoverHintClearsWhenTheMouseLeavesTheViewport) {
  auto* hint = window->findChild<QLabel*>("status:hint");
  ASSERT_NE(hint, nullptr);
  hoverCentre();
  ASSERT_TRUE(session->hover());
  EXPECT_TRUE(hint->text().startsWith("hex 0, face 2")) << hint->text().toStdString();
  QEvent leave(QEvent::Leave);
  QApplication::sendEvent(viewport(), &leave);
  EXPECT_FALSE(session->hover());
  EXPECT_TRUE(hint->text().isEmpty()) << hint->text().toStdString();
}

TEST_F(GuiTest, OperatorParametersAreKeptForTheSessionAcrossPanels) {
  auto* tools = window->findChild<QListWidget*>("tools");
  auto choose = [&](const char* id) {
    for (int i = 0; i < tools->count(); ++i)
      if (tools->item(i)->data(Qt::UserRole).toString() == id) tools->setCurrentRow(i);
    ASSERT_EQ(window->operatorPanel()->currentOperator(), session->registry().find(id));
  };
  choose("core.extrude");
  auto* distance = qobject_cast<QDoubleSpinBox*>(window->operatorPanel()->parameterWidget("distance"));
  ASSERT_NE(distance, nullptr);
  const double byDefault = distance->value();
  distance->setValue(byDefault + 1.5);
  choose("core.refine3");
  choose("core.extrude");
  distance = qobject_cast<QDoubleSpinBox*>(window->operatorPanel()->parameterWidget("distance"));
  EXPECT_DOUBLE_EQ(distance->value(), byDefault + 1.5);
  // E while another panel is shown runs with the kept value too.
  choose("core.refine3");
  hoverCentre();
  key(Qt::Key_E);
  ASSERT_EQ(hexes(), 2u);
  const Event& e = session->document().history().event(session->document().head());
  EXPECT_DOUBLE_EQ(std::get<double>(e.parameters.at("distance")), byDefault + 1.5);
}

TEST_F(GuiTest, RefusalMessagesStayClearOfTheStatusBarCounts) {
  auto* message = window->findChild<QLabel*>("status:message");
  auto* counts = window->findChild<QLabel*>("status:counts");
  ASSERT_NE(message, nullptr);
  ASSERT_NE(counts, nullptr);
  session->setHover(std::nullopt);
  session->clearSelection();
  key(Qt::Key_H);  // refused: nothing under the cursor; a long message
  ASSERT_TRUE(message->text().contains("nothing selected and nothing under the cursor")) << message->text().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return message->isVisible() && counts->isVisible(); }, 5000));
  const QRect m = message->geometry(), c = counts->geometry();
  EXPECT_LE(m.right(), c.left()) << "message " << m.right() << " counts " << c.left();
  EXPECT_GE(c.width(), counts->sizeHint().width());  // the counts are shown whole
  // The message fits its room: elided, the whole text in its tooltip.
  const auto* elided = static_cast<const ElidedLabel*>(message);
  EXPECT_LE(message->fontMetrics().horizontalAdvance(elided->shownText()), message->contentsRect().width());
  EXPECT_TRUE(elided->shownText().endsWith(QChar(0x2026))) << elided->shownText().toStdString();
  EXPECT_EQ(message->toolTip(), message->text());
}

TEST_F(GuiTest, DocksRegainTheirShareWhenTheWindowGrowsAgain) {
  auto* tools = window->findChild<QDockWidget*>("dock:tools");
  auto* history = window->findChild<QDockWidget*>("dock:history");
  ASSERT_NE(tools, nullptr);
  ASSERT_NE(history, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return tools->width() > 200; }, 5000));
  const int toolsWidth = tools->width(), historyHeight = history->height();
  const QSize big = window->size();
  // Smaller at once, then larger in steps, as a window manager resizes a window the user drags.
  window->resize(520, 420);
  ASSERT_TRUE(QTest::qWaitFor([&] { return tools->width() < toolsWidth - 20 || history->height() < historyHeight - 20; }, 5000))
      << tools->width() << " " << history->height();
  for (int w = window->width() + 40; w < big.width(); w += 40) {
    window->resize(w, big.height() * w / big.width());
    ASSERT_TRUE(QTest::qWaitFor([&] { return window->width() == w; }, 5000));
  }
  window->resize(big);
  EXPECT_TRUE(QTest::qWaitFor([&] { return std::abs(tools->width() - toolsWidth) <= 12; }, 5000)) << tools->width();
  EXPECT_TRUE(QTest::qWaitFor([&] { return std::abs(history->height() - historyHeight) <= 12; }, 5000)) << history->height();
}

TEST_F(GuiTest, ViewKeysThemeAndRecentFiles) {
  key(Qt::Key_O);  // orthographic: the centre pixel still sees the front face
  EXPECT_TRUE(viewport()->camera().orthographic());
  ASSERT_TRUE(viewport()->pickAt(centre()));
  EXPECT_EQ(viewport()->pickAt(centre())->face, (FaceRef{0, 2}));
  key(Qt::Key_6, Qt::AltModifier);  // top view: the top face
  EXPECT_EQ(viewport()->pickAt(centre())->face, (FaceRef{0, 1}));
  const QColor lightCorner = viewport()->grabFramebuffer().pixelColor(2, 2);
  window->action("view:dark")->trigger();
  const QColor darkCorner = viewport()->grabFramebuffer().pixelColor(2, 2);
  EXPECT_GT(lightCorner.lightness(), 180);
  EXPECT_LT(darkCorner.lightness(), 80);
  window->action("view:dark")->trigger();
  // Opening a project puts it first in File → Open recent.
  const auto dir = std::filesystem::path(std::getenv("HEXFORGE_UNNAMED_DIR")).parent_path();
  const auto path = dir / "recent.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  session->saveProjectAs(path);
  window->openFile(QString::fromStdString(path.string()));
  auto* recent = window->findChild<QMenu*>("menu:recent");
  ASSERT_NE(recent, nullptr);
  ASSERT_FALSE(recent->actions().isEmpty());
  EXPECT_EQ(recent->actions().front()->text(), QString::fromStdString(path.string()));
}

TEST_F(GuiTest, PickingAgreesWithWhatIsDrawnOnAnImportedModel) {
  session->importMesh(std::filesystem::path(HEXFORGE_SOURCE_DIR) / "examples/models/Cogwheel1.mesh");
  ASSERT_EQ(hexes(), 688u);
  viewport()->setStandardView("iso");
  session->setHover(std::nullopt);
  const QImage img = viewport()->grabFramebuffer();
  ASSERT_EQ(img.width(), viewport()->width() * int(viewport()->devicePixelRatio()));
  const QColor bg = viewport()->style().background;
  int agree = 0, total = 0, hits = 0;
  for (int y = 5; y < viewport()->height() - 5; y += 7)
    for (int x = 5; x < viewport()->width() - 5; x += 7) {
      const bool hit = viewport()->pickAt(QPointF(x + 0.5, y + 0.5)).has_value();
      const QColor c = img.pixelColor(x, y);
      const bool drawn = std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()) + std::abs(c.blue() - bg.blue()) > 12;
      agree += hit == drawn;
      hits += hit;
      ++total;
    }
  EXPECT_GT(hits, total / 20);          // the model covers a good part of the view
  EXPECT_GT(agree, total * 98 / 100) << agree << " of " << total << ", hits " << hits;  // only silhouette pixels differ
}

TEST_F(GuiTest, RefineThePickedHexByH) {
  hoverCentre();
  key(Qt::Key_H);
  EXPECT_EQ(hexes(), 27u);
  EXPECT_EQ(session->scene().surface().quadCount(), 54u);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(hexes(), 1u);
  key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(hexes(), 27u);
}

TEST_F(GuiTest, RefineTwiceByHThenMakeConformingByQ) {
  hoverCentre();
  key(Qt::Key_H);
  ASSERT_EQ(hexes(), 27u);
  hoverCentre();  // now over the front face's centre child
  ASSERT_TRUE(session->hover());
  key(Qt::Key_H);
  ASSERT_EQ(hexes(), 26u + 27);
  ASSERT_GT(computeStatistics(session->document().mesh()).hangingVertices, 0u);
  key(Qt::Key_Q);
  // Around the front-centre child: 5 face neighbours (13 hexes each), 8 edge neighbours
  // (5 each), 13 hexes untouched.
  EXPECT_EQ(hexes(), 27u + 5 * 13 + 8 * 5 + 13);
  EXPECT_EQ(computeStatistics(session->document().mesh()).hangingVertices, 0u);
  EXPECT_EQ(session->scene().surface().quadCount(), computeStatistics(session->document().mesh()).boundaryFaces);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(hexes(), 26u + 27);
  // H with nothing under the cursor and nothing selected refuses (it is not "refine all").
  session->setHover(std::nullopt);
  session->clearSelection();
  key(Qt::Key_H);
  EXPECT_EQ(hexes(), 26u + 27);
}

TEST_F(GuiTest, ExportedJournalReplaysToTheSameMesh) {
  hoverCentre();
  key(Qt::Key_E);
  hoverCentre();
  key(Qt::Key_H);
  ASSERT_EQ(hexes(), 1u + 27);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("gui_export_journal_test." + std::to_string(::getpid()) + ".hexj");
  std::filesystem::remove(path);
  QAction* exportJournal = window->action("file:export-journal");
  ASSERT_NE(exportJournal, nullptr);  // File → Export journal…
  session->exportJournal(path);       // (the action's dialog only asks for this path)
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto commands = parseJournal(text, session->registry());
  ASSERT_EQ(commands.size(), 2u) << text;
  const auto replayed = runJournal(commands, session->registry());
  EXPECT_TRUE(replayed.document->mesh() == session->document().mesh()) << text;
  std::filesystem::remove(path);
}

TEST_F(GuiTest, OperatorErrorsLeaveTheDocumentUnchanged) {
  // Nothing hovered or selected: extrude needs a face and refuses.
  session->setHover(std::nullopt);
  std::string error;
  EXPECT_FALSE(session->applyById("core.extrude", &error));
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(hexes(), 1u);
  EXPECT_EQ(session->document().head(), 0u);
}

TEST_F(GuiTest, RectangleSelectionCountsVisibleOrAllVertices) {
  viewport()->setStandardView("iso");
  const QRect all(0, 0, viewport()->width(), viewport()->height());
  // A generic view of a cube shows 7 of its 8 corners.
  EXPECT_EQ(viewport()->verticesInRectangle(all, false).size(), 7u);
  EXPECT_EQ(viewport()->verticesInRectangle(all, true).size(), 8u);
  viewport()->rectangleSelect(all, RectangleMode::Replace);
  EXPECT_EQ(session->selection().vertices.size(), 7u);
  // Subtract a small box around the projection of corner 6 = (1,1,1).
  Camera c = viewport()->camera();
  c.setViewport(viewport()->width(), viewport()->height());
  const Vec3 p = c.project(session->document().mesh().position(6));
  const QRect around(int(p.x()) - 4, int(p.y()) - 4, 9, 9);
  viewport()->rectangleSelect(around, RectangleMode::Subtract);
  EXPECT_EQ(session->selection().vertices.size(), 6u);
  EXPECT_EQ(std::count(session->selection().vertices.begin(), session->selection().vertices.end(), 6u), 0);
  viewport()->setSelectThrough(true);
  viewport()->rectangleSelect(all, RectangleMode::Add);
  EXPECT_EQ(session->selection().vertices.size(), 8u);
  // The same with the mouse: Shift+drag over the whole viewport replaces the selection.
  viewport()->setSelectThrough(false);
  QTest::mousePress(viewport(), Qt::LeftButton, Qt::ShiftModifier, QPoint(2, 2));
  QTest::mouseMove(viewport(), QPoint(viewport()->width() / 2, viewport()->height() / 2));
  QTest::mouseMove(viewport(), QPoint(viewport()->width() - 3, viewport()->height() - 3));
  QTest::mouseRelease(viewport(), Qt::LeftButton, Qt::ShiftModifier, QPoint(viewport()->width() - 3, viewport()->height() - 3));
  EXPECT_EQ(session->selection().vertices.size(), 7u);
}

TEST_F(GuiTest, ClippingPlaneRevealsAndPicksTheInteriorHex) {
  hoverCentre();
  key(Qt::Key_H);
  ASSERT_EQ(hexes(), 27u);
  // Keep the hexes whose centroid has x <= 0.6: two layers; look from +x at the cut.
  viewport()->setClip(0, 0.6);
  viewport()->setStandardView("right");
  EXPECT_EQ(session->scene().surface().quadCount(), 2u * 9 + 4u * 6);
  auto* refine = session->registry().find("core.refine3");
  ASSERT_NE(refine, nullptr);
  session->setActiveOperator(refine);  // refine3 picks hexes
  QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, centre());
  ASSERT_EQ(session->selection().hexes.size(), 1u);
  const HexId h = session->selection().hexes[0];
  const Mesh& mesh = session->document().mesh();
  for (int f = 0; f < 6; ++f) EXPECT_FALSE(mesh.isBoundaryFace({h, std::uint8_t(f)})) << "face " << f;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : mesh.cornerPositions(h)) centroid += p / 8;
  EXPECT_NEAR((centroid - Vec3(0.5, 0.5, 0.5)).norm(), 0.0, 1e-9);
  // Hovered under the clip: the picture shows the cut (kept for people to look at).
  viewport()->hoverAt(centre());
  ASSERT_TRUE(session->hover());
  EXPECT_EQ(session->hover()->face.hex, h);
  EXPECT_TRUE(viewport()->grabFramebuffer().save("gui_clip_screenshot.png"));
  // Alt+drag down moves the plane: one layer (x-centroid 1/6) is left.
  QTest::mousePress(viewport(), Qt::LeftButton, Qt::AltModifier, centre());
  const QPoint below = centre() + QPoint(0, int(0.3 * viewport()->height()));
  QTest::mouseMove(viewport(), centre() + QPoint(0, 10));
  QTest::mouseMove(viewport(), below);
  QTest::mouseRelease(viewport(), Qt::LeftButton, Qt::AltModifier, below);
  EXPECT_NEAR(viewport()->clipFraction(), 0.3, 0.02);
  EXPECT_EQ(session->scene().surface().quadCount(), 2u * 9 + 4u * 3);
  EXPECT_NEAR(window->findChild<QSlider*>("clip:slider")->value(), 300, 20);
  viewport()->setClip(-1, 0.5);
  EXPECT_EQ(session->scene().surface().quadCount(), 54u);
}

TEST_F(GuiTest, ClipPlaneMovesByKeysAndByItsHandleAndShowsItsValue) {
  auto* axis = window->findChild<QComboBox*>("clip:axis");
  auto* slider = window->findChild<QSlider*>("clip:slider");
  auto* value = window->findChild<QLabel*>("clip:value");
  ASSERT_TRUE(axis && slider && value);
  EXPECT_EQ(value->text(), "off");
  EXPECT_FALSE(viewport()->clipHandlePosition());
  key(Qt::Key_BracketRight);  // no axis yet: says how to get one, moves nothing
  EXPECT_EQ(viewport()->clipAxis(), -1);
  EXPECT_TRUE(window->findChild<QLabel*>("status:message")->text().contains("clipping plane is off"));
  hoverCentre();
  key(Qt::Key_H);
  ASSERT_EQ(hexes(), 27u);
  axis->setCurrentIndex(1);  // x
  EXPECT_EQ(value->text(), "x ≤ 0.500 (50%)");
  key(Qt::Key_BracketRight);
  EXPECT_NEAR(viewport()->clipFraction(), 0.55, 1e-9);
  EXPECT_EQ(slider->value(), 550);
  EXPECT_EQ(value->text(), "x ≤ 0.550 (55%)");
  key(Qt::Key_BracketLeft);
  key(Qt::Key_BracketLeft);
  key(Qt::Key_BracketLeft);
  EXPECT_NEAR(viewport()->clipFraction(), 0.40, 1e-9);
  EXPECT_EQ(session->scene().surface().quadCount(), 2u * 9 + 4u * 3);  // one layer (x-centroid 1/6) kept

  // The handle: a plain left drag on it moves the plane along x (to the right in the
  // front view), never orbits, never selects. It sits off the mesh (beyond the plane's
  // top corner), so clicks on the cut itself still pick.
  const auto handle = viewport()->clipHandlePosition();
  ASSERT_TRUE(handle);
  const Camera before = viewport()->camera();
  Camera c = viewport()->camera();
  c.setViewport(viewport()->width(), viewport()->height());
  const double pixelsPerUnit = c.project(Vec3(1, 0.5, 0.5)).x() - c.project(Vec3(0, 0.5, 0.5)).x();
  ASSERT_GT(pixelsPerUnit, 50);
  EXPECT_FALSE(viewport()->pickAt(*handle));
  const QPoint start = handle->toPoint();
  const QPoint end = start + QPoint(int(0.35 * pixelsPerUnit), 0);
  QTest::mousePress(viewport(), Qt::LeftButton, Qt::NoModifier, start);
  QTest::mouseMove(viewport(), start + QPoint(6, 0));
  QTest::mouseMove(viewport(), end);
  QTest::mouseRelease(viewport(), Qt::LeftButton, Qt::NoModifier, end);
  EXPECT_NEAR(viewport()->clipFraction(), 0.75, 0.01);
  EXPECT_EQ(session->scene().surface().quadCount(), 2u * 9 + 4u * 6);  // two layers kept
  EXPECT_NEAR(slider->value(), 750, 10);
  EXPECT_TRUE(value->text().startsWith("x ≤ 0.7")) << value->text().toStdString();
  EXPECT_TRUE(viewport()->camera().eye().isApprox(before.eye()));
  EXPECT_TRUE(session->selection().empty());
  // The plane and its handle are drawn (orange over the grey-blue mesh).
  const QImage img = viewport()->grabFramebuffer();
  const QPoint h = viewport()->clipHandlePosition()->toPoint();
  const QColor atHandle = img.pixelColor(h * int(viewport()->devicePixelRatio()));
  EXPECT_GT(atHandle.red() - atHandle.blue(), 80) << atHandle.name().toStdString();
  img.save("gui_clip_handle.png");
}

TEST_F(GuiTest, OperatorPanelOfTheThirdPartyTwistPluginShowsItsParameters) {
  const Operator* twist = session->registry().find("acme.twist");
  ASSERT_NE(twist, nullptr) << "the example plugin is on HEXFORGE_PLUGIN_PATH for this test";
  // Choosing it in the Tools list builds its panel.
  auto* tools = window->findChild<QListWidget*>("tools");
  ASSERT_NE(tools, nullptr);
  for (int i = 0; i < tools->count(); ++i)
    if (tools->item(i)->data(Qt::UserRole).toString() == "acme.twist") tools->setCurrentRow(i);
  OperatorPanel* panel = window->operatorPanel();
  ASSERT_EQ(panel->currentOperator(), twist);
  auto* angle = qobject_cast<QDoubleSpinBox*>(panel->parameterWidget("angle"));
  ASSERT_NE(angle, nullptr);
  EXPECT_DOUBLE_EQ(angle->value(), 30.0);
  EXPECT_DOUBLE_EQ(angle->minimum(), -180.0);
  EXPECT_DOUBLE_EQ(angle->maximum(), 180.0);
  auto* axis = qobject_cast<QComboBox*>(panel->parameterWidget("axis"));
  ASSERT_NE(axis, nullptr);
  EXPECT_EQ(axis->count(), 3);
  EXPECT_EQ(axis->currentText(), "z");
  // Apply with edited values: one event with those parameters.
  angle->setValue(45.0);
  axis->setCurrentText("x");
  session->setHover(std::nullopt);
  QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
  ASSERT_EQ(session->document().head(), 1u);
  const Event& e = session->document().history().event(1);
  EXPECT_EQ(e.operatorId, "acme.twist");
  EXPECT_EQ(std::get<double>(e.parameters.at("angle")), 45.0);
  EXPECT_EQ(std::get<std::string>(e.parameters.at("axis")), "x");
  EXPECT_FALSE(e.delta.moves.empty());
}

TEST_F(GuiTest, LongOperatorRunsOnAWorkerAndTheSceneCatchesUp) {
  session->setAsyncThreshold(1);  // every operator on the worker
  session->setHover(std::nullopt);
  // Each step shows it ran on the worker: busy went true, then false.
  auto onTheWorker = [&](auto&& action) {
    QSignalSpy busy(session.get(), &Session::busyChanged);
    action();
    ASSERT_TRUE(QTest::qWaitFor([&] { return busy.count() == 2; }, 60000));
    EXPECT_TRUE(busy.at(0).at(0).toBool());
    EXPECT_FALSE(busy.at(1).at(0).toBool());
  };
  onTheWorker([&] { ASSERT_TRUE(session->applyById("core.subdivide2")); });
  EXPECT_EQ(hexes(), 8u);
  EXPECT_EQ(session->scene().surface().quadCount(), 24u);
  // Undo and redo on the worker as well, the scene following each.
  onTheWorker([&] { key(Qt::Key_Z, Qt::ControlModifier); });
  EXPECT_EQ(hexes(), 1u);
  EXPECT_EQ(session->scene().surface().quadCount(), 6u);
  EXPECT_TRUE(window->action("edit:redo")->isEnabled());
  onTheWorker([&] { key(Qt::Key_Y, Qt::ControlModifier); });
  EXPECT_EQ(hexes(), 8u);
  EXPECT_EQ(session->scene().surface().quadCount(), 24u);
}

TEST_F(GuiTest, CancellingALongOperatorRollsItBack) {
  // guitest.wait-for-cancel moves a vertex and then runs until it is cancelled: the
  // cancel can only arrive while it runs.
  const Mesh before = session->document().mesh();
  const EventId head = session->document().head();
  QSignalSpy busy(session.get(), &Session::busyChanged);
  ASSERT_TRUE(session->applyById("guitest.wait-for-cancel"));
  ASSERT_TRUE(session->busy());  // on the worker: its estimate says a million hexes
  ASSERT_GE(busy.count(), 1);
  EXPECT_FALSE(window->operatorAction("core.extrude")->isEnabled());  // nothing else may run
  session->cancel();
  session->waitForWorker();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !session->busy(); }, 60000));
  EXPECT_TRUE(session->document().mesh() == before);  // the moved vertex is back, bit for bit
  EXPECT_EQ(session->document().head(), head);
  EXPECT_EQ(session->document().history().size(), 1u);
  EXPECT_TRUE(window->operatorAction("core.extrude")->isEnabled());
}

TEST_F(GuiTest, ProjectSaveAsReopensAndExportWrites) {
  hoverCentre();
  key(Qt::Key_E);
  ASSERT_EQ(hexes(), 2u);
  const std::filesystem::path unnamed = session->project()->path();
  const auto dir = std::filesystem::path(std::getenv("HEXFORGE_UNNAMED_DIR")).parent_path();
  const auto named = dir / "saved.hexf";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(named.string() + suffix);
  session->saveProjectAs(named);
  EXPECT_FALSE(session->unnamed());
  EXPECT_EQ(session->project()->path(), named);
  EXPECT_FALSE(std::filesystem::exists(unnamed));
  EXPECT_EQ(hexes(), 2u);
  EXPECT_TRUE(session->canUndo());
  session->exportMesh(dir / "out.vtu");
  EXPECT_GT(std::filesystem::file_size(dir / "out.vtu"), 100u);
  session->exportMesh(dir / "out.mesh");
  session->importMesh(dir / "out.mesh");  // a new unnamed project rooted at the mesh
  EXPECT_TRUE(session->unnamed());
  EXPECT_EQ(hexes(), 2u);
  EXPECT_EQ(session->document().head(), 0u);
}

TEST_F(GuiTest, SaveAsReplacesAnotherProjectButNeverTheOpenOne) {
  hoverCentre();
  key(Qt::Key_E);
  ASSERT_EQ(hexes(), 2u);
  const auto dir = std::filesystem::path(std::getenv("HEXFORGE_UNNAMED_DIR")).parent_path();
  const auto first = dir / "first.hexf", second = dir / "second.hexf";
  for (const auto& p : {first, second})
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(p.string() + suffix);
  session->saveProjectAs(second);  // an older project the next Save As replaces
  session->saveProjectAs(first);
  ASSERT_EQ(session->project()->path(), first);
  // The open project itself: refused, everything as it was and still recording.
  const std::size_t events = session->document().history().size();
  EXPECT_THROW(session->saveProjectAs(first), std::exception);
  EXPECT_EQ(session->project()->path(), first);
  hoverCentre();
  key(Qt::Key_E);
  ASSERT_EQ(hexes(), 3u);
  EXPECT_EQ(session->document().history().size(), events + 1);
  // The dialog asked: the other project is replaced by the whole copy.
  session->saveProjectAs(second);
  EXPECT_EQ(session->project()->path(), second);
  EXPECT_EQ(hexes(), 3u);
  // No stale WAL of the replaced project: the open connection's first read may create an
  // empty one (the panels read the new project at once), which has nothing to replay.
  const std::string wal = second.string() + "-wal";
  EXPECT_TRUE(!std::filesystem::exists(wal) || std::filesystem::file_size(wal) == 0);
  EXPECT_FALSE(std::filesystem::exists(second.string() + ".part"));
  session->newUnitCube();
  session->openProject(first);  // the one it came from kept its events
  EXPECT_EQ(hexes(), 3u);
  EXPECT_EQ(session->document().history().size(), events + 1);
}

TEST_F(GuiTest, ScreenshotAfterAScriptedSessionShowsTheMesh) {
  hoverCentre();
  key(Qt::Key_E);
  viewport()->setStandardView("iso");
  hoverCentre();
  key(Qt::Key_H);
  ASSERT_EQ(hexes(), 28u);
  window->action("view:sj")->trigger();
  window->refreshSummary();
  QCoreApplication::processEvents();
  EXPECT_TRUE(window->statusText().startsWith("28 hexes")) << window->statusText().toStdString();
  // The Statistics dock follows small meshes by itself (computed on the reader).
  ASSERT_NE(window->findChild<QDockWidget*>("dock:statistics"), nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return window->statisticsPanel()->text().contains("hexes 28"); }, 10000));
  const QString statsText = window->statisticsPanel()->text();
  EXPECT_TRUE(statsText.contains("hanging vertices 12")) << statsText.toStdString();
  const QImage shot = window->grab().toImage();
  ASSERT_FALSE(shot.isNull());
  ASSERT_TRUE(shot.save("gui_window_screenshot.png"));
  // Within the viewport: most pixels are not background, and the scaled-Jacobian
  // colours (green for these perfect cubes) are there.
  const QImage view = viewport()->grabFramebuffer();
  view.save("gui_viewport_screenshot.png");
  const QColor bg = viewport()->style().background;
  std::size_t mesh = 0, green = 0;
  for (int y = 0; y < view.height(); ++y)
    for (int x = 0; x < view.width(); ++x) {
      const QColor c = view.pixelColor(x, y);
      if (std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()) + std::abs(c.blue() - bg.blue()) > 30) ++mesh;
      if (c.green() > c.red() + 40 && c.green() > c.blue() + 40) ++green;
    }
  const double total = double(view.width()) * view.height();
  EXPECT_GT(mesh / total, 0.10) << mesh;
  EXPECT_LT(mesh / total, 0.95) << mesh;
  EXPECT_GT(green / total, 0.05) << green;
}

TEST_F(GuiTest, TransformPanelHasThreeFieldsPerVectorAndAppliesThem) {
  const Operator* transform = session->registry().find("core.transform");
  ASSERT_NE(transform, nullptr);
  auto* tools = window->findChild<QListWidget*>("tools");
  ASSERT_NE(tools, nullptr);
  for (int i = 0; i < tools->count(); ++i)
    if (tools->item(i)->data(Qt::UserRole).toString() == "core.transform") tools->setCurrentRow(i);
  OperatorPanel* panel = window->operatorPanel();
  ASSERT_EQ(panel->currentOperator(), transform);
  QWidget* by = panel->parameterWidget("by");
  ASSERT_NE(by, nullptr);
  const auto fields = by->findChildren<QDoubleSpinBox*>();
  ASSERT_EQ(fields.size(), 3);
  auto* z = by->findChild<QDoubleSpinBox*>("z");
  ASSERT_NE(z, nullptr);
  EXPECT_DOUBLE_EQ(z->value(), 0.0);
  EXPECT_DOUBLE_EQ(z->maximum(), 1e6);
  z->setValue(0.5);
  session->setHover(std::nullopt);
  session->setSelection(Selection{.hexes = {0}});
  QTest::mouseClick(panel->applyButton(), Qt::LeftButton);
  ASSERT_EQ(session->document().head(), 1u);
  const Event& e = session->document().history().event(1);
  EXPECT_EQ(e.operatorId, "core.transform");
  EXPECT_EQ(std::get<Vec3>(e.parameters.at("by")), Vec3(0, 0, 0.5));
  EXPECT_EQ(e.delta.moves.size(), 8u);
}

// Two operators that ask for one key: the first by id gets it, the other is reported.
class KeyedOperator : public Operator {
 public:
  KeyedOperator(std::string id, std::string key) : d_{.id = std::move(id), .label = "Keyed", .shortcut = std::move(key)} {}
  const OperatorDeclaration& declaration() const override { return d_; }
  OperatorResult run(const OperatorInput&, Transaction&) const override { return {}; }

 private:
  OperatorDeclaration d_;
};

TEST(OperatorShortcuts, ComeFromTheDeclarationsAndAClashIsReported) {
  Registry registry;
  registry.beginPlugin("test", "1");
  registry.addOperator(std::make_unique<KeyedOperator>("acme.b", "Ctrl+K"));
  registry.addOperator(std::make_unique<KeyedOperator>("acme.a", "ctrl+k"));
  registry.addOperator(std::make_unique<KeyedOperator>("acme.c", "K"));
  registry.addOperator(std::make_unique<KeyedOperator>("acme.d", ""));
  // G is the window's grab tool (reservedKeys): never an operator's.
  registry.addOperator(std::make_unique<KeyedOperator>("acme.e", "G"));
  registry.commitPlugin();
  std::vector<std::string> clashes;
  const auto keys = operatorShortcuts(registry, &clashes);
  EXPECT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys.at("acme.a"), "Ctrl+K");
  EXPECT_EQ(keys.at("acme.c"), "K");
  ASSERT_EQ(clashes.size(), 2u);
  EXPECT_NE(clashes[0].find("acme.b: Ctrl+K is already acme.a's"), std::string::npos) << clashes[0];
  EXPECT_NE(clashes[1].find("acme.e: G is the window's key for the grab tool"), std::string::npos) << clashes[1];
}

TEST_F(GuiTest, CoreOperatorsAreBoundToTheKeysTheirDeclarationsAskFor) {
  EXPECT_EQ(window->operatorAction("core.extrude")->shortcut(), QKeySequence("E"));
  EXPECT_EQ(window->operatorAction("core.loop-cut")->shortcut(), QKeySequence("Ctrl+R"));
  EXPECT_EQ(window->operatorAction("core.pad")->shortcut(), QKeySequence("P"));
  EXPECT_TRUE(window->operatorAction("core.transform")->shortcut().isEmpty());
}

TEST_F(GuiTest, WhatIsStillThereStaysSelectedAcrossChangesAndUndo) {
  session->setSelection(Selection{.hexes = {0}, .vertices = {0, 6}});
  key(Qt::Key_0, Qt::ControlModifier);  // subdivide: hex 0 is replaced, its corners stay
  ASSERT_EQ(session->document().mesh().liveHexCount(), 8u);
  EXPECT_TRUE(session->selection().hexes.empty());
  EXPECT_EQ(session->selection().vertices, (std::vector<VertexId>{0, 6}));
  key(Qt::Key_Z, Qt::ControlModifier);
  ASSERT_EQ(session->document().mesh().liveHexCount(), 1u);
  EXPECT_EQ(session->selection().vertices, (std::vector<VertexId>{0, 6}));
}

TEST_F(GuiTest, ABigGrowthIsAskedAboutFirstAndNoRunsNothing) {
  session->setGrowthLimit({.maxNewHexes = 100, .maxShareOfFreeMemory = 0.25});
  session->setHover(std::nullopt);
  key(Qt::Key_0, Qt::ControlModifier);
  key(Qt::Key_0, Qt::ControlModifier);  // 8 and then 64 new hexes: under the limit, not asked
  ASSERT_EQ(hexes(), 64u);
  // The window's question, answered as a user would, once it is up.
  auto answer = [&](QMessageBox::StandardButton button) {
    QString asked;
    QTimer poll;
    poll.setInterval(5);
    QObject::connect(&poll, &QTimer::timeout, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        poll.stop();
        asked = box->text();
        box->button(button)->click();
      }
    });
    poll.start();
    key(Qt::Key_0, Qt::ControlModifier);  // 512 new hexes: asked
    return asked;
  };
  const QString asked = answer(QMessageBox::No);
  EXPECT_TRUE(asked.contains("core.subdivide2 would create about 512 hexes")) << asked.toStdString();
  EXPECT_EQ(hexes(), 64u);
  EXPECT_TRUE(window->findChild<QLabel*>("status:message")->toolTip().contains("not run")) << window->findChild<QLabel*>("status:message")->toolTip().toStdString();
  EXPECT_FALSE(answer(QMessageBox::Yes).isEmpty());
  EXPECT_EQ(hexes(), 512u);
}

}  // namespace
}  // namespace hexforge::gui
