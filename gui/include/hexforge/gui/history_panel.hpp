#pragma once
// The History dock: the whole event tree drawn from a HistoryLayout (rows = events in
// creation order, lanes = branches), the root→head path emphasised, the redo chain and
// other branches in their own colours. Click checks a state out (through
// Session::checkout, so big meshes move head on the worker); right click: Checkout,
// Redo along this branch, Name this state… (a project bookmark), Export this state…,
// collapse/expand linear runs. Hover shows the state's counts.
//
// It follows the Session's change signals and syncs the layout incrementally; only the
// rows in view are painted, so a history of thousands of events costs the same per
// frame as a short one.

#include <filesystem>
#include <map>

#include <QAbstractScrollArea>
#include <QString>

#include "hexforge/gui/history_layout.hpp"
#include "hexforge/kernel/document.hpp"

class QMenu;

namespace hexforge::gui {

class Session;

class HistoryPanel : public QAbstractScrollArea {
  Q_OBJECT

 public:
  explicit HistoryPanel(Session& session, QWidget* parent = nullptr);

  const HistoryLayout& layout() const { return layout_; }
  // Catches up with the document (normally from the Session's signals).
  void refresh();
  // The head measured hanging vertices and min SJ (the status bar's summary did).
  void rememberQuality(kernel::EventId e, std::size_t hanging, double minSj);

  // Where `e` is drawn, in viewport() coordinates, after scrolling it into view; an empty
  // rect when it is hidden in a collapsed run.
  QRect nodeRect(kernel::EventId e);
  kernel::EventId eventAt(const QPoint& viewportPos) const;
  // The "+N" badge of a collapsed run's first node (empty when none or out of view).
  QRect badgeRectOf(kernel::EventId e) const;
  QString toolTipFor(kernel::EventId e) const;
  // The label and the "operator · time" text as drawn in `e`'s row: elided to the room
  // the panel has (the tooltip has them whole).
  std::pair<QString, QString> shownTexts(kernel::EventId e) const;
  // Whether `e`'s row lies wholly inside the visible part of the panel (no scrolling).
  bool isRowInView(kernel::EventId e) const;
  // The context menu of a node (actions named history:checkout, history:redo-branch,
  // history:name, history:export, history:collapse / history:expand, history:collapse-all).
  QMenu* contextMenuFor(kernel::EventId e);

  // The menu actions' work, callable without their dialogs.
  void checkout(kernel::EventId e);
  void redoAlongBranch(kernel::EventId e);
  void nameState(kernel::EventId e, const QString& name);  // empty: remove the name
  QString stateName(kernel::EventId e) const;
  // Session::exportMesh of state `e` (Document::meshAt: head is not moved; a big state
  // is written on the worker).
  void exportState(kernel::EventId e, const std::filesystem::path& path) const;
  void toggleRun(kernel::EventId e);
  void collapseLongRuns();

 signals:
  void error(const QString& text);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  bool viewportEvent(QEvent* event) override;

 private:
  void reload();  // a new document: layout and bookmarks from scratch
  void updateScrollBars();
  void scrollToRow(std::size_t displayRow);
  int rowHeight() const;
  int laneX(int lane) const;
  int textX() const;
  QRect badgeRect(kernel::EventId e, int rowTop) const;
  // Where a row's parts go: label, meta and the run badge, fitted to the viewport width.
  struct RowParts {
    QString label, meta;
    int labelX = 0, metaX = 0;
    QRect badge;
  };
  RowParts rowParts(kernel::EventId e, int rowTop) const;
  QString rowText(kernel::EventId e) const;
  std::vector<kernel::EventId> namedEvents() const;

  Session& session_;
  HistoryLayout layout_;
  const kernel::Document* document_ = nullptr;  // the one the layout was built from
  std::map<kernel::EventId, QString> names_;
  // The panel keeps head's row in view (after opening, head moves and resizes) until the
  // user scrolls away; our own scrolling does not count as the user's.
  bool followHead_ = true;
  bool scrolling_ = false;
};

}  // namespace hexforge::gui
