// The Groups dock edits groups only through events: add the selection (a new name makes a
// group), take it out, rename, delete, all undoable with Ctrl+Z; a group's members can be
// selected; the list follows edits that carry groups along (a refined hex's children).

#include <gtest/gtest.h>

#include <QDockWidget>
#include <QTest>
#include <QTreeWidget>

#include "hexforge/gui/groups_panel.hpp"
#include "hexforge/gui/mesh_file_filters.hpp"
#include "window_fixture.hpp"

namespace hexforge::gui {
namespace {

class GroupsPanelTest : public WindowFixture {
 protected:
  GroupsPanelTest() : WindowFixture(QSize(1000, 700)) {}
  GroupsPanel* panel() const { return window->groupsPanel(); }
  // "name kind count" per row, for comparing.
  std::vector<std::string> rows() const {
    std::vector<std::string> out;
    QTreeWidget* list = panel()->list();
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
      const QTreeWidgetItem* item = list->topLevelItem(i);
      out.push_back((item->text(0) + " " + item->text(1) + " " + item->text(2)).toStdString());
    }
    return out;
  }
};

TEST_F(GroupsPanelTest, AddRefineRenameDeleteAndUndoThroughEvents) {
  // The Groups tab brought to front, as a user clicks it (a hidden tab does not recount).
  auto* dock = qobject_cast<QDockWidget*>(panel()->parentWidget());
  ASSERT_NE(dock, nullptr);
  dock->raise();
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel()->isVisible(); }, 5000));
  EXPECT_TRUE(rows().empty());
  session->setSelection({.hexes = {0}, .faces = {}, .edges = {}, .vertices = {}});
  ASSERT_TRUE(panel()->addSelection("steel"));
  EXPECT_EQ(rows(), (std::vector<std::string>{"steel hexes 1"}));
  const std::size_t events = session->document().history().size();
  // The hex refined: its 27 children are in the block.
  session->clearSelection();
  hoverCentre();
  key(Qt::Key_H);
  EXPECT_EQ(rows(), (std::vector<std::string>{"steel hexes 27"}));
  ASSERT_TRUE(panel()->renameGroup("steel", "core"));
  EXPECT_EQ(rows(), (std::vector<std::string>{"core hexes 27"}));
  // A bad name is refused with the reason; nothing changes.
  EXPECT_FALSE(panel()->renameGroup("core", "two words"));
  EXPECT_EQ(rows(), (std::vector<std::string>{"core hexes 27"}));
  // Selecting the group selects its members.
  panel()->selectMembers("core");
  EXPECT_EQ(session->selection().hexes.size(), 27u);
  // Remove selection never deletes the group when nothing is selected.
  session->clearSelection();
  EXPECT_FALSE(panel()->removeSelection("core"));
  EXPECT_EQ(rows().size(), 1u);
  ASSERT_TRUE(panel()->deleteGroup("core"));
  EXPECT_TRUE(rows().empty());
  EXPECT_EQ(session->document().history().size(), events + 3);  // refine, rename, delete
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(rows(), (std::vector<std::string>{"core hexes 27"}));
  key(Qt::Key_Z, Qt::ControlModifier);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(rows(), (std::vector<std::string>{"steel hexes 1"}));
}

// The export dialog offers every writable format, and the entry picked names the format
// even where two share an extension (Gmsh ASCII and binary .msh).
TEST(MeshFileFilters, ComeFromTheFormatTable) {
  const QString save = meshSaveFilter();
  EXPECT_TRUE(save.contains("Gmsh 4.1 binary (*.msh)")) << save.toStdString();
  EXPECT_TRUE(save.contains("MEDIT ASCII (*.mesh)")) << save.toStdString();
  EXPECT_EQ(formatOfFilter("Gmsh 4.1 binary (*.msh)"), "msh-binary");
  EXPECT_EQ(formatOfFilter("Gmsh 4.1 ASCII (*.msh)"), "msh");
  EXPECT_EQ(formatOfFilter("nonsense"), "");
  EXPECT_TRUE(meshOpenFilter().contains("*.inp")) << meshOpenFilter().toStdString();
}

}  // namespace
}  // namespace hexforge::gui
