#include "hexforge/gui/targets_panel.hpp"

#include <algorithm>
#include <cmath>

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QIcon>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "hexforge/gui/feature_geometry.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/gui/target_display.hpp"
#include "hexforge/kernel/document_state.hpp"

namespace hexforge::gui {

using kernel::Vec3;

namespace {
QPixmap swatch(const QColor& colour, int size) {
  QPixmap p(size, size);
  p.fill(colour);
  return p;
}
// Three fields in a row, no arrows (three fit the dock's width), as the operator panel's.
QWidget* vectorRow(QWidget* parent, QDoubleSpinBox* (&fields)[3], double lo, double hi, const QString& name) {
  auto* row = new QWidget(parent);
  row->setObjectName("move:" + name);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  for (int k = 0; k < 3; ++k) {
    auto* s = new QDoubleSpinBox(row);
    s->setObjectName(QString("xyz").mid(k, 1));
    s->setButtonSymbols(QAbstractSpinBox::NoButtons);
    s->setDecimals(4);
    s->setRange(lo, hi);
    s->setMinimumWidth(s->fontMetrics().horizontalAdvance("-0.0000") + 8);
    s->setToolTip(QString("%1 (%2)").arg(name, QString("xyz").mid(k, 1)));
    layout->addWidget(s);
    fields[k] = s;
  }
  return row;
}
}  // namespace

QString TargetsPanel::fileFilter() { return tr("Triangle surfaces (*.obj *.off *.stl *.ply);;All files (*)"); }

TargetsPanel::TargetsPanel(Session& session, TargetDisplay& display, FeatureCurveCache& curves, QWidget* parent)
    : QWidget(parent), session_(session), display_(display), curveCache_(curves) {
  list_ = new QTreeWidget(this);
  list_->setObjectName("targets:list");
  list_->setColumnCount(2);
  list_->setHeaderLabels({tr("Target (shown)"), tr("Triangles")});
  list_->setRootIsDecorated(false);
  list_->header()->setStretchLastSection(false);
  list_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  // The dock shares the right column: it must not widen it (the viewport gets the room).
  list_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);

  add_ = new QPushButton(tr("Add…"), this);
  add_->setObjectName("targets:add");
  add_->setToolTip(tr("Read a triangle surface (OBJ, OFF, STL, PLY) as a target; its triangles are stored in the project"));
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setObjectName("targets:remove");
  remove_->setToolTip(tr("Take the selected target out (Ctrl+Z brings it back)"));
  project_ = new QPushButton(tr("Project…"), this);
  project_->setObjectName("targets:project");
  project_->setToolTip(tr("Open Project onto target (core.project) in the Tools panel for the selected target"));

  auto* moveBox = new QWidget(this);
  auto* form = new QFormLayout(moveBox);
  form->setContentsMargins(0, 0, 0, 0);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  form->addRow(tr("translate"), vectorRow(moveBox, translate_, -1e9, 1e9, "translate"));
  form->addRow(tr("rotate °"), vectorRow(moveBox, rotate_, -360, 360, "rotate"));
  scale_ = new QDoubleSpinBox(moveBox);
  scale_->setObjectName("move:scale");
  scale_->setDecimals(4);
  scale_->setRange(1e-4, 1e4);
  scale_->setToolTip(tr("scaled about the origin by this factor, first"));
  form->addRow(tr("scale"), scale_);
  move_ = new QPushButton(tr("Move"), this);
  move_->setObjectName("targets:move");
  move_->setToolTip(tr("Move the selected target by these (scale, then rotate about x, y, z, then translate): one event"));
  form->addRow(move_);
  resetMoveFields();

  placement_ = new QLabel(this);
  placement_->setObjectName("targets:placement");
  placement_->setWordWrap(true);
  colour_ = new QToolButton(this);
  colour_->setObjectName("targets:colour");
  colour_->setToolTip(tr("The selected target's colour (a view setting: no event)"));
  opacity_ = new QSlider(Qt::Horizontal, this);
  opacity_->setObjectName("targets:opacity");
  opacity_->setRange(0, 100);
  opacity_->setToolTip(tr("The selected target's opacity (a view setting: no event)"));
  auto* look = new QHBoxLayout;
  look->addWidget(new QLabel(tr("Colour"), this));
  look->addWidget(colour_);
  look->addWidget(new QLabel(tr("Opacity"), this));
  look->addWidget(opacity_, 1);

  auto compactList = [this](const char* name, const QStringList& headers) {
    auto* l = new QTreeWidget(this);
    l->setObjectName(name);
    l->setColumnCount(int(headers.size()));
    l->setHeaderLabels(headers);
    l->setRootIsDecorated(false);
    l->header()->setStretchLastSection(false);
    l->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);
    return l;
  };
  curves_ = compactList("targets:curves", {tr("Sharp curve (30°)"), tr("Shape"), tr("Points")});
  curves_->setToolTip(tr("The selected target's sharp curves, in the colours the viewport draws them; "
                         "\"nearest\" pairs with the curve nearest to the selection"));
  pair_ = new QPushButton(tr("Pair with selection"), this);
  pair_->setObjectName("targets:pair");
  pair_->setToolTip(tr("Pair the selected hex surface vertices or edges (double-click or C: a sharp edge chain) with "
                       "the chosen curve (core.feature-pair): core.project keeps them on it"));
  pairings_ = compactList("targets:pairings", {tr("Pairing"), tr("Curve"), tr("Vertices")});
  pairings_->setToolTip(tr("Feature pairings: the hex vertices drawn in the colour of their curve"));
  unpair_ = new QPushButton(tr("Unpair"), this);
  unpair_->setObjectName("targets:unpair");
  unpair_->setToolTip(tr("End the chosen pairing (core.feature-unpair)"));
  for (QPushButton* b : {pair_, unpair_}) b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);

  auto* buttons = new QGridLayout;
  int column = 0;
  for (QPushButton* b : {add_, remove_, project_}) {
    b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    buttons->addWidget(b, 0, column++);
  }
  // The dock shares the right column with Statistics, Groups and the History: in a scroll
  // area its content never sets the column's minimum height (a small window still gives
  // the other docks their share).
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(list_, 1);
  layout->addLayout(buttons);
  layout->addWidget(placement_);
  layout->addLayout(look);
  layout->addWidget(moveBox);
  layout->addWidget(curves_, 1);
  layout->addWidget(pair_);
  layout->addWidget(pairings_, 1);
  layout->addWidget(unpair_);
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName("targets:scroll");
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll);

  connect(add_, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Add target surface"), {}, fileFilter());
    if (!p.isEmpty()) addFile(p);
  });
  connect(remove_, &QPushButton::clicked, this, [this] { removeTarget(currentName()); });
  connect(project_, &QPushButton::clicked, this, [this] {
    if (!currentName().empty()) emit projectRequested(QString::fromStdString(currentName()));
  });
  connect(move_, &QPushButton::clicked, this, &TargetsPanel::moveByFields);
  connect(pair_, &QPushButton::clicked, this, &TargetsPanel::pairByList);
  connect(unpair_, &QPushButton::clicked, this, &TargetsPanel::unpairSelected);
  connect(pairings_, &QTreeWidget::currentItemChanged, this, &TargetsPanel::refreshControls);
  connect(list_, &QTreeWidget::currentItemChanged, this, &TargetsPanel::refreshControls);
  connect(list_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (column == 0) setShown(item->text(0).toStdString(), item->checkState(0) == Qt::Checked);
  });
  connect(colour_, &QToolButton::clicked, this, [this] {
    const std::string name = currentName();
    if (name.empty()) return;
    const QColor c = QColorDialog::getColor(display_.look(idOf(name)).colour, this, tr("Colour of %1").arg(QString::fromStdString(name)));
    if (c.isValid()) setColour(name, c);
  });
  connect(opacity_, &QSlider::valueChanged, this, [this](int v) {
    if (!currentName().empty()) setOpacity(currentName(), v / 100.0);
  });
  // A look changed (here, or reset with a new document): swatches and boxes follow, in
  // place — the change may come from a row's own check box, inside its itemChanged.
  connect(&display_, &TargetDisplay::changed, this, &TargetsPanel::refreshLooks);
  connect(&session_, &Session::meshChanged, this, &TargetsPanel::refresh);
  connect(&session_, &Session::documentReplaced, this, &TargetsPanel::refresh);
  connect(&session_, &Session::busyChanged, this, &TargetsPanel::refreshControls);
  refresh();
}

void TargetsPanel::resetMoveFields() {
  for (int k = 0; k < 3; ++k) translate_[k]->setValue(0), rotate_[k]->setValue(0);
  scale_->setValue(1);
}

std::string TargetsPanel::currentName() const {
  const QTreeWidgetItem* item = list_->currentItem();
  return item ? item->text(0).toStdString() : std::string();
}

std::uint32_t TargetsPanel::idOf(const std::string& name) const {
  if (session_.busy()) return 0;
  const kernel::Target* t = session_.document().state().findTarget(name);
  return t ? t->id : 0;
}

void TargetsPanel::selectTarget(const std::string& name) {
  if (stale_) refresh();
  for (int i = 0; i < list_->topLevelItemCount(); ++i)
    if (list_->topLevelItem(i)->text(0).toStdString() == name) list_->setCurrentItem(list_->topLevelItem(i));
}

void TargetsPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) refresh();
}

void TargetsPanel::refresh() {
  // Cheap (one row per target), but like the Groups dock it waits until it is shown: it
  // is a hidden tab by default, and the worker may own the document.
  if (!isVisible() || session_.busy()) {
    stale_ = true;
    return;
  }
  stale_ = false;
  const std::string current = currentName();
  const QSignalBlocker quiet(list_);  // check states set here are not the user's clicks
  list_->clear();
  const int iconSize = list_->fontMetrics().height() - 2;
  for (const kernel::Target& t : session_.document().state().targets()) {
    const TargetLook look = display_.look(t.id);
    auto* item = new QTreeWidgetItem(list_);
    item->setText(0, QString::fromStdString(t.name));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(0, look.shown ? Qt::Checked : Qt::Unchecked);
    item->setData(0, Qt::DecorationRole, swatch(look.colour, iconSize));
    item->setText(1, QString::number(qulonglong(t.surface ? t.surface->triangles.size() : 0)));
    item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
    item->setToolTip(0, tr("Check to show it in the viewport (a view setting, no event)"));
    if (t.name == current) list_->setCurrentItem(item);
  }
  // The only target is the one every button means.
  if (!list_->currentItem() && list_->topLevelItemCount() == 1) list_->setCurrentItem(list_->topLevelItem(0));
  list_->resizeColumnToContents(1);
  curvesOf_.clear();  // the target's blob may have changed (an undo of a re-add)
  refreshPairings();
  refreshControls();
}

void TargetsPanel::refreshCurves() {
  const std::string name = session_.busy() ? std::string() : currentName();
  if (name == curvesOf_ && curves_->topLevelItemCount() > 0) return;
  QTreeWidgetItem* chosen = curves_->currentItem();
  const int row = chosen ? curves_->indexOfTopLevelItem(chosen) : 0;
  curves_->clear();
  curvesOf_ = name;
  const kernel::Target* t = name.empty() ? nullptr : session_.document().state().findTarget(name);
  if (!t) return;
  auto* nearest = new QTreeWidgetItem(curves_);
  nearest->setText(0, tr("nearest to the selection"));
  nearest->setData(0, Qt::UserRole, qlonglong(-1));
  const FeatureColours colours(session_.document().state().targets(), curveCache_);
  const int iconSize = curves_->fontMetrics().height() - 2;
  const auto features = curveCache_.features(*t);
  for (std::size_t c = 0; c < features->curves.size(); ++c) {
    const spatial::FeatureCurve& curve = features->curves[c];
    const auto rgb = featurePaletteColour(colours.curve(t->id, c));
    auto* item = new QTreeWidgetItem(curves_);
    item->setText(0, QString::number(qulonglong(c)));
    item->setData(0, Qt::UserRole, qlonglong(c));
    item->setData(0, Qt::DecorationRole, swatch(QColor(rgb[0], rgb[1], rgb[2]), iconSize));
    item->setText(1, curve.closed ? tr("closed") : tr("open"));
    item->setText(2, QString::number(qulonglong(curve.points.size())));
    item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
  }
  curves_->setCurrentItem(curves_->topLevelItem(std::min(row, curves_->topLevelItemCount() - 1)));
  curves_->resizeColumnToContents(1);
  curves_->resizeColumnToContents(2);
}

void TargetsPanel::refreshPairings() {
  const QTreeWidgetItem* chosen = pairings_->currentItem();
  const qulonglong current = chosen ? chosen->data(0, Qt::UserRole).toULongLong() : 0;
  pairings_->clear();
  const kernel::DocumentState& state = session_.document().state();
  const auto& pairs = state.featurePairs();
  const FeatureColours colours(state.targets(), curveCache_);
  const int iconSize = pairings_->fontMetrics().height() - 2;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const kernel::FeaturePair& p = pairs[i];
    const auto rgb = featurePaletteColour(colours.pairing(state.targets(), pairs, i));
    auto* item = new QTreeWidgetItem(pairings_);
    item->setText(0, tr("feature %1").arg(p.id));
    item->setData(0, Qt::UserRole, qulonglong(p.id));
    item->setData(0, Qt::DecorationRole, swatch(QColor(rgb[0], rgb[1], rgb[2]), iconSize));
    item->setText(1, p.angle == kDrawnFeatureAngle ? tr("curve %1 of %2").arg(p.curve).arg(QString::fromStdString(p.target))
                                                   : tr("curve %1 of %2 at %3°")
                                                         .arg(p.curve)
                                                         .arg(QString::fromStdString(p.target))
                                                         .arg(p.angle));
    item->setText(2, QString::number(qulonglong(state.members(p.vertexSet()).size())));
    item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
    if (p.id == current) pairings_->setCurrentItem(item);
  }
  if (!pairings_->currentItem() && pairings_->topLevelItemCount() > 0) pairings_->setCurrentItem(pairings_->topLevelItem(0));
  pairings_->resizeColumnToContents(2);
}

void TargetsPanel::selectCurve(std::int64_t curve) {
  if (stale_) refresh();
  refreshCurves();
  for (int i = 0; i < curves_->topLevelItemCount(); ++i)
    if (curves_->topLevelItem(i)->data(0, Qt::UserRole).toLongLong() == curve) curves_->setCurrentItem(curves_->topLevelItem(i));
}

void TargetsPanel::refreshLooks() {
  if (stale_ || session_.busy()) return;  // the next refresh reads them anyway
  const QSignalBlocker quiet(list_);
  const int iconSize = list_->fontMetrics().height() - 2;
  for (int i = 0; i < list_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = list_->topLevelItem(i);
    const TargetLook look = display_.look(idOf(item->text(0).toStdString()));
    item->setCheckState(0, look.shown ? Qt::Checked : Qt::Unchecked);
    item->setData(0, Qt::DecorationRole, swatch(look.colour, iconSize));
  }
  refreshControls();
}

void TargetsPanel::refreshControls() {
  const bool idle = !session_.busy();
  const std::string name = currentName();
  const kernel::Target* t = idle && !name.empty() ? session_.document().state().findTarget(name) : nullptr;
  add_->setEnabled(idle);
  for (QWidget* w : {static_cast<QWidget*>(remove_), static_cast<QWidget*>(project_), static_cast<QWidget*>(move_),
                     static_cast<QWidget*>(colour_), static_cast<QWidget*>(opacity_), static_cast<QWidget*>(pair_)})
    w->setEnabled(t != nullptr);
  unpair_->setEnabled(idle && pairings_->currentItem() != nullptr);
  if (!stale_) refreshCurves();
  if (!t) {
    placement_->setText(list_->topLevelItemCount() == 0 ? tr("No targets: Add… reads a surface file") : tr("Select a target"));
    return;
  }
  // x' = A x + t: the translation column, and the uniform scale the determinant implies.
  const auto& r = t->placement.rows;
  placement_->setText(tr("%1: at (%2, %3, %4), scale %5")
                          .arg(QString::fromStdString(t->name))
                          .arg(r[3], 0, 'g', 5)
                          .arg(r[7], 0, 'g', 5)
                          .arg(r[11], 0, 'g', 5)
                          .arg(std::cbrt(t->placement.determinant()), 0, 'g', 5));
  const TargetLook look = display_.look(t->id);
  colour_->setIcon(QIcon(swatch(look.colour, 16)));
  const QSignalBlocker quiet(opacity_);
  opacity_->setValue(int(std::lround(look.opacity * 100)));
}

bool TargetsPanel::run(const char* operatorId, const kernel::Parameters& parameters) {
  const kernel::Operator* op = session_.registry().find(operatorId);
  if (!op) {
    emit error(tr("the plugin of %1 is not loaded").arg(operatorId));
    return false;
  }
  std::string problem;
  const bool ok = session_.apply(*op, parameters, &problem);
  if (!ok) emit error(QString::fromStdString(problem));
  return ok;
}

bool TargetsPanel::pairSelection(const std::string& name, std::int64_t curve) {
  if (name.empty()) {
    emit error(tr("Select the target whose curve to pair first"));
    return false;
  }
  // core.feature-pair takes vertices and edges; without them the runner would fall back
  // to the hovered element, which is not what the button means.
  const kernel::Selection& s = session_.selection();
  if (s.vertices.empty() && s.edges.empty()) {
    emit error(tr("Select hex surface vertices or edges to pair first (double-click an edge, or C: its sharp chain)"));
    return false;
  }
  return run("core.feature-pair", {{"target", name}, {"curve", curve}, {"angle", kDrawnFeatureAngle}});
}

bool TargetsPanel::pairByList() {
  const QTreeWidgetItem* item = curves_->currentItem();
  return pairSelection(currentName(), item ? item->data(0, Qt::UserRole).toLongLong() : -1);
}

bool TargetsPanel::unpair(std::uint32_t feature) {
  if (feature == 0) {
    emit error(tr("Choose the pairing to end first"));
    return false;
  }
  return run("core.feature-unpair", {{"feature", std::int64_t(feature)}});
}

bool TargetsPanel::unpairSelected() {
  const QTreeWidgetItem* item = pairings_->currentItem();
  return unpair(item ? std::uint32_t(item->data(0, Qt::UserRole).toULongLong()) : 0);
}

bool TargetsPanel::addFile(const QString& path, const QString& name) {
  kernel::Parameters p{{"file", QFileInfo(path).absoluteFilePath().toStdString()}};
  if (!name.trimmed().isEmpty()) p["name"] = name.trimmed().toStdString();
  return run("core.target-add", p);
}

bool TargetsPanel::removeTarget(const std::string& name) {
  if (name.empty()) {
    emit error(tr("Select the target to remove first"));
    return false;
  }
  return run("core.target-remove", {{"target", name}});
}

bool TargetsPanel::moveTarget(const std::string& name, const Vec3& translate, const Vec3& rotate, double scale) {
  if (name.empty()) {
    emit error(tr("Select the target to move first"));
    return false;
  }
  return run("core.target-transform", {{"target", name}, {"translate", translate}, {"rotate", rotate}, {"scale", scale}});
}

bool TargetsPanel::moveByFields() {
  const Vec3 t(translate_[0]->value(), translate_[1]->value(), translate_[2]->value());
  const Vec3 r(rotate_[0]->value(), rotate_[1]->value(), rotate_[2]->value());
  if (t.isZero() && r.isZero() && scale_->value() == 1) {
    emit error(tr("Type a move first: translate, rotate or scale"));
    return false;
  }
  if (!moveTarget(currentName(), t, r, scale_->value())) return false;
  resetMoveFields();
  return true;
}

void TargetsPanel::setShown(const std::string& name, bool shown) {
  if (const std::uint32_t id = idOf(name)) {
    TargetLook look = display_.look(id);
    look.shown = shown;
    display_.setLook(id, look);
  }
}

void TargetsPanel::setColour(const std::string& name, const QColor& colour) {
  if (const std::uint32_t id = idOf(name)) {
    TargetLook look = display_.look(id);
    look.colour = colour;
    display_.setLook(id, look);
  }
}

void TargetsPanel::setOpacity(const std::string& name, double opacity) {
  if (const std::uint32_t id = idOf(name)) {
    TargetLook look = display_.look(id);
    look.opacity = std::clamp(opacity, 0.0, 1.0);
    display_.setLook(id, look);
  }
}

}  // namespace hexforge::gui
