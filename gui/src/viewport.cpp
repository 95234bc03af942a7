#include "hexforge/gui/viewport.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <QFocusEvent>
#include <QKeyEvent>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QWheelEvent>

#include "hexforge/gui/edge_chain.hpp"
#include "hexforge/gui/selection_geometry.hpp"
#include "hexforge/kernel/document_state.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

Viewport::Viewport(Session& session, QWidget* parent) : QOpenGLWidget(parent), session_(session) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
  camera_.setStandardView("iso");
  connect(&session_, &Session::documentReplaced, this, &Viewport::onDocumentReplaced);
  connect(&targetDisplay_, &TargetDisplay::changed, this, qOverload<>(&QWidget::update));
  connect(&session_, &Session::meshChanged, this, [this] {
    pairingOverlays_.reset();  // a moved vertex, a pairing made or ended, an undo
    repick();  // the faces under the cursor changed
    update();
  });
  connect(&session_, &Session::selectionChanged, this, qOverload<>(&QWidget::update));
  connect(&session_, &Session::hoverChanged, this, qOverload<>(&QWidget::update));
  // A clip moved while the worker owned the mesh is applied once it is done.
  connect(&session_, &Session::busyChanged, this, [this](bool busy) {
    if (!busy && clipPending_) setClip(clipAxis_, clipFraction_);
    if (!busy) repick();
  });
  fitAll();
}

Viewport::~Viewport() {
  if (tool_) {
    // Quietly: the window is going, nobody listens to the status any more.
    disconnect(tool_.get(), nullptr, this, nullptr);
    tool_->cancel();
    tool_.reset();
  }
  makeCurrent();
  renderer_.release();
  targets_.release();
  features_.release();
  doneCurrent();
}

void Viewport::onDocumentReplaced() {
  cancelTool();  // its selection named the old document's elements
  targetDisplay_.reset();  // its target ids name the old document's targets
  pairingOverlays_.reset();
  hanging_.clear();
  if (clipAxis_ >= 0) setClip(clipAxis_, clipFraction_);
  fitAll();
  update();
}

void Viewport::repick() {
  // A modal tool takes every event and shows no hover: picking each preview would only
  // recommit the BVH (milliseconds per frame on a big drag) for nothing.
  if (tool_) return;
  if (cursor_ && !session_.busy()) {
    hoverAt(*cursor_);
  } else {
    session_.setHover(std::nullopt);
    emit hintChanged(QString());
  }
}

void Viewport::setOrthographic(bool on) {
  camera_.setOrthographic(on);
  repick();
  update();
}

void Viewport::setStandardView(const char* name) {
  camera_.setStandardView(name);
  fitAll();
}

void Viewport::fitAll() {
  if (session_.busy()) return;  // the worker owns the mesh; the scene catches up after it
  Vec3 lo, hi;
  session_.scene().bounds(lo, hi);
  targetBounds_.grow(session_.document().state().targets(), lo, hi);
  camera_.setViewport(std::max(width(), 1), std::max(height(), 1));
  camera_.fit(lo, hi);
  navigated_ = false;
  repick();
  update();
}

void Viewport::setColorBySj(bool on) {
  style_.colorBySj = on;
  update();
}

void Viewport::setShowGroups(bool on) {
  style_.groups = on;
  update();
}

void Viewport::setHangingVertices(std::vector<VertexId> vertices) {
  hanging_ = std::move(vertices);
  update();
}

const std::vector<std::pair<QString, QString>>& Viewport::gestures() {
  static const std::vector<std::pair<QString, QString>> list = {
      {tr("Left drag"), tr("orbit")},
      {tr("Right / middle drag"), tr("pan")},
      {tr("Wheel"), tr("zoom to the cursor")},
      {tr("Click / Ctrl+click / Shift+click"),
       tr("select / add or remove what the active operator works on (or what Select → Pick chose)")},
      {tr("Alt+click (Ctrl+Alt: add)"), tr("select the face loop across the hovered edge, and its vertices")},
      {tr("Double-click (Ctrl: add)"),
       tr("select the hovered edge and the chain of sharp edges (> 30°) it continues into, to its corners")},
      {tr("Shift+drag"), tr("select vertices in a rectangle (Ctrl: add, Alt: subtract)")},
      {tr("Drag the clip handle"), tr("move the clipping plane (the disc at the plane's top corner)")},
      {tr("Alt+drag up/down"), tr("move the clipping plane (where the window manager leaves Alt+drag alone)")},
      {tr("G / R / S, then X Y Z"), tr("grab / rotate / scale; lock an axis (again: local axis; again: free)")},
      {tr("… digits . - Backspace"), tr("type the exact distance, degrees or factor")},
      {tr("… Enter / left click"), tr("confirm (one event)")},
      {tr("… Esc / right click"), tr("cancel (the mesh as it was)")},
  };
  return list;
}

double Viewport::clipOffset() const {
  if (clipAxis_ < 0) return 0;
  return clipLo_[clipAxis_] + clipFraction_ * (clipHi_[clipAxis_] - clipLo_[clipAxis_]);
}

void Viewport::setClip(int axis, double fraction) {
  clipAxis_ = axis;
  clipFraction_ = fraction;
  clipPending_ = session_.busy();
  if (clipPending_) return;  // the worker owns the mesh: applied when it ends
  spatial::Clip clip;
  if (axis >= 0) {
    session_.scene().bounds(clipLo_, clipHi_);
    clip.axis = axis;
    clip.offset = clipOffset();
  }
  session_.scene().setClip(clip);
  pairingOverlays_.reset();  // the edges drawn are those of the shown faces
  repick();
  update();
}

void Viewport::initializeGL() {
  renderer_.initialize();
  targets_.initialize();
  features_.initialize();
}

void Viewport::resizeGL(int w, int h) {
  camera_.setViewport(w, h);
  // Until the user orbits, pans or zooms, the view stays fitted: the first fit is made
  // before the widget has its real size (the start showed the cube too large), and a
  // narrower window would cut a fitted mesh.
  if (!navigated_) fitAll();
  repick();
}

std::vector<Overlay> Viewport::overlays() const {
  std::vector<Overlay> out;
  if (session_.busy()) return out;  // the worker owns the mesh; the GPU buffers still draw
  const Mesh& mesh = session_.document().mesh();
  auto push = [](std::vector<float>& v, const Vec3& p) {
    v.push_back(float(p.x()));
    v.push_back(float(p.y()));
    v.push_back(float(p.z()));
  };
  const Selection& sel = session_.selection();
  Overlay selected{.color = QColor(255, 140, 25), .pointSize = 9};
  for (VertexId v : sel.vertices)
    if (mesh.isVertexLive(v)) push(selected.points, mesh.position(v));
  for (const auto& [a, b] : sel.edges)
    if (mesh.isVertexLive(a) && mesh.isVertexLive(b)) push(selected.segments, mesh.position(a)), push(selected.segments, mesh.position(b));
  out.push_back(std::move(selected));
  Overlay hanging{.color = QColor(200, 30, 200), .pointSize = 6};
  for (VertexId v : hanging_)
    if (mesh.isVertexLive(v)) push(hanging.points, mesh.position(v));
  out.push_back(std::move(hanging));
  for (const Overlay& o : pairingOverlays()) out.push_back(o);
  if (const auto& h = session_.hover(); h && !session_.busy()) {
    // Face (tinted in the shader), closest edge and closest vertex, always all three
    // (paper §4); the one the active operator would take is drawn larger.
    const PickKind kind = session_.selectionModel().pickKind();
    const bool vertexMatters = kind == PickKind::Vertex;
    Overlay hover{.color = QColor(255, 220, 0), .pointSize = vertexMatters ? 11.0f : 7.0f, .throughSurface = true};
    push(hover.segments, mesh.position(h->edge.first));
    push(hover.segments, mesh.position(h->edge.second));
    push(hover.points, mesh.position(h->vertex));
    out.push_back(std::move(hover));
  }
  if (tool_) tool_->addOverlays(out);
  return out;
}

void Viewport::paintGL() {
  const auto t0 = lastFrameStart_ = std::chrono::steady_clock::now();
  camera_.setViewport(width(), height());
  // The widget renders at device pixels; the camera works in logical ones.
  Camera deviceCamera = camera_;
  const qreal dpr = devicePixelRatio();
  deviceCamera.setViewport(int(width() * dpr), int(height() * dpr));
  renderer_.sync(session_.scene().geometry());
  // While the worker owns the document its state may not be read: the buffers already
  // uploaded still draw. Otherwise O(targets) unless a target changed.
  if (!session_.busy()) {
    targets_.sync(session_.document().state());
    features_.sync(session_.document().state(), featureCurves_);
    curveColours_ = featureColours();  // O(targets): the curves are cached, this only numbers them
  }
  auto curveColour = [this](std::uint32_t target, std::size_t curve) {
    if (!targetDisplay_.look(target).shown) return QColor();
    const auto rgb = featurePaletteColour(curveColours_.curve(target, curve));
    return QColor(rgb[0], rgb[1], rgb[2]);
  };
  const auto& hover = session_.hover();
  renderer_.render(deviceCamera, style_, hover && !session_.busy() && !tool_ ? int(hover->slot) : -1, overlays(), [&] {
    targets_.render(deviceCamera, [this](std::uint32_t id) { return targetDisplay_.look(id); });
    // After the veils, so a curve reads in its own colour where a target lies in front.
    features_.render(deviceCamera, curveColour);
  });
  const bool pivot = tool_ || (!session_.busy() && !session_.selection().vertices.empty());
  if (style_.colorBySj || rubberBand_ || clipAxis_ >= 0 || pivot) {
    QPainter painter(this);
    if (tool_) tool_->paint(painter);
    else if (pivot) drawSelectionPivot(painter);
    if (clipAxis_ >= 0) drawClipPlane(painter);
    if (style_.colorBySj) drawLegend(painter);
    if (rubberBand_) {
      painter.setPen(QPen(QColor(30, 120, 255), 1, Qt::DashLine));
      painter.setBrush(QColor(30, 120, 255, 40));
      painter.drawRect(*rubberBand_);
    }
  }
  if (finishFrames_) context()->functions()->glFinish();
  lastFrameMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++framesPainted_;
}

void Viewport::drawSelectionPivot(QPainter& painter) {
  // Where grab, rotate and scale would turn about: the centroid of the selected vertices'
  // (and of the selected edges', faces' and hexes') positions.
  const Mesh& mesh = session_.document().mesh();
  const auto vertices = selectionVertices(mesh, session_.selection());
  if (vertices.empty()) return;
  Camera c = camera_;
  c.setViewport(width(), height());
  const Vec3 p = c.project(centroidOf(mesh, vertices));
  if (p.z() >= -1 && p.z() <= 1) drawPivotMarker(painter, QPointF(p.x(), p.y()));
}

void Viewport::drawLegend(QPainter& p) {
  const QRect bar(width() - 40, 20, 16, std::min(200, height() - 60));
  QLinearGradient g(bar.bottomLeft(), bar.topLeft());
  g.setColorAt(0.0, QColor::fromRgbF(0.85, 0.12, 0.10));
  g.setColorAt(0.5, QColor::fromRgbF(0.96, 0.82, 0.22));
  g.setColorAt(1.0, QColor::fromRgbF(0.22, 0.68, 0.32));
  p.fillRect(bar, g);
  p.setPen(palette().color(QPalette::WindowText));
  p.drawRect(bar);
  p.drawText(bar.left() - 28, bar.top() + 10, "1.0");
  p.drawText(bar.left() - 28, bar.bottom(), "0.0");
  p.drawText(bar.left() - 10, bar.bottom() + 16, "SJ");
}

std::vector<QPointF> Viewport::clipOutline() const {
  std::vector<QPointF> out;
  if (clipAxis_ < 0) return out;
  Camera c = camera_;
  c.setViewport(width(), height());
  const int u = (clipAxis_ + 1) % 3, v = (clipAxis_ + 2) % 3;
  for (int corner = 0; corner < 4; ++corner) {
    Vec3 p;
    p[clipAxis_] = clipOffset();
    p[u] = (corner == 1 || corner == 2) ? clipHi_[u] : clipLo_[u];
    p[v] = corner >= 2 ? clipHi_[v] : clipLo_[v];
    const Vec3 s = c.project(p);
    out.emplace_back(s.x(), s.y());
  }
  return out;
}

QPointF Viewport::clipSweep() const {
  if (clipAxis_ < 0) return {};
  Camera c = camera_;
  c.setViewport(width(), height());
  Vec3 centre = (clipLo_ + clipHi_) / 2, lo = centre, hi = centre;
  lo[clipAxis_] = clipLo_[clipAxis_];
  hi[clipAxis_] = clipHi_[clipAxis_];
  const Vec3 a = c.project(lo), b = c.project(hi);
  return {b.x() - a.x(), b.y() - a.y()};
}

std::optional<QPointF> Viewport::clipHandlePosition() const {
  // Beyond the outline's top-most corner, away from its centre: on the plane's edge but
  // off the mesh, so it never covers the cut the user wants to click on.
  const auto outline = clipOutline();
  if (outline.empty()) return std::nullopt;
  QPointF centre;
  for (const QPointF& p : outline) centre += p / 4;
  const QPointF top = *std::min_element(outline.begin(), outline.end(),
                                        [](const QPointF& a, const QPointF& b) { return a.y() < b.y(); });
  QPointF out = top - centre;
  const double length = std::hypot(out.x(), out.y());
  out = length > 1 ? out / length : QPointF(0, -1);
  return top + out * (kClipHandleRadius + 8);
}

void Viewport::drawClipPlane(QPainter& p) {
  // The plane as the outline of the bounds' cross-section, and a disc beyond its top
  // corner to drag it by, with a tick along the direction the plane moves.
  const auto outline = clipOutline();
  if (outline.empty()) return;
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(230, 120, 20, 200), 1.5, Qt::DashLine));
  p.setBrush(QColor(230, 120, 20, 28));
  p.drawPolygon(outline.data(), int(outline.size()));
  const QPointF handle = *clipHandlePosition();
  const QPointF sweep = clipSweep();
  const double length = std::hypot(sweep.x(), sweep.y());
  p.setPen(QPen(QColor(230, 120, 20), 2));
  if (length > 1) p.drawLine(handle, handle + sweep * (24 / length));
  p.setBrush(QColor(255, 170, 60));
  p.drawEllipse(handle, kClipHandleRadius, kClipHandleRadius);
}

void Viewport::dragClipTo(double fraction) {
  setClip(clipAxis_, std::clamp(fraction, 0.0, 1.0));
  emit clipMoved(clipFraction_);
}

std::optional<spatial::SurfaceHit> Viewport::pickAt(QPointF pixel) const {
  if (session_.busy()) return std::nullopt;
  Camera c = camera_;
  c.setViewport(width(), height());
  const Ray r = c.ray(pixel.x(), pixel.y());
  return session_.scene().bvh().intersect(r.origin, r.direction);
}

void Viewport::hoverAt(QPointF pixel) {
  const auto hit = pickAt(pixel);
  session_.setHover(hit);
  if (hit) {
    const auto& f = hit->face;
    emit hintChanged(QString("hex %1, face %2 · edge %3-%4 · vertex %5")
                         .arg(f.hex).arg(f.face).arg(hit->edge.first).arg(hit->edge.second).arg(hit->vertex));
  } else {
    emit hintChanged(QString());
  }
}

void Viewport::clickAt(QPointF pixel, bool toggle) {
  const auto hit = pickAt(pixel);
  if (!hit) {
    if (!toggle) session_.clearSelection();
    return;
  }
  const PickKind kind = session_.selectionModel().pickKind();
  if (toggle) session_.toggle(*hit, kind);
  else session_.select(*hit, kind);
}

void Viewport::faceLoopAt(QPointF pixel, bool add) {
  const auto hit = pickAt(pixel);
  if (!hit) return;
  session_.selectionModel().selectFaceLoop(session_.document().mesh(), *hit, add, [this](FaceRef f) {
    return session_.scene().surface().slotOf(f) != kNone;  // the shown quads: a clip's cut too
  });
}

void Viewport::faceLoopUnderCursor(bool add) {
  if (cursor_) faceLoopAt(*cursor_, add);
}

void Viewport::edgeChainAt(QPointF pixel, bool add) {
  const auto hit = pickAt(pixel);
  if (!hit) return;
  const EdgeChain chain =
      sharpEdgeChain(session_.document().mesh(), hit->face, hit->edge.first, hit->edge.second, kDrawnFeatureAngle,
                     [this](FaceRef f) { return session_.scene().surface().slotOf(f) != kNone; });
  if (chain.edges.empty()) return;
  Selection s = add ? session_.selection() : Selection{};
  for (const auto& e : chain.edges)
    if (std::find(s.edges.begin(), s.edges.end(), e) == s.edges.end()) s.edges.push_back(e);
  session_.setSelection(std::move(s));
}

void Viewport::edgeChainUnderCursor(bool add) {
  if (cursor_) edgeChainAt(*cursor_, add);
}

FeatureColours Viewport::featureColours() {
  if (session_.busy()) return {};
  return FeatureColours(session_.document().state().targets(), featureCurves_);
}

const std::vector<Overlay>& Viewport::pairingOverlays() const {
  if (pairingOverlays_) return *pairingOverlays_;
  pairingOverlays_.emplace();
  const DocumentState& state = session_.document().state();
  const auto& pairs = state.featurePairs();
  if (pairs.empty()) return *pairingOverlays_;
  const Mesh& mesh = session_.document().mesh();
  const FeatureColours colours(state.targets(), featureCurves_);
  auto push = [](std::vector<float>& v, const Vec3& p) {
    v.push_back(float(p.x()));
    v.push_back(float(p.y()));
    v.push_back(float(p.z()));
  };
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto rgb = featurePaletteColour(colours.pairing(state.targets(), pairs, i));
    Overlay o{.color = QColor(rgb[0], rgb[1], rgb[2]), .pointSize = 8};
    const std::vector<VertexId> vertices = state.members(pairs[i].vertexSet());
    for (VertexId v : vertices)
      if (mesh.isVertexLive(v)) push(o.points, mesh.position(v));
    for (const auto& [a, b] : edgesAmong(mesh, vertices, [this](FaceRef f) {
           return session_.scene().surface().slotOf(f) != kNone;
         }))
      push(o.segments, mesh.position(a)), push(o.segments, mesh.position(b));
    pairingOverlays_->push_back(std::move(o));
  }
  return *pairingOverlays_;
}

bool Viewport::startTool(std::unique_ptr<ToolMode> tool, QString* why) {
  cancelTool();
  if (!tool->begin()) {
    if (why) *why = tool->status();
    return false;
  }
  tool_ = std::move(tool);
  connect(tool_.get(), &ToolMode::statusChanged, this, &Viewport::toolStatusChanged);
  connect(tool_.get(), &ToolMode::finished, this, &Viewport::endTool, Qt::QueuedConnection);
  rubberBand_.reset();
  pressButton_ = Qt::NoButton;
  setFocus(Qt::OtherFocusReason);  // its keys come here
  emit toolStatusChanged(tool_->status());
  update();
  return true;
}

void Viewport::cancelTool() {
  if (!tool_) return;
  tool_->cancel();
  endTool();
}

void Viewport::endTool() {
  // Queued after finished(): the tool may still be on the stack when it says so.
  if (!tool_ || tool_->active()) return;
  disconnect(tool_.get(), nullptr, this, nullptr);
  tool_.release()->deleteLater();
  emit toolStatusChanged(QString());
  repick();
  update();
}

void Viewport::keyPressEvent(QKeyEvent* e) {
  if (tool_ && tool_->active() && tool_->key(*e)) {
    update();
    return;
  }
  QOpenGLWidget::keyPressEvent(e);
}

bool Viewport::event(QEvent* e) {
  // While a tool runs its keys are its own: X, Esc, digits, Enter must not trigger the
  // window's shortcuts (Esc clears the selection, digits and letters run operators).
  if (e->type() == QEvent::ShortcutOverride && tool_ && tool_->active() &&
      tool_->wantsKey(static_cast<const QKeyEvent&>(*e))) {
    e->accept();
    return true;
  }
  return QOpenGLWidget::event(e);
}

void Viewport::focusOutEvent(QFocusEvent* e) {
  // Another widget or window took the keyboard: its Esc would never reach the tool.
  // A popup (a tooltip, a menu opened by the window manager) does not end it.
  if (tool_ && e->reason() != Qt::PopupFocusReason) cancelTool();
  QOpenGLWidget::focusOutEvent(e);
}

std::vector<VertexId> Viewport::verticesInRectangle(const QRect& rect, bool through) const {
  std::vector<VertexId> out;
  if (session_.busy()) return out;
  const Mesh& mesh = session_.document().mesh();
  Camera c = camera_;
  c.setViewport(width(), height());
  const QRectF area = QRectF(rect.normalized());
  auto inside = [&](VertexId v) {
    const Vec3 p = c.project(mesh.position(v));
    return p.z() >= -1 && p.z() <= 1 && area.contains(QPointF(p.x(), p.y()));
  };
  if (through) {
    for (VertexId v = 0; v < mesh.vertexCount(); ++v)
      if (mesh.isVertexLive(v) && inside(v)) out.push_back(v);
    return out;
  }
  // Visible: a corner of a shown quad with nothing between it and the eye.
  const auto& surface = session_.scene().surface();
  std::vector<std::uint8_t> seen(mesh.vertexCount(), 0);
  const double far = 4 * (c.eye() - c.target()).norm();
  for (std::uint32_t s = 0; s < surface.slotCount(); ++s) {
    const FaceRef f = surface.face(s);
    if (!f.valid()) continue;
    for (VertexId v : mesh.faceVertices(f)) {
      if (seen[v]) continue;
      seen[v] = 1;
      if (!inside(v)) continue;
      const Vec3& p = mesh.position(v);
      const Vec3 toward = c.orthographic() ? Vec3(p - far * c.viewDirection()) : c.eye();
      if (!session_.scene().bvh().occluded(p, toward)) out.push_back(v);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void Viewport::rectangleSelect(const QRect& rect, RectangleMode mode) {
  const auto found = verticesInRectangle(rect, through_);
  Selection s = mode == RectangleMode::Replace ? Selection{} : session_.selection();
  for (VertexId v : found) {
    auto it = std::find(s.vertices.begin(), s.vertices.end(), v);
    if (mode == RectangleMode::Subtract) {
      if (it != s.vertices.end()) s.vertices.erase(it);
    } else if (it == s.vertices.end()) {
      s.vertices.push_back(v);
    }
  }
  session_.setSelection(std::move(s));
}

namespace {
bool nearHandle(const std::optional<QPointF>& handle, QPointF pos) {
  return handle && std::hypot(handle->x() - pos.x(), handle->y() - pos.y()) <= Viewport::kClipHandleRadius + 4;
}
}  // namespace

void Viewport::mousePressEvent(QMouseEvent* e) {
  cursor_ = e->position();
  if (tool_ && tool_->active() && tool_->mousePress(*e)) return;
  pressPos_ = lastPos_ = e->position().toPoint();
  pressButton_ = e->button();
  pressModifiers_ = e->modifiers();
  dragged_ = false;
  clipDrag_ = e->button() == Qt::LeftButton && e->modifiers() == Qt::NoModifier && !session_.busy() &&
              nearHandle(clipHandlePosition(), e->position());
  if (clipDrag_) {
    clipPressFraction_ = clipFraction_;
    clipPressSweep_ = clipSweep();
  }
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  cursor_ = e->position();
  if (tool_ && tool_->active() && tool_->mouseMove(*e)) {
    update();
    return;
  }
  if (e->buttons() == Qt::NoButton) {
    hoverAt(e->position());
    if (nearHandle(clipHandlePosition(), e->position())) setCursor(Qt::SizeAllCursor);
    else unsetCursor();
    return;
  }
  if ((pos - pressPos_).manhattanLength() > 3) dragged_ = true;
  const QPoint d = pos - lastPos_;
  lastPos_ = pos;
  if (!dragged_) return;
  if (clipDrag_) {
    // The plane follows the mouse along the axis as drawn on screen: the displacement
    // since the press, projected on the sweep vector. Seen along the axis (no sweep on
    // screen) it behaves like Alt+drag: up moves the plane forward.
    const QPointF moved = e->position() - QPointF(pressPos_);
    const QPointF sweep = clipPressSweep_;
    const double length2 = sweep.x() * sweep.x() + sweep.y() * sweep.y();
    dragClipTo(length2 > 400 ? clipPressFraction_ + (moved.x() * sweep.x() + moved.y() * sweep.y()) / length2
                             : clipPressFraction_ - moved.y() / std::max(height(), 1));
  } else if (pressButton_ == Qt::LeftButton && (pressModifiers_ & Qt::ShiftModifier)) {
    rubberBand_ = QRect(pressPos_, pos).normalized();
  } else if (pressButton_ == Qt::LeftButton && (pressModifiers_ & Qt::AltModifier) && clipAxis_ >= 0) {
    // Dragging the plane: the full height of the view sweeps it through the mesh.
    dragClipTo(clipFraction_ - double(d.y()) / std::max(height(), 1));
  } else if (pressButton_ == Qt::LeftButton) {
    camera_.orbit(d.x(), d.y());
    navigated_ = true;
  } else {
    camera_.pan(d.x(), d.y());
    navigated_ = true;
  }
  update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* e) {
  if (tool_ && tool_->active() && tool_->mouseRelease(*e)) return;
  if (e->button() != pressButton_) return;
  if (rubberBand_) {
    const RectangleMode mode = (pressModifiers_ & Qt::ControlModifier) ? RectangleMode::Add
                               : (pressModifiers_ & Qt::AltModifier) ? RectangleMode::Subtract
                                                                     : RectangleMode::Replace;
    rectangleSelect(*rubberBand_, mode);
    rubberBand_.reset();
  } else if (chainClick_) {
    // The second release of a double-click: the chain is selected already.
  } else if (!dragged_ && pressButton_ == Qt::LeftButton && !clipDrag_ && (pressModifiers_ & Qt::AltModifier)) {
    faceLoopAt(e->position(), pressModifiers_ & (Qt::ControlModifier | Qt::ShiftModifier));
  } else if (!dragged_ && pressButton_ == Qt::LeftButton && !clipDrag_) {
    clickAt(e->position(), pressModifiers_ & (Qt::ControlModifier | Qt::ShiftModifier));
  }
  pressButton_ = Qt::NoButton;
  clipDrag_ = false;
  chainClick_ = false;
  cursor_ = e->position();
  if (dragged_) repick();  // the camera or the plane moved under a still cursor
  update();
}

void Viewport::mouseDoubleClickEvent(QMouseEvent* e) {
  // A double-click's first click selected the edge; the second extends it along the
  // crease. No window manager takes a double-click, unlike Alt+click.
  mousePressEvent(e);
  if (tool_ || e->button() != Qt::LeftButton || clipDrag_) return;
  edgeChainAt(e->position(), e->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier));
  chainClick_ = true;
}

void Viewport::wheelEvent(QWheelEvent* e) {
  if (tool_ && tool_->active() && tool_->wheel(*e)) return;
  const double steps = e->angleDelta().y() / 120.0;
  camera_.setViewport(width(), height());
  camera_.zoomAt(e->position().x(), e->position().y(), std::pow(0.85, steps));
  navigated_ = true;
  cursor_ = e->position();
  repick();
  update();
}

void Viewport::leaveEvent(QEvent*) {
  // Nothing is under the cursor any more: neither the highlight nor its hint stays.
  cursor_.reset();
  session_.setHover(std::nullopt);
  emit hintChanged(QString());
}

}  // namespace hexforge::gui
