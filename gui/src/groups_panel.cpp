#include "hexforge/gui/groups_panel.hpp"

#include <QGridLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "hexforge/gui/session.hpp"
#include "hexforge/kernel/document_state.hpp"

namespace hexforge::gui {

GroupsPanel::GroupsPanel(Session& session, QWidget* parent) : QWidget(parent), session_(session) {
  list_ = new QTreeWidget(this);
  list_->setColumnCount(3);
  list_->setHeaderLabels({tr("Group"), tr("Kind"), tr("Members")});
  list_->setRootIsDecorated(false);
  list_->header()->setStretchLastSection(false);
  list_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  name_ = new QLineEdit(this);
  name_->setPlaceholderText(tr("group name (a new one makes a group)"));
  // Short labels, the long story in tooltips: the dock shares the right column and must
  // not widen it (the viewport gets the room).
  list_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);
  name_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  add_ = new QPushButton(tr("Add"), this);
  add_->setToolTip(tr("The selected hexes, boundary faces or vertices join the group named above (or the chosen one)"));
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setToolTip(tr("Take the selected elements out of the group"));
  select_ = new QPushButton(tr("Select"), this);
  select_->setToolTip(tr("Select the group's members"));
  rename_ = new QPushButton(tr("Rename"), this);
  delete_ = new QPushButton(tr("Delete"), this);
  delete_->setToolTip(tr("Delete the group; its elements stay in the mesh"));

  auto* buttons = new QGridLayout;
  int column = 0;
  for (QPushButton* b : {add_, remove_, select_, rename_, delete_}) {
    b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    buttons->addWidget(b, column / 3, column % 3);
    ++column;
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(list_, 1);
  layout->addWidget(name_);
  layout->addLayout(buttons);

  connect(list_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item) name_->setText(item->text(0));
  });
  connect(list_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) { selectMembers(item->text(0).toStdString()); });
  connect(add_, &QPushButton::clicked, this, [this] { addSelection(currentName()); });
  connect(remove_, &QPushButton::clicked, this, [this] { removeSelection(currentName()); });
  connect(select_, &QPushButton::clicked, this, [this] { selectMembers(currentName()); });
  connect(delete_, &QPushButton::clicked, this, [this] { deleteGroup(currentName()); });
  connect(rename_, &QPushButton::clicked, this, [this] {
    const std::string from = currentName();
    bool ok = false;
    const QString to = QInputDialog::getText(this, tr("Rename group"), tr("New name of %1:").arg(QString::fromStdString(from)),
                                             QLineEdit::Normal, QString::fromStdString(from), &ok);
    if (ok) renameGroup(from, to.toStdString());
  });
  connect(&session_, &Session::meshChanged, this, &GroupsPanel::refresh);
  connect(&session_, &Session::documentReplaced, this, &GroupsPanel::refresh);
  refresh();
}

QColor GroupsPanel::colourOf(std::uint32_t groupId) {
  // Golden-angle hues: neighbouring ids get far-apart colours.
  return QColor::fromHsv(int((groupId * 137.508) + 30) % 360, 150, 230);
}

std::string GroupsPanel::currentName() const { return name_->text().trimmed().toStdString(); }

void GroupsPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) refresh();
}

void GroupsPanel::refresh() {
  // Counting live members walks every group's members: not on each edit while the dock is
  // a hidden tab (it is, by default), but when it is shown.
  if (!isVisible()) {
    stale_ = true;
    return;
  }
  stale_ = false;
  const kernel::Document& doc = session_.document();
  const std::string current = currentName();
  list_->clear();
  for (const kernel::Group& g : doc.state().groups()) {
    auto* item = new QTreeWidgetItem(list_);
    item->setText(0, QString::fromStdString(g.name));
    item->setText(1, kernel::toString(g.kind));
    item->setText(2, QString::number(qulonglong(doc.state().liveMembers(g, doc.mesh()).size())));
    item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
    item->setData(0, Qt::DecorationRole, colourOf(g.id));
    if (g.name == current) list_->setCurrentItem(item);
  }
  for (int c = 1; c < 3; ++c) list_->resizeColumnToContents(c);
}

bool GroupsPanel::run(const char* operatorId, const kernel::Parameters& parameters, const kernel::Selection* selection) {
  const kernel::Operator* op = session_.registry().find(operatorId);
  if (!op) {
    emit error(tr("the core-groups plugin is not loaded: %1 is missing").arg(operatorId));
    return false;
  }
  std::string problem;
  const bool ok = selection ? session_.runner().applyWith(*op, parameters, *selection, &problem)
                            : session_.apply(*op, parameters, &problem);
  if (!ok) emit error(QString::fromStdString(problem));
  return ok;
}

bool GroupsPanel::addSelection(const std::string& name) {
  if (name.empty()) {
    emit error(tr("Name the group first (type a name, or pick one in the list)"));
    return false;
  }
  return run("core.group-add", {{"name", name}}, nullptr);
}

bool GroupsPanel::removeSelection(const std::string& name) {
  const kernel::Operator* op = session_.registry().find("core.group-remove");
  const kernel::Selection selection = op ? session_.selectionFor(op->declaration(), false) : kernel::Selection{};
  if (selection.empty()) {
    // With nothing selected the operator deletes the group; this button never does.
    emit error(tr("Select the elements to take out of %1 first").arg(QString::fromStdString(name)));
    return false;
  }
  return run("core.group-remove", {{"name", name}}, &selection);
}

bool GroupsPanel::renameGroup(const std::string& name, const std::string& to) {
  return run("core.group-rename", {{"name", name}, {"to", to}}, nullptr);
}

bool GroupsPanel::deleteGroup(const std::string& name) {
  const kernel::Selection nothing;
  return run("core.group-remove", {{"name", name}}, &nothing);
}

void GroupsPanel::selectMembers(const std::string& name) {
  const kernel::Document& doc = session_.document();
  const kernel::Group* g = doc.state().findGroup(name);
  if (!g) {
    emit error(tr("There is no group %1").arg(QString::fromStdString(name)));
    return;
  }
  kernel::Selection s;
  for (std::uint32_t e : doc.state().liveMembers(*g, doc.mesh())) switch (g->kind) {
      case kernel::GroupKind::Hexes: s.hexes.push_back(e); break;
      case kernel::GroupKind::Faces: s.faces.push_back(kernel::unpackFace(e)); break;
      case kernel::GroupKind::Vertices: s.vertices.push_back(e); break;
    }
  session_.setSelection(std::move(s));
}

}  // namespace hexforge::gui
