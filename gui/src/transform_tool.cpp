#include "hexforge/gui/transform_tool.hpp"

#include <cmath>
#include <numbers>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>

#include "hexforge/gui/selection_geometry.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/gui/viewport.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

namespace {

constexpr const char* kTransform = "core.transform";
constexpr double kDegrees = 180.0 / std::numbers::pi;
const char* const kAxisNames[] = {"X", "Y", "Z"};
const QColor kAxisColors[] = {QColor(220, 50, 50), QColor(60, 170, 60), QColor(50, 90, 230)};

// The degrees from a to b, in (-180, 180].
double wrapDegrees(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

}  // namespace

TransformTool::TransformTool(Viewport& viewport, Session& session, TransformKind kind)
    : ToolMode(&viewport), viewport_(viewport), session_(session), kind_(kind) {}

bool TransformTool::begin() {
  if (session_.busy()) {
    why_ = tr("an operator is still running");
    return false;
  }
  op_ = session_.registry().find(kTransform);
  if (!op_) {
    why_ = tr("%1 is not available (no plugin provides it)").arg(kTransform);
    return false;
  }
  // What is selected (of the kinds core.transform takes), else the hovered element as a
  // click would pick it now.
  const SelectionModel& model = session_.selectionModel();
  selection_ = model.selectionFor(op_->declaration(), false);
  if (selection_.empty() && model.hover()) {
    const auto& h = *model.hover();
    switch (model.pickKind()) {
      case PickKind::Face: selection_.faces = {h.face}; break;
      case PickKind::Hex: selection_.hexes = {h.face.hex}; break;
      case PickKind::Edge: selection_.edges = {{std::min(h.edge.first, h.edge.second), std::max(h.edge.first, h.edge.second)}}; break;
      case PickKind::Vertex: selection_.vertices = {h.vertex}; break;
    }
  }
  const Mesh& mesh = session_.document().mesh();
  vertices_ = selectionVertices(mesh, selection_);
  if (vertices_.empty()) {
    why_ = tr("nothing selected and nothing under the cursor");
    return false;
  }
  pivot_ = centroidOf(mesh, vertices_);
  frame_ = localAxes(mesh, vertices_);
  session_.runner().cancelPreview();  // a panel's preview is not what this moves from
  // Without a cursor over the viewport (keys only) the motion starts beside the pivot.
  Camera c = viewport_.camera();
  c.setViewport(viewport_.width(), viewport_.height());
  const Vec3 p = c.project(pivot_);
  start_ = current_ = viewport_.cursor().value_or(QPointF(p.x() + 80, p.y()));
  connect(&session_.runner(), &OperatorRunner::previewChanged, this, [this] {
    if (active()) emit statusChanged(status());
  });
  emit statusChanged(status());
  return true;
}

Vec3 TransformTool::axisVector() const {
  if (axis_ < 0) return Vec3::Zero();
  return local_ ? Vec3(frame_.col(axis_)) : Vec3(Vec3::Unit(axis_));
}

std::optional<double> TransformTool::typedValue() const {
  QString digits = typed_;
  const bool negative = digits.startsWith('-');
  if (negative) digits.remove(0, 1);
  if (digits.isEmpty()) return std::nullopt;
  bool ok = false;
  const double v = digits.toDouble(&ok);  // C locale: '.' is the decimal point
  if (!ok) return std::nullopt;
  return negative ? -v : v;
}

Vec3 TransformTool::mouseTranslation() const {
  // Both cursor positions on the plane through the pivot facing the camera.
  Camera c = viewport_.camera();
  c.setViewport(viewport_.width(), viewport_.height());
  const Vec3 n = c.viewDirection();
  auto onPlane = [&](QPointF px) -> Vec3 {
    const Ray r = c.ray(px.x(), px.y());
    const double dn = r.direction.dot(n);
    if (std::abs(dn) < 1e-12) return pivot_;
    return r.origin + ((pivot_ - r.origin).dot(n) / dn) * r.direction;
  };
  return onPlane(current_) - onPlane(start_);
}

double TransformTool::mouseValue() const {
  Camera c = viewport_.camera();
  c.setViewport(viewport_.width(), viewport_.height());
  const Vec3 ps = c.project(pivot_);
  const QPointF pivotPx(ps.x(), ps.y());
  switch (kind_) {
    case TransformKind::Grab: {
      // The parameter s of the point pivot + s·axis closest to the cursor's ray.
      const Vec3 a = axisVector();
      auto along = [&](QPointF px) {
        const Ray r = c.ray(px.x(), px.y());
        const Vec3 w0 = pivot_ - r.origin;
        const double b = a.dot(r.direction);
        const double den = 1 - b * b;
        return den < 1e-9 ? 0.0 : (b * r.direction.dot(w0) - a.dot(w0)) / den;
      };
      return along(current_) - along(start_);
    }
    case TransformKind::Rotate: {
      // Counter-clockwise on screen turns the mesh counter-clockwise as seen: positive
      // about an axis pointing at the viewer.
      const Vec3 towardEye = -c.viewDirection();
      return axis_ >= 0 && axisVector().dot(towardEye) < 0 ? -sweptDegrees_ : sweptDegrees_;
    }
    case TransformKind::Scale: {
      const QPointF a = start_ - pivotPx, b = current_ - pivotPx;
      return std::hypot(b.x(), b.y()) / std::max(std::hypot(a.x(), a.y()), 1.0);
    }
  }
  return 0;
}

Parameters TransformTool::parameters() const {
  const std::optional<double> typed = typedValue();
  const bool negate = !typed && typed_.startsWith('-');  // '-' alone negates the mouse's value
  Parameters p;
  switch (kind_) {
    case TransformKind::Grab: {
      p["mode"] = std::string("translate");
      Vec3 by;
      if (typed) by = *typed * (axis_ >= 0 ? axisVector() : Vec3(Vec3::UnitX()));  // Blender: X when none is locked
      else if (axis_ >= 0) by = mouseValue() * axisVector();
      else by = mouseTranslation();
      p["by"] = negate ? Vec3(-by) : by;
      break;
    }
    case TransformKind::Rotate: {
      Camera c = viewport_.camera();
      double angle = typed ? *typed : mouseValue();
      if (negate) angle = -angle;
      p["mode"] = std::string("rotate");
      p["angle"] = std::fmod(angle, 360.0);  // the declared range is ±360
      p["axis"] = axis_ >= 0 ? axisVector() : Vec3(-c.viewDirection());
      break;
    }
    case TransformKind::Scale: {
      double f = typed ? *typed : mouseValue();
      if (negate) f = -f;
      Vec3 factor = Vec3::Constant(f);
      if (axis_ >= 0) factor = Vec3::Ones(), factor[axis_] = f;
      p["mode"] = std::string("scale");
      p["factor"] = factor;
      break;
    }
  }
  return p;
}

bool TransformTool::moves(const Parameters& p) const {
  switch (kind_) {
    case TransformKind::Grab: return std::get<Vec3>(p.at("by")) != Vec3::Zero();
    case TransformKind::Rotate: return std::get<double>(p.at("angle")) != 0;
    case TransformKind::Scale: return std::get<Vec3>(p.at("factor")) != Vec3::Ones();
  }
  return false;
}

void TransformTool::refresh() {
  why_.clear();
  const Parameters p = parameters();
  // A value that moves nothing (the cursor back at its start, a typed 0) shows head's
  // state: core.transform would refuse it as moving nothing, which is no error here.
  if (moves(p)) session_.runner().schedulePreview(*op_, p, selection_, this);
  else session_.runner().cancelPreview();
  emit statusChanged(status());
  viewport_.update();
}

void TransformTool::lockAxis(int axis) {
  if (axis_ != axis) {
    axis_ = axis;
    local_ = false;
  } else if (!local_ && kind_ != TransformKind::Scale) {
    local_ = true;
  } else {
    axis_ = -1;
    local_ = false;
  }
  refresh();
}

bool TransformTool::mousePress(QMouseEvent& e) {
  if (e.button() == Qt::LeftButton) confirm();
  else if (e.button() == Qt::RightButton) cancel();
  return true;
}

bool TransformTool::mouseMove(QMouseEvent& e) {
  const QPointF to = e.position();
  if (kind_ == TransformKind::Rotate) {
    Camera c = viewport_.camera();
    c.setViewport(viewport_.width(), viewport_.height());
    const Vec3 ps = c.project(pivot_);
    // Screen y grows downwards: negate it for counter-clockwise-positive angles.
    auto angle = [&](QPointF q) { return std::atan2(-(q.y() - ps.y()), q.x() - ps.x()) * kDegrees; };
    sweptDegrees_ += wrapDegrees(angle(to) - angle(current_));
  }
  current_ = to;
  refresh();
  return true;
}

bool TransformTool::key(QKeyEvent& e) {
  const int k = e.key();
  if (k == Qt::Key_Escape) {
    cancel();
  } else if (k == Qt::Key_Return || k == Qt::Key_Enter) {
    confirm();
  } else if (k == Qt::Key_X || k == Qt::Key_Y || k == Qt::Key_Z) {
    lockAxis(k - Qt::Key_X);
  } else if (k >= Qt::Key_0 && k <= Qt::Key_9) {
    typed_ += QChar('0' + (k - Qt::Key_0));
    refresh();
  } else if (k == Qt::Key_Period || k == Qt::Key_Comma) {
    if (!typed_.contains('.')) typed_ += (typed_.isEmpty() || typed_ == "-") ? "0." : ".";
    refresh();
  } else if (k == Qt::Key_Minus) {
    typed_ = typed_.startsWith('-') ? typed_.mid(1) : "-" + typed_;
    refresh();
  } else if (k == Qt::Key_Backspace) {
    typed_.chop(1);
    refresh();
  }
  return true;  // everything else is swallowed: no shortcut acts in the middle of a move
}

void TransformTool::confirm() {
  OperatorRunner& runner = session_.runner();
  runner.flushPreview();
  if (!runner.previewError().empty()) {
    why_ = tr("cannot confirm a refused value");
    emit statusChanged(status());
    return;
  }
  if (!runner.previewing()) {
    emit session_.message(tr("Nothing moved"), false);
    finish();
    return;
  }
  runner.confirmPreview();  // its label (or its refusal) goes to the status bar
  finish();
}

void TransformTool::cancel() {
  session_.runner().cancelPreview();
  finish();
}

QString TransformTool::status() const {
  if (!active() || !op_) return why_;
  static const char* const names[] = {"Grab", "Rotate", "Scale"};
  QString axis;
  if (axis_ >= 0) axis = (local_ ? tr("local ") : QString()) + kAxisNames[axis_];
  else axis = kind_ == TransformKind::Grab ? tr("free") : kind_ == TransformKind::Rotate ? tr("view axis") : tr("uniform");
  QString value;
  if (!typed_.isEmpty()) {
    value = typed_ + "|";
  } else {
    const Parameters p = parameters();
    switch (kind_) {
      case TransformKind::Grab: {
        const Vec3 by = std::get<Vec3>(p.at("by"));
        value = axis_ >= 0 ? QString::number(mouseValue(), 'f', 3)
                           : QString("(%1, %2, %3)").arg(by.x(), 0, 'f', 3).arg(by.y(), 0, 'f', 3).arg(by.z(), 0, 'f', 3);
        break;
      }
      case TransformKind::Rotate: value = QString::number(std::get<double>(p.at("angle")), 'f', 1) + "°"; break;
      case TransformKind::Scale: value = "×" + QString::number(mouseValue(), 'f', 3); break;
    }
  }
  QString text = QString("%1  %2  %3").arg(tr(names[int(kind_)]), axis, value);
  const OperatorRunner& runner = session_.runner();
  if (!runner.previewError().empty() && runner.previewOwner() == this)
    text += tr("  — refused: %1 (the last valid value is shown; change it, or Esc)")
                .arg(QString::fromStdString(runner.previewError()));
  else if (!why_.isEmpty())
    text += "  — " + why_;
  else
    text += tr("  — Enter/click confirm, Esc/right-click cancel");
  return text;
}

void TransformTool::addOverlays(std::vector<Overlay>& out) const {
  // The locked axis as a line through the pivot, long enough to cross the view.
  if (axis_ < 0) return;
  const Vec3 a = axisVector();
  const double reach = 4 * std::max(1.0, (viewport_.camera().eye() - pivot_).norm());
  Overlay line{.color = kAxisColors[axis_], .pointSize = 1, .throughSurface = true};
  for (const Vec3& p : {Vec3(pivot_ - reach * a), Vec3(pivot_ + reach * a)})
    for (int k = 0; k < 3; ++k) line.segments.push_back(float(p[k]));
  out.push_back(std::move(line));
}

void TransformTool::paint(QPainter& painter) const {
  Camera c = viewport_.camera();
  c.setViewport(viewport_.width(), viewport_.height());
  const Vec3 ps = c.project(pivot_);
  const QPointF pivotPx(ps.x(), ps.y());
  // From the pivot to the cursor, as Blender draws it for rotate and scale.
  if (kind_ != TransformKind::Grab) {
    painter.setPen(QPen(QColor(40, 40, 40, 180), 1, Qt::DashLine));
    painter.drawLine(pivotPx, current_);
  }
  drawPivotMarker(painter, pivotPx);
}

}  // namespace hexforge::gui
