#pragma once
// The 3D viewport: draws the session's Scene, picks under the cursor through the BVH
// (hovered face, its closest edge and vertex), selects on click (what the active
// operator wants), rectangle-selects vertices, orbits / pans / zooms, and shows a
// clipping plane that reveals interior hexes.
//
// Mouse: left drag orbit, right or middle drag pan, wheel zoom to cursor, click select
// (Ctrl+click add/remove), Shift+drag rectangle (Shift+Ctrl add, Shift+Alt subtract),
// Alt+drag up/down moves the clipping plane.

#include <chrono>
#include <optional>
#include <vector>

#include <QOpenGLWidget>
#include <QPoint>
#include <QRect>

#include "hexforge/gui/camera.hpp"
#include "hexforge/gui/mesh_renderer.hpp"
#include "hexforge/gui/session.hpp"

class QPainter;

namespace hexforge::gui {

enum class RectangleMode { Replace, Add, Subtract };

class Viewport : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit Viewport(Session& session, QWidget* parent = nullptr);
  ~Viewport() override;

  Camera& camera() { return camera_; }
  RenderStyle& style() { return style_; }
  void setStandardView(const char* name);  // and fit
  void fitAll();
  void setOrthographic(bool on);
  void setColorBySj(bool on);
  void setHangingVertices(std::vector<kernel::VertexId> vertices);

  // What lies under a widget pixel (logical coordinates).
  std::optional<spatial::SurfaceHit> pickAt(QPointF pixel) const;
  void hoverAt(QPointF pixel);  // as a mouse move does
  // Picks again at the cursor's last position in the viewport (none once it left): after
  // every change of the camera, the view, the mesh or the size, so that a shortcut acts
  // on what is under the cursor now, not on what was there at the last mouse move.
  void repick();
  const std::optional<QPointF>& cursor() const { return cursor_; }
  void clickAt(QPointF pixel, bool toggle);

  // Vertices whose projection lies in `rect`: visible ones only, or all ("through").
  std::vector<kernel::VertexId> verticesInRectangle(const QRect& rect, bool through) const;
  void rectangleSelect(const QRect& rect, RectangleMode mode);
  void setSelectThrough(bool on) { through_ = on; }
  bool selectThrough() const { return through_; }

  // Benchmarks: glFinish at the end of each paintGL, so that a frame's time is the time
  // until the picture exists; framesPainted() counts paintGL calls.
  void setFinishFrames(bool on) { finishFrames_ = on; }
  std::size_t framesPainted() const { return framesPainted_; }
  double lastFrameMs() const { return lastFrameMs_; }
  std::chrono::steady_clock::time_point lastFrameStart() const { return lastFrameStart_; }

  // Clip: axis -1 off, else keep hexes whose centroid is below `fraction` of the bounds.
  void setClip(int axis, double fraction);
  int clipAxis() const { return clipAxis_; }
  double clipFraction() const { return clipFraction_; }

 signals:
  void hintChanged(const QString& hint);
  void clipMoved(double fraction);  // by dragging in the viewport

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  std::vector<Overlay> overlays() const;
  void drawLegend(QPainter& painter);
  void onDocumentReplaced();

  Session& session_;
  Camera camera_;
  MeshRenderer renderer_;
  RenderStyle style_;
  std::vector<kernel::VertexId> hanging_;
  bool through_ = false;
  int clipAxis_ = -1;
  double clipFraction_ = 0.5;
  bool clipPending_ = false;
  // Mouse state.
  QPoint pressPos_, lastPos_;
  Qt::MouseButton pressButton_ = Qt::NoButton;
  Qt::KeyboardModifiers pressModifiers_;
  bool dragged_ = false;
  std::optional<QPointF> cursor_;
  bool finishFrames_ = false;
  std::size_t framesPainted_ = 0;
  double lastFrameMs_ = 0;
  std::chrono::steady_clock::time_point lastFrameStart_;  // last position of the mouse over the viewport
  std::optional<QRect> rubberBand_;
};

}  // namespace hexforge::gui
