#pragma once
// A modal tool in the viewport: grab / rotate / scale today, paste and target alignment
// later. While one is active the viewport hands it every mouse and key event first
// (what it takes, the viewport does nothing else with), keys included: no window
// shortcut fires (the viewport accepts their ShortcutOverride), so X, Esc, digits and
// Enter reach the tool, not the Mesh menu or "clear selection". It draws over the mesh
// (overlays in 3D, a QPainter pass on top) and has one status line, which the window
// shows in its status bar. It ends itself (finished()) on confirm or cancel; the
// viewport also cancels it when the viewport loses the keyboard focus to another widget
// or window, or the document is replaced.
//
// A tool changes the document only through the OperatorRunner (previews, then one
// confirmed event), like everything else in the GUI.

#include <vector>

#include <QObject>
#include <QPointF>
#include <QString>

#include "hexforge/gui/mesh_renderer.hpp"

class QKeyEvent;
class QMouseEvent;
class QPainter;
class QWheelEvent;

namespace hexforge::gui {

// The pivot as tools and the selection show it: a ring with a cross (widget pixels).
void drawPivotMarker(QPainter& painter, QPointF at);

class ToolMode : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;
  ~ToolMode() override = default;

  // Once, as the viewport makes it active. False: it cannot run (status() says why) and
  // the viewport drops it.
  virtual bool begin() = 0;
  // Events: true when taken. By default a tool takes every mouse button and key, and
  // leaves the wheel to the viewport (zooming while grabbing is harmless: values are
  // computed with the camera of the moment).
  virtual bool mousePress(QMouseEvent&) { return true; }
  virtual bool mouseMove(QMouseEvent&) { return true; }
  virtual bool mouseRelease(QMouseEvent&) { return true; }
  virtual bool wheel(QWheelEvent&) { return false; }
  virtual bool key(QKeyEvent&) { return true; }
  // Whether a key goes to key() rather than to a window shortcut.
  virtual bool wantsKey(const QKeyEvent&) const { return true; }
  // What it draws: depth-tested or see-through overlays, and on top with a painter
  // (logical widget pixels).
  virtual void addOverlays(std::vector<Overlay>&) const {}
  virtual void paint(QPainter&) const {}
  virtual QString status() const = 0;
  // Ends it without changing the document (a preview is cancelled bit for bit).
  virtual void cancel() = 0;
  bool active() const { return active_; }

 signals:
  void statusChanged(const QString& text);
  void finished();  // confirmed or cancelled: the viewport drops it

 protected:
  // Call once: marks the tool done and tells the viewport.
  void finish() {
    if (!active_) return;
    active_ = false;
    emit finished();
  }

 private:
  bool active_ = true;
};

}  // namespace hexforge::gui
