#include "hexforge/gui/operator_panel.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "hexforge/gui/session.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

OperatorPanel::OperatorPanel(Session& session, QWidget* parent) : QWidget(parent), session_(session) {
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(this);
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  title_->setWordWrap(true);  // "Refine 3×3×3  (core.refine3)" is wider than the dock
  title_->setObjectName("title");
  description_ = new QLabel(this);
  description_->setWordWrap(true);
  needs_ = new QLabel(this);
  needs_->setObjectName("needs");
  needs_->setWordWrap(true);
  form_ = new QWidget(this);
  formLayout_ = new QFormLayout(form_);
  formLayout_->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a vector's three fields go under its name
  formLayout_->setContentsMargins(0, 0, 0, 0);
  apply_ = new QPushButton(tr("Apply"), this);
  apply_->setObjectName("apply");
  previewBox_ = new QCheckBox(tr("Preview while editing"), this);
  previewBox_->setObjectName("preview");
  previewBox_->setChecked(true);
  previewNote_ = new QLabel(this);
  previewNote_->setObjectName("preview-note");
  previewNote_->setWordWrap(true);
  layout->addWidget(title_);
  layout->addWidget(description_);
  layout->addWidget(form_);
  layout->addWidget(needs_);
  layout->addWidget(previewBox_);
  layout->addWidget(previewNote_);
  layout->addWidget(apply_);
  layout->addStretch(1);
  connect(apply_, &QPushButton::clicked, this, &OperatorPanel::applyClicked);
  connect(&session_, &Session::selectionChanged, this, &OperatorPanel::refreshNeeds);
  connect(&session_, &Session::hoverChanged, this, &OperatorPanel::refreshNeeds);
  connect(&session_, &Session::busyChanged, this, &OperatorPanel::refreshNeeds);
  // The preview was of the old selection.
  connect(&session_, &Session::selectionChanged, this, &OperatorPanel::cancelOwnPreview);
  connect(previewBox_, &QCheckBox::toggled, this, [this](bool on) {
    if (on) fieldChanged();
    else cancelOwnPreview();
  });
  connect(&session_.runner(), &OperatorRunner::previewChanged, this, &OperatorPanel::refreshPreviewNote);
  setOperator(nullptr);
}

void OperatorPanel::setOperator(const Operator* op) {
  cancelOwnPreview();
  remember();
  op_ = op;
  rebuild();
}

void OperatorPanel::remember() {
  if (op_ && !op_->declaration().parameters.empty()) remembered_[op_->declaration().id] = parameters();
}

Parameters OperatorPanel::parametersFor(const Operator& op) const {
  if (&op == op_) return parameters();
  auto it = remembered_.find(op.declaration().id);
  return it == remembered_.end() ? Parameters{} : it->second;
}

void OperatorPanel::rebuild() {
  while (formLayout_->rowCount() > 0) formLayout_->removeRow(0);
  if (!op_) {
    title_->setText(tr("No operator"));
    description_->setText(tr("Choose an operator in Tools or press its shortcut."));
    needs_->clear();
    apply_->setEnabled(false);
    return;
  }
  const OperatorDeclaration& d = op_->declaration();
  title_->setText(QString::fromStdString(d.label + "  (" + d.id + ")"));
  description_->setText(QString::fromStdString(d.description));
  // The defaults as the kernel completes them (an Int default of a Real parameter becomes
  // a double, …): reading the declaration's variant directly could throw inside a slot.
  Parameters defaults = completeParameters(d, {});
  // Values kept from earlier in the session (they came from these very widgets, so they
  // have the declared types and ranges).
  if (auto it = remembered_.find(d.id); it != remembered_.end())
    for (const auto& [name, value] : it->second)
      if (auto slot = defaults.find(name); slot != defaults.end() && slot->second.index() == value.index()) slot->second = value;
  for (const ParamDeclaration& p : d.parameters) {
    QWidget* w = nullptr;
    const double lo = p.min.value_or(-1e9), hi = p.max.value_or(1e9);
    const ParamValue& value = defaults.at(p.name);
    switch (p.type) {
      case ParamType::Bool: {
        auto* c = new QCheckBox(form_);
        c->setChecked(std::get<bool>(value));
        w = c;
        break;
      }
      case ParamType::Int: {
        auto* s = new QSpinBox(form_);
        s->setRange(int(std::max(lo, double(std::numeric_limits<int>::min()))),
                    int(std::min(hi, double(std::numeric_limits<int>::max()))));
        s->setValue(int(std::get<std::int64_t>(value)));
        w = s;
        break;
      }
      case ParamType::Real: {
        auto* s = new QDoubleSpinBox(form_);
        s->setDecimals(6);
        s->setRange(lo, hi);
        s->setValue(std::get<double>(value));
        w = s;
        break;
      }
      case ParamType::String: {
        if (!p.choices.empty()) {
          auto* c = new QComboBox(form_);
          for (const auto& choice : p.choices) c->addItem(QString::fromStdString(choice));
          c->setCurrentText(QString::fromStdString(std::get<std::string>(value)));
          w = c;
        } else {
          w = new QLineEdit(QString::fromStdString(std::get<std::string>(value)), form_);
        }
        break;
      }
      case ParamType::Vec3: {
        // Three fields in a row: x, y, z, each with the declaration's range.
        w = new QWidget(form_);
        w->setProperty("vec3", true);
        auto* row = new QHBoxLayout(w);
        row->setContentsMargins(0, 0, 0, 0);
        const Vec3& v = std::get<Vec3>(value);
        for (int k = 0; k < 3; ++k) {
          auto* s = new QDoubleSpinBox(w);
          s->setObjectName(QString("xyz").mid(k, 1));
          // Three to a row in a narrow dock: no arrows (wheel and keys still step), fewer
          // decimals, and the row under its label (the form wraps long rows).
          s->setButtonSymbols(QAbstractSpinBox::NoButtons);
          s->setDecimals(4);
          s->setMinimumWidth(s->fontMetrics().horizontalAdvance("-0.0000") + 8);
          s->setRange(lo, hi);
          s->setValue(v[k]);
          s->setToolTip(QString("%1 (%2)").arg(QString::fromStdString(p.name), QString("xyz").mid(k, 1)));
          row->addWidget(s);
        }
        break;
      }
    }
    // After the values are set: a change from here on is the user's.
    if (auto* c = qobject_cast<QCheckBox*>(w)) connect(c, &QCheckBox::toggled, this, &OperatorPanel::fieldChanged);
    else if (auto* b = qobject_cast<QComboBox*>(w)) connect(b, &QComboBox::currentIndexChanged, this, &OperatorPanel::fieldChanged);
    else if (auto* l = qobject_cast<QLineEdit*>(w)) connect(l, &QLineEdit::textEdited, this, &OperatorPanel::fieldChanged);
    else if (auto* i = qobject_cast<QSpinBox*>(w)) connect(i, &QSpinBox::valueChanged, this, &OperatorPanel::fieldChanged);
    for (auto* d : w->findChildren<QDoubleSpinBox*>()) connect(d, &QDoubleSpinBox::valueChanged, this, &OperatorPanel::fieldChanged);
    if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) connect(d, &QDoubleSpinBox::valueChanged, this, &OperatorPanel::fieldChanged);
    w->setObjectName(QString::fromStdString("param:" + p.name));
    w->setToolTip(QString::fromStdString(p.help));
    formLayout_->addRow(QString::fromStdString(p.name), w);
  }
  refreshNeeds();
}

QWidget* OperatorPanel::parameterWidget(const std::string& name) const {
  return form_->findChild<QWidget*>(QString::fromStdString("param:" + name));
}

bool OperatorPanel::setParameter(const std::string& name, const ParamValue& value) {
  QWidget* w = parameterWidget(name);
  if (!w) return false;
  if (w->property("vec3").toBool()) {
    const Vec3* v = std::get_if<Vec3>(&value);
    if (!v) return false;
    for (int k = 0; k < 3; ++k) {
      auto* s = w->findChild<QDoubleSpinBox*>(QString("xyz").mid(k, 1));
      const QSignalBlocker quiet(s);
      s->setValue((*v)[k]);
    }
    remember();
    return true;
  }
  const QSignalBlocker quiet(w);  // not the user's edit: no preview
  if (auto* c = qobject_cast<QCheckBox*>(w)) {
    const bool* b = std::get_if<bool>(&value);
    if (!b) return false;
    c->setChecked(*b);
  } else if (auto* i = qobject_cast<QSpinBox*>(w)) {
    const std::int64_t* n = std::get_if<std::int64_t>(&value);
    if (!n) return false;
    i->setValue(int(*n));
  } else if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) {
    const double* x = std::get_if<double>(&value);
    if (!x) return false;
    d->setValue(*x);
  } else if (auto* b = qobject_cast<QComboBox*>(w)) {
    const std::string* t = std::get_if<std::string>(&value);
    if (!t || b->findText(QString::fromStdString(*t)) < 0) return false;
    b->setCurrentText(QString::fromStdString(*t));
  } else if (auto* l = qobject_cast<QLineEdit*>(w)) {
    const std::string* t = std::get_if<std::string>(&value);
    if (!t) return false;
    l->setText(QString::fromStdString(*t));
  } else {
    return false;
  }
  remember();
  return true;
}

Parameters OperatorPanel::parameters() const {
  Parameters out;
  if (!op_) return out;
  for (const ParamDeclaration& p : op_->declaration().parameters) {
    QWidget* w = parameterWidget(p.name);
    if (w && w->property("vec3").toBool()) {
      Vec3 v;
      for (int k = 0; k < 3; ++k) v[k] = w->findChild<QDoubleSpinBox*>(QString("xyz").mid(k, 1))->value();
      out[p.name] = v;
    } else if (auto* c = qobject_cast<QCheckBox*>(w)) out[p.name] = c->isChecked();
    else if (auto* s = qobject_cast<QSpinBox*>(w)) out[p.name] = std::int64_t(s->value());
    else if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) out[p.name] = d->value();
    else if (auto* b = qobject_cast<QComboBox*>(w)) out[p.name] = b->currentText().toStdString();
    else if (auto* l = qobject_cast<QLineEdit*>(w)) out[p.name] = l->text().toStdString();
  }
  return out;
}

void OperatorPanel::refreshNeeds() {
  if (!op_) return;
  const OperatorDeclaration& d = op_->declaration();
  auto count = [](const Selection& s) { return s.hexes.size() + s.faces.size() + s.edges.size() + s.vertices.size(); };
  const std::size_t selected = count(session_.selectionFor(d, false));
  // With nothing selected the operator takes what is under the cursor: say so, rather
  // than calling the hovered element "selected".
  const std::size_t n = selected > 0 ? selected : count(session_.selectionFor(d));
  QString text;
  if (d.accepts == kSelectNothing) text = tr("Works on the whole mesh.");
  else
    text = tr("Needs: %1%2 — %3")
               .arg(QString::fromStdString(describeSelectionKinds(d.accepts)))
               .arg(d.selectionRequired ? "" : tr(" (optional)"))
               .arg(selected > 0 ? tr("%1 selected").arg(selected)
                                 : n > 0 ? tr("nothing selected, %1 hovered").arg(n) : tr("nothing selected"));
  needs_->setText(text);
  apply_->setEnabled(!session_.busy() && (!d.selectionRequired || n > 0));
}

bool OperatorPanel::previewing() const {
  const OperatorRunner& runner = session_.runner();
  return runner.previewOwner() == this && (runner.previewing() || runner.previewPending());
}

void OperatorPanel::cancelOwnPreview() {
  if (session_.runner().previewOwner() == this) session_.runner().cancelPreview();
  refreshPreviewNote();
}

void OperatorPanel::fieldChanged() {
  if (!op_ || !previewBox_->isChecked() || session_.busy()) return;
  const OperatorDeclaration& d = op_->declaration();
  const Selection selection = session_.selectionFor(d, false);
  OperatorRunner& runner = session_.runner();
  if (d.accepts != kSelectNothing && selection.empty() && d.selectionRequired) {
    cancelOwnPreview();
    previewNote_->setText(tr("Preview: select what it works on to see it"));
    return;
  }
  const Parameters p = parameters();
  // What would go to the worker is not previewed: the GUI thread would stall on it.
  std::optional<std::size_t> work;
  try {
    work = runner.estimatedWork(*op_, p, selection);
  } catch (const std::exception& e) {
    cancelOwnPreview();
    previewNote_->setText(tr("Preview refused: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  const std::size_t size = work ? *work : session_.document().mesh().liveHexCount();
  if (size >= runner.asyncThreshold()) {
    cancelOwnPreview();
    previewNote_->setText(tr("Preview: too big to preview here (Apply runs it on the worker)"));
    return;
  }
  runner.schedulePreview(*op_, p, selection, this);
}

void OperatorPanel::refreshPreviewNote() {
  const OperatorRunner& runner = session_.runner();
  if (runner.previewOwner() != this) {
    previewNote_->clear();
    return;
  }
  if (!runner.previewError().empty())
    previewNote_->setText(tr("Preview refused: %1").arg(QString::fromStdString(runner.previewError())));
  else if (runner.previewing())
    previewNote_->setText(tr("Preview: %1 — Apply makes it one event")
                              .arg(QString::fromStdString(session_.document().previewEvent()->label)));
  else
    previewNote_->setText(tr("Preview: nothing changes"));
}

void OperatorPanel::applyClicked() {
  if (!op_) return;
  remember();
  OperatorRunner& runner = session_.runner();
  if (previewing()) {
    runner.flushPreview();  // the fields' last values
    if (runner.previewOwner() == this && runner.previewing() && runner.previewError().empty()) {
      runner.confirmPreview();
      return;
    }
  }
  session_.apply(*op_, parameters());
}

}  // namespace hexforge::gui
