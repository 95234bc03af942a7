#pragma once
// The 3D viewport: draws the session's Scene, picks under the cursor through the BVH
// (hovered face, its closest edge and vertex), selects on click (what the active
// operator wants), rectangle-selects vertices, orbits / pans / zooms, and shows a
// clipping plane that reveals interior hexes.
//
// Mouse: left drag orbit, right or middle drag pan, wheel zoom to cursor, click select
// (Ctrl+click or Shift+click add/remove), Alt+click the face loop across the hovered edge
// (Ctrl+Alt / Shift+Alt add it), double-click the chain of sharp edges through the hovered
// edge (Ctrl / Shift+double-click add it), Shift+drag rectangle (Shift+Ctrl add, Shift+Alt subtract);
// the clipping plane moves by dragging its handle (drawn beyond the plane's top corner: no
// modifier, so no window manager can take the gesture) or by Alt+drag up/down.
// gestures() is the list the Shortcuts dialog shows. A modal tool (ToolMode: grab,
// rotate, scale) gets every event first while it is active.

#include <chrono>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <QOpenGLWidget>
#include <QPoint>
#include <QRect>

#include "hexforge/gui/camera.hpp"
#include "hexforge/gui/feature_geometry.hpp"
#include "hexforge/gui/feature_renderer.hpp"
#include "hexforge/gui/mesh_renderer.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/gui/target_display.hpp"
#include "hexforge/gui/target_renderer.hpp"
#include "hexforge/gui/tool_mode.hpp"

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
  // How each target is shown (the Target dock sets it; a change repaints).
  TargetDisplay& targetDisplay() { return targetDisplay_; }
  const TargetRenderer& targetRenderer() const { return targets_; }
  // The targets' sharp curves (computed once per target blob; the Target dock lists them)
  // and their colours, the same in the dock and the picture.
  FeatureCurveCache& featureCurves() { return featureCurves_; }
  const FeatureRenderer& featureRenderer() const { return features_; }
  FeatureColours featureColours();
  void setStandardView(const char* name);  // and fit
  void fitAll();
  void setOrthographic(bool on);
  void setColorBySj(bool on);
  void setShowGroups(bool on);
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
  // Alt+click: the face loop across the hit's edge (on the shown surface) and its vertices.
  void faceLoopAt(QPointF pixel, bool add);
  void faceLoopUnderCursor(bool add);  // at the last cursor position (the L key); none outside
  // Double-click: the hit's edge and the sharp surface edges it continues into
  // (sharpEdgeChain(), edge_chain.hpp) become the selected edges (or are added to them).
  void edgeChainAt(QPointF pixel, bool add);
  void edgeChainUnderCursor(bool add);  // the C key


  // ---- modal tools ----
  // Makes `tool` the active one (cancelling a running one first) and takes the keyboard
  // focus; false when the tool refused to begin (`why` gets its status(): the reason).
  bool startTool(std::unique_ptr<ToolMode> tool, QString* why = nullptr);
  ToolMode* tool() const { return tool_.get(); }
  void cancelTool();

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
  double clipOffset() const;  // the plane's coordinate along its axis
  // Where the plane's drag handle is drawn (widget pixels); none while the clip is off.
  std::optional<QPointF> clipHandlePosition() const;

  static constexpr double kClipHandleRadius = 8;
  // The mouse gestures, as (gesture, what it does): the one list the help shows.
  static const std::vector<std::pair<QString, QString>>& gestures();

 signals:
  void hintChanged(const QString& hint);
  void toolStatusChanged(const QString& status);  // "" once no tool is active
  void clipMoved(double fraction);  // by dragging in the viewport

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void leaveEvent(QEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void focusOutEvent(QFocusEvent* e) override;
  bool event(QEvent* e) override;

 private:
  std::vector<Overlay> overlays() const;
  // The pairings' hex vertices and the surface edges between them, each pairing in its
  // curve's colour; kept until the mesh, the pairings, the clip or the document change.
  const std::vector<Overlay>& pairingOverlays() const;
  void drawLegend(QPainter& painter);
  void drawSelectionPivot(QPainter& painter);
  void endTool();
  void drawClipPlane(QPainter& painter);
  // The plane's outline (the bounds' cross-section) and the screen vector of a sweep
  // from the bounds' low to high end along the axis, for the handle.
  std::vector<QPointF> clipOutline() const;
  QPointF clipSweep() const;
  void dragClipTo(double fraction);  // moves the plane and tells the toolbar
  void onDocumentReplaced();

  Session& session_;
  Camera camera_;
  MeshRenderer renderer_;
  TargetRenderer targets_;
  TargetDisplay targetDisplay_;
  TargetBounds targetBounds_;  // fit all frames the targets too
  mutable FeatureCurveCache featureCurves_;  // filled on first use, also from const drawing code
  FeatureRenderer features_;
  FeatureColours curveColours_;  // of the last state read: the lines keep them while the worker runs
  mutable std::optional<std::vector<Overlay>> pairingOverlays_;
  bool chainClick_ = false;  // the release ending a double-click selects nothing more
  RenderStyle style_;
  std::vector<kernel::VertexId> hanging_;
  bool through_ = false;
  int clipAxis_ = -1;
  double clipFraction_ = 0.5;
  bool clipPending_ = false;
  bool navigated_ = false;  // orbited, panned or zoomed since the last fit
  Vec3 clipLo_ = Vec3::Zero(), clipHi_ = Vec3::Ones();  // bounds the fraction is of
  bool clipDrag_ = false;  // the press was on the plane's handle
  double clipPressFraction_ = 0;
  QPointF clipPressSweep_;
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
  std::unique_ptr<ToolMode> tool_;
};

}  // namespace hexforge::gui
