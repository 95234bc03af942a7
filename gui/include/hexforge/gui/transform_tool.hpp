#pragma once
// Blender-style modal grab / rotate / scale (G, R, S) of the selected elements — or, with
// nothing selected, of the hovered one as a click would pick it — through core.transform.
//
// Mouse motion drives the value, computed from the press-time cursor and the camera of
// the moment: grab moves in the view plane through the pivot (or along the locked axis:
// the point of the axis line closest to the mouse ray), rotate turns by the angle the
// cursor swept around the pivot on screen (about the view axis, or the locked axis),
// scale by the ratio of the cursor's distances to the pivot on screen. X, Y, Z lock the
// world axis; the same key again the local axis (localAxes(): the selection's principal
// axes, Z its normal), a third time unlocks. Scale has no local axes (core.transform
// scales along world axes only): its second press unlocks. Typing sets the value
// exactly: digits and '.', '-' negates, Backspace deletes (grab: the distance along the
// locked axis, X when none is locked; rotate: degrees; scale: the factor). Enter or a left
// click confirms: exactly one event. Esc or a right click cancels: the mesh as before,
// bit for bit. Previews follow through OperatorRunner::schedulePreview (one per frame).
// A refused value (an inverting move) keeps the last valid preview on screen, says why in
// the status line, and cannot be confirmed until the value is valid again (Esc cancels).

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QPointF>
#include <QString>

#include "hexforge/gui/tool_mode.hpp"
#include "hexforge/kernel/operator.hpp"

namespace hexforge::gui {

class Session;
class Viewport;

enum class TransformKind { Grab, Rotate, Scale };

class TransformTool : public ToolMode {
  Q_OBJECT

 public:
  TransformTool(Viewport& viewport, Session& session, TransformKind kind);

  bool begin() override;
  bool mousePress(QMouseEvent& e) override;
  bool mouseMove(QMouseEvent& e) override;
  bool key(QKeyEvent& e) override;
  void addOverlays(std::vector<Overlay>& out) const override;
  void paint(QPainter& painter) const override;
  QString status() const override;
  void cancel() override;

  void confirm();
  TransformKind kind() const { return kind_; }
  int axis() const { return axis_; }  // -1: none locked
  bool localAxis() const { return local_; }
  const QString& typed() const { return typed_; }
  const kernel::Vec3& pivot() const { return pivot_; }
  // core.transform's parameters for the current mouse position or typed value.
  kernel::Parameters parameters() const;

 private:
  // The locked axis as a unit world vector.
  kernel::Vec3 axisVector() const;
  std::optional<double> typedValue() const;
  double mouseValue() const;         // along the locked axis / degrees / factor
  kernel::Vec3 mouseTranslation() const;  // grab without an axis: in the view plane
  bool moves(const kernel::Parameters& p) const;
  void refresh();  // a new value: preview it (or cancel the preview when it moves nothing)
  void lockAxis(int axis);

  Viewport& viewport_;
  Session& session_;
  TransformKind kind_;
  const kernel::Operator* op_ = nullptr;
  kernel::Selection selection_;
  std::vector<kernel::VertexId> vertices_;
  kernel::Vec3 pivot_ = kernel::Vec3::Zero();
  Eigen::Matrix3d frame_ = Eigen::Matrix3d::Identity();  // the local axes (columns)
  QPointF start_, current_;
  double sweptDegrees_ = 0;  // rotate: accumulated over the moves, so turns add up
  int axis_ = -1;
  bool local_ = false;
  QString typed_;
  QString why_;  // why it cannot start, or the last confirm refusal
};

}  // namespace hexforge::gui
