#pragma once
// The Groups dock: the element blocks, side sets and node sets of the state at head, each
// with its colour, kind and live member count. It edits groups only by running the
// core-groups operators through the Session (one event each, undoable like any edit):
// add the selection to a group (a new name makes one), take the selection out, rename,
// delete; and it selects a group's members so the viewport shows them.

#include <QColor>
#include <QWidget>

#include <cstdint>
#include <string>

#include "hexforge/kernel/parameters.hpp"

class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace hexforge::gui {

class Session;

class GroupsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit GroupsPanel(Session& session, QWidget* parent = nullptr);

  // For tests and the menus: what the buttons do.
  bool addSelection(const std::string& name);
  bool removeSelection(const std::string& name);
  bool renameGroup(const std::string& name, const std::string& to);
  bool deleteGroup(const std::string& name);
  void selectMembers(const std::string& name);
  QTreeWidget* list() const { return list_; }

  // A group's colour: fixed by its id, so it stays when groups come and go.
  static QColor colourOf(std::uint32_t groupId);

 signals:
  void error(const QString& message);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void refresh();
  std::string currentName() const;
  bool run(const char* operatorId, const kernel::Parameters& parameters, const kernel::Selection* selection);

  Session& session_;
  QTreeWidget* list_ = nullptr;
  QLineEdit* name_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QPushButton* select_ = nullptr;
  QPushButton* rename_ = nullptr;
  QPushButton* delete_ = nullptr;
  bool stale_ = true;  // the list shows an older state (refreshed when shown)
};

}  // namespace hexforge::gui
