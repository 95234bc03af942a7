#include "hexforge/gui/history_panel.hpp"

#include <algorithm>
#include <stdexcept>

#include <QContextMenuEvent>
#include <QDateTime>
#include <QFileDialog>
#include <QHelpEvent>
#include <QInputDialog>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QToolTip>

#include "hexforge/gui/mesh_file_filters.hpp"
#include "hexforge/gui/session.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

namespace {

constexpr int kLaneWidth = 14;
constexpr int kMargin = 8;
constexpr int kMinLabelWidth = 120;  // below this a label is elided no further: the panel scrolls

// Green applied / red cancelled as in the paper, in two lightnesses so both read on a
// light and on a dark base.
struct Palette {
  QColor applied, undone, other, text, dimText, headRow;
};
Palette paletteFor(const QPalette& p) {
  const bool dark = p.color(QPalette::Base).lightness() < 128;
  Palette c;
  c.applied = dark ? QColor(92, 214, 110) : QColor(34, 150, 60);
  c.undone = dark ? QColor(255, 110, 96) : QColor(205, 48, 40);
  c.other = dark ? QColor(130, 136, 146) : QColor(150, 154, 162);
  c.text = p.color(QPalette::Text);
  c.dimText = dark ? QColor(150, 154, 162) : QColor(120, 124, 132);
  c.headRow = p.color(QPalette::Highlight);
  c.headRow.setAlpha(60);
  return c;
}

QColor colorOf(const Palette& c, NodeStatus s) {
  switch (s) {
    case NodeStatus::Applied: return c.applied;
    case NodeStatus::Undone: return c.undone;
    case NodeStatus::OtherBranch: break;
  }
  return c.other;
}

}  // namespace

HistoryPanel::HistoryPanel(Session& session, QWidget* parent) : QAbstractScrollArea(parent), session_(session) {
  setObjectName("history");
  viewport()->setMouseTracking(true);
  verticalScrollBar()->setSingleStep(rowHeight());
  connect(verticalScrollBar(), &QScrollBar::valueChanged, this, [this] {
    if (!scrolling_) followHead_ = false;
  });
  connect(&session_, &Session::meshChanged, this, &HistoryPanel::refresh);
  connect(&session_, &Session::documentReplaced, this, &HistoryPanel::reload);
  connect(&session_, &Session::busyChanged, this, [this](bool busy) {
    if (!busy) refresh();
  });
  reload();
}

int HistoryPanel::rowHeight() const { return fontMetrics().height() + 6; }
int HistoryPanel::laneX(int lane) const { return kMargin + lane * kLaneWidth + kLaneWidth / 2 - horizontalScrollBar()->value(); }
int HistoryPanel::textX() const { return kMargin + std::max(1, layout_.laneCount()) * kLaneWidth + 6 - horizontalScrollBar()->value(); }

void HistoryPanel::reload() {
  layout_.reset();
  document_ = &session_.document();
  names_.clear();
  followHead_ = true;
  for (const auto& [e, name] : session_.bookmarks()) names_[e] = QString::fromStdString(name);
  refresh();
}

void HistoryPanel::refresh() {
  // While a worker owns the document nothing may read it; the layout keeps what it had.
  if (session_.busy()) return;
  // Whatever order the window's and the panel's slots run in, another document is
  // never appended onto this one's layout.
  if (&session_.document() != document_) return reload();
  const EventId oldHead = layout_.head();
  if (!layout_.sync(session_.document().history())) return;
  updateScrollBars();
  if (layout_.head() != oldHead && layout_.head() != kNone) {
    followHead_ = true;
    scrollToRow(layout_.displayRow(layout_.head()));
  }
  viewport()->update();
}

void HistoryPanel::rememberQuality(EventId e, std::size_t hanging, double minSj) { layout_.rememberQuality(e, hanging, minSj); }

void HistoryPanel::updateScrollBars() {
  scrolling_ = true;  // a range that shrinks moves the value: not the user's doing
  const int h = rowHeight();
  verticalScrollBar()->setPageStep(viewport()->height());
  verticalScrollBar()->setRange(0, std::max(0, int(layout_.visibleRowCount()) * h - viewport()->height()));
  // Lanes plus a label's minimum room: labels are elided to the width there is, so only
  // a wide tree of lanes scrolls sideways.
  const int width = kMargin + layout_.laneCount() * kLaneWidth + kMinLabelWidth;
  horizontalScrollBar()->setPageStep(viewport()->width());
  horizontalScrollBar()->setRange(0, std::max(0, width - viewport()->width()));
  scrolling_ = false;
}

void HistoryPanel::scrollToRow(std::size_t row) {
  scrolling_ = true;
  const int h = rowHeight(), top = int(row) * h, v = verticalScrollBar()->value();
  if (top < v) verticalScrollBar()->setValue(top);
  else if (top + h > v + viewport()->height()) verticalScrollBar()->setValue(top + h - viewport()->height());
  scrolling_ = false;
}

bool HistoryPanel::isRowInView(EventId e) const {
  if (e >= layout_.size() || !layout_.isVisible(e)) return false;
  const int top = int(layout_.displayRow(e)) * rowHeight() - verticalScrollBar()->value();
  return top >= 0 && top + rowHeight() <= viewport()->height();
}

void HistoryPanel::resizeEvent(QResizeEvent* event) {
  QAbstractScrollArea::resizeEvent(event);
  updateScrollBars();
  // A project opened before the dock reached its final size, or a window made smaller:
  // head stays in view unless the user has scrolled elsewhere.
  if (followHead_ && layout_.head() != kNone && layout_.head() < layout_.size())
    scrollToRow(layout_.displayRow(layout_.head()));
}

QString HistoryPanel::rowText(EventId e) const {
  const HistoryNode& n = layout_.node(e);
  QString text;
  if (auto it = names_.find(e); it != names_.end()) text += "★ " + it->second + " — ";
  text += QString("#%1 %2").arg(e).arg(QString::fromStdString(n.label));
  return text;
}

HistoryPanel::RowParts HistoryPanel::rowParts(EventId e, int rowTop) const {
  // Right to left in priority: the badge (clickable) always fits, then the label gets the
  // room it needs and the meta what is left; whatever does not fit is elided.
  const HistoryNode& n = layout_.node(e);
  QFont labelFont = font();
  labelFont.setBold(n.status == NodeStatus::Applied);
  const QFontMetrics fm = fontMetrics(), lm(labelFont);
  RowParts parts;
  parts.labelX = textX();
  const int right = viewport()->width() - 4;
  int badgeW = 0;
  QString badge;
  if (n.hiddenCount > 0) {
    badge = QString("+%1").arg(n.hiddenCount);
    badgeW = fm.horizontalAdvance(badge) + 10;
  }
  const int room = std::max(kMinLabelWidth, right - parts.labelX - (badgeW ? badgeW + 8 : 0));
  // A child reached by a broken line says first where it comes from ("↳#3"), so that
  // even an elided label keeps it.
  const QString label = (n.jumpLane >= 0 ? QString("↳#%1 ").arg(n.parent) : QString()) + rowText(e);
  const QString meta = QString("  %1 · %2").arg(QString::fromStdString(n.operatorId),
                                                 QDateTime::fromMSecsSinceEpoch(n.timeMs).toString("HH:mm:ss"));
  parts.label = lm.elidedText(label, Qt::ElideRight, room);
  const int labelW = lm.horizontalAdvance(parts.label);
  parts.metaX = parts.labelX + labelW;
  const int metaRoom = room - labelW;
  parts.meta = metaRoom > fm.horizontalAdvance("  …") ? fm.elidedText(meta, Qt::ElideRight, metaRoom) : QString();
  if (badgeW) {
    const int x = parts.metaX + fm.horizontalAdvance(parts.meta) + 8;
    parts.badge = QRect(x, rowTop + 2, badgeW, rowHeight() - 4);
  }
  return parts;
}

std::pair<QString, QString> HistoryPanel::shownTexts(EventId e) const {
  const RowParts parts = rowParts(e, 0);
  return {parts.label, parts.meta};
}

QRect HistoryPanel::badgeRect(EventId e, int rowTop) const { return rowParts(e, rowTop).badge; }

void HistoryPanel::paintEvent(QPaintEvent*) {
  QPainter p(viewport());
  p.setRenderHint(QPainter::Antialiasing);
  const Palette c = paletteFor(palette());
  p.fillRect(viewport()->rect(), palette().color(QPalette::Base));
  if (layout_.size() == 0) return;
  const int h = rowHeight(), scroll = verticalScrollBar()->value();
  const std::size_t first = std::size_t(scroll / h);
  const std::size_t last = std::min(layout_.visibleRowCount(), std::size_t((scroll + viewport()->height()) / h + 1));
  if (first >= last) return;
  auto centreY = [&](EventId e) { return int(layout_.displayRow(e)) * h - scroll + h / 2; };

  // Edges first: only the lane segments that overlap the rows in view.
  const EventId firstEvent = layout_.eventAtDisplayRow(first);
  const EventId lastEvent = last >= layout_.visibleRowCount() ? EventId(layout_.size() - 1) : layout_.eventAtDisplayRow(last);
  for (int lane = 0; lane < layout_.laneCount(); ++lane) {
    const auto [b, e] = layout_.segmentsCrossing(lane, firstEvent, lastEvent);
    const auto& segs = layout_.segments(lane);
    for (std::size_t i = b; i < e; ++i) {
      const HistoryNode& child = layout_.node(segs[i].child);
      const HistoryNode& parent = layout_.node(child.parent);
      const int x0 = laneX(parent.lane), x1 = laneX(lane), y0 = centreY(parent.id), y1 = centreY(child.id);
      QPen pen(colorOf(c, child.status), child.status == NodeStatus::Applied ? 2.5 : 1.5);
      if (child.status == NodeStatus::OtherBranch) pen.setStyle(Qt::DashLine);
      p.setPen(pen);
      p.setBrush(Qt::NoBrush);
      // A broken line's two arrows end in arrowheads: under the parent pointing down, into the
      // child from above (its row says where it comes from).
      auto arrowhead = [&](QPointF tip) {
        QPen solid = pen;
        solid.setStyle(Qt::SolidLine);
        p.setPen(solid);
        p.drawLine(tip, tip + QPointF(-3.5, -4.5));
        p.drawLine(tip, tip + QPointF(3.5, -4.5));
        p.setPen(pen);
      };
      if (segs[i].kind == SegmentKind::JumpOut) {
        const QPointF end(x1, y0 + h * 0.55);
        QPainterPath path(QPointF(x0, y0));
        if (x0 != x1) path.quadTo(QPointF(x1, y0), end);
        else path.lineTo(end);
        p.drawPath(path);
        arrowhead(end);
        continue;
      }
      if (segs[i].kind == SegmentKind::JumpIn) {
        const QPointF tip(x1, y1 - 7);
        p.drawLine(QPointF(x1, y1 - h * 0.6), tip);
        arrowhead(tip);
        continue;
      }
      QPainterPath path(QPointF(x0, y0));
      if (x0 != x1) path.quadTo(QPointF(x1, y0), QPointF(x1, std::min(y1, y0 + h / 2 + 2)));
      path.lineTo(QPointF(x1, y1));
      p.drawPath(path);
    }
  }

  const QFontMetrics fm = fontMetrics();
  QFont bold = font();
  bold.setBold(true);
  for (std::size_t row = first; row < last; ++row) {
    const EventId e = layout_.eventAtDisplayRow(row);
    if (e == kNone) break;
    const HistoryNode& n = layout_.node(e);
    const int top = int(row) * h - scroll, y = top + h / 2;
    if (e == layout_.head()) p.fillRect(QRect(0, top, viewport()->width(), h), c.headRow);
    const QColor col = colorOf(c, n.status);
    p.setPen(QPen(e == layout_.head() ? c.text : col.darker(130), e == layout_.head() ? 2 : 1));
    p.setBrush(n.status == NodeStatus::OtherBranch ? palette().color(QPalette::Base) : col);
    const int r = e == layout_.head() ? 6 : 4;
    p.drawEllipse(QPoint(laneX(n.lane), y), r, r);

    const RowParts parts = rowParts(e, top);
    const int baseline = top + (h + fm.ascent() - fm.descent()) / 2;
    p.setFont(n.status == NodeStatus::Applied ? bold : font());
    p.setPen(n.status == NodeStatus::OtherBranch ? c.dimText : (n.status == NodeStatus::Undone ? col : c.text));
    p.drawText(QPoint(parts.labelX, baseline), parts.label);
    p.setFont(font());
    p.setPen(c.dimText);
    p.drawText(QPoint(parts.metaX, baseline), parts.meta);
    if (n.hiddenCount > 0) {
      const QRect badge = parts.badge;
      p.setPen(c.dimText);
      p.setBrush(Qt::NoBrush);
      p.drawRoundedRect(badge, 4, 4);
      p.drawText(badge, Qt::AlignCenter, QString("+%1").arg(n.hiddenCount));
    }
  }
}

EventId HistoryPanel::eventAt(const QPoint& pos) const {
  if (pos.y() < 0) return kNone;
  return layout_.eventAtDisplayRow(std::size_t((pos.y() + verticalScrollBar()->value()) / rowHeight()));
}

QRect HistoryPanel::nodeRect(EventId e) {
  if (e >= layout_.size() || !layout_.isVisible(e)) return {};
  const std::size_t row = layout_.displayRow(e);
  scrollToRow(row);
  const int h = rowHeight(), top = int(row) * h - verticalScrollBar()->value();
  return QRect(laneX(layout_.node(e).lane) - kLaneWidth / 2, top, viewport()->width(), h);
}

QRect HistoryPanel::badgeRectOf(EventId e) const {
  if (e >= layout_.size() || !layout_.isVisible(e)) return {};
  return badgeRect(e, int(layout_.displayRow(e)) * rowHeight() - verticalScrollBar()->value());
}

void HistoryPanel::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QAbstractScrollArea::mousePressEvent(event);
  const EventId e = eventAt(event->pos());
  if (e == kNone) return;
  if (badgeRectOf(e).contains(event->pos())) toggleRun(e);
  else checkout(e);
}

void HistoryPanel::contextMenuEvent(QContextMenuEvent* event) {
  const EventId e = eventAt(event->pos());
  if (e == kNone) return;
  QMenu* menu = contextMenuFor(e);
  menu->setAttribute(Qt::WA_DeleteOnClose);
  menu->popup(event->globalPos());
}

QMenu* HistoryPanel::contextMenuFor(EventId e) {
  auto* menu = new QMenu(this);
  menu->setObjectName("history:menu");
  auto add = [&](const char* name, const QString& text, auto fn) {
    QAction* a = menu->addAction(text);
    a->setObjectName(name);
    connect(a, &QAction::triggered, this, [this, fn] {
      try {
        fn();
      } catch (const std::exception& ex) {
        emit error(QString::fromStdString(ex.what()));
      }
    });
    a->setEnabled(!session_.busy());
    return a;
  };
  add("history:checkout", tr("Checkout"), [this, e] { checkout(e); });
  add("history:redo-branch", tr("Redo along this branch"), [this, e] { redoAlongBranch(e); });
  add("history:name", tr("Name this state…"), [this, e] {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Name this state"), tr("Name (empty removes it):"), QLineEdit::Normal,
                                               stateName(e), &ok);
    if (ok) nameState(e, name.trimmed());
  });
  add("history:export", tr("Export this state…"), [this, e] {
    QString filter;
    const QString p = QFileDialog::getSaveFileName(this, tr("Export state #%1").arg(e), {}, meshSaveFilter(), &filter);
    if (!p.isEmpty()) session_.exportMesh(p.toStdString(), e, formatOfFilter(filter));
  });
  menu->addSeparator();
  if (layout_.node(e).hiddenCount > 0) add("history:expand", tr("Expand run (%1)").arg(layout_.node(e).hiddenCount), [this, e] { toggleRun(e); });
  else add("history:collapse", tr("Collapse the run below"), [this, e] { toggleRun(e); });
  add("history:collapse-all", tr("Collapse all linear runs"), [this] { collapseLongRuns(); });
  return menu;
}

void HistoryPanel::checkout(EventId e) {
  // Called from a mouse event: nothing may escape into Qt (a failed project write, say).
  try {
    session_.checkout(e);
  } catch (const std::exception& ex) {
    emit error(QString::fromStdString(ex.what()));
  }
}

void HistoryPanel::redoAlongBranch(EventId e) {
  if (session_.busy()) return;
  session_.checkout(HistoryLayout::redoLeaf(session_.document().history(), e));
}

void HistoryPanel::nameState(EventId e, const QString& name) {
  session_.setBookmark(e, name.toStdString());  // throws, naming nothing, while the worker runs
  if (name.isEmpty()) names_.erase(e);
  else names_[e] = name;
  viewport()->update();
}

QString HistoryPanel::stateName(EventId e) const {
  auto it = names_.find(e);
  return it == names_.end() ? QString() : it->second;
}

std::vector<EventId> HistoryPanel::namedEvents() const {
  std::vector<EventId> out;
  for (const auto& [e, name] : names_) out.push_back(e);
  return out;
}

void HistoryPanel::exportState(EventId e, const std::filesystem::path& path) const { session_.exportMesh(path, e); }

void HistoryPanel::toggleRun(EventId e) {
  if (layout_.node(e).hiddenCount > 0) layout_.expandRun(e);
  else layout_.collapseRun(e, namedEvents());
  updateScrollBars();
  viewport()->update();
}

void HistoryPanel::collapseLongRuns() {
  layout_.collapseLongRuns(4, namedEvents());
  updateScrollBars();
  viewport()->update();
}

QString HistoryPanel::toolTipFor(EventId e) const {
  const HistoryNode& n = layout_.node(e);
  // rowText already starts with the name and "#id": the id once, not twice.
  QString tip = QString("<b>%1</b><br>%2 · %3").arg(rowText(e).toHtmlEscaped(),
                                                             QString::fromStdString(n.operatorId).toHtmlEscaped(),
                                                             QDateTime::fromMSecsSinceEpoch(n.timeMs).toString("yyyy-MM-dd HH:mm:ss"));
  const char* status = n.status == NodeStatus::Applied ? "applied (on the head path)"
                       : n.status == NodeStatus::Undone ? "undone (redo re-applies it)"
                                                        : "other branch";
  tip += QString("<br>%1%2").arg(tr(status), e == layout_.head() ? tr(", head") : QString());
  if (n.parent != kNone) tip += tr("<br>parent: #%1").arg(n.parent);
  tip += tr("<br>hexes: %1").arg(n.liveHexes);
  tip += tr("<br>hanging vertices: %1").arg(n.hangingVertices ? QString::number(*n.hangingVertices) : tr("not measured"));
  tip += tr("<br>min scaled Jacobian: %1")
             .arg(n.minScaledJacobian ? QString::number(*n.minScaledJacobian, 'f', 3) : tr("not measured"));
  if (!n.hangingVertices) tip += tr("<br><i>(measured when the state is head)</i>");
  if (n.hiddenCount) tip += tr("<br>%1 events collapsed below").arg(n.hiddenCount);
  return tip;
}

bool HistoryPanel::viewportEvent(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const EventId e = eventAt(help->pos());
    if (e != kNone) QToolTip::showText(help->globalPos(), toolTipFor(e), viewport());
    else QToolTip::hideText();
    return true;
  }
  return QAbstractScrollArea::viewportEvent(event);
}

}  // namespace hexforge::gui
