#include "hexforge/gui/main_window.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPalette>
#include <QPointer>
#include <QProgressDialog>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QStyleFactory>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include "elided_label.hpp"
#include "hexforge/gui/history_panel.hpp"
#include "hexforge/gui/operator_panel.hpp"
#include "hexforge/gui/recent_sessions.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/gui/start_dialog.hpp"
#include "hexforge/gui/groups_panel.hpp"
#include "hexforge/gui/targets_panel.hpp"
#include "hexforge/gui/mesh_file_filters.hpp"
#include "hexforge/gui/statistics_panel.hpp"
#include "hexforge/gui/transform_tool.hpp"
#include "hexforge/gui/viewport.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/kernel/statistics.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

const std::map<QString, QString>& reservedKeys() {
  static const std::map<QString, QString> keys = {
      {"G", "the grab tool"},         {"R", "the rotate tool"},        {"S", "the scale tool"},
      {"0", "pick as the operator wants"}, {"1", "pick vertices"}, {"2", "pick edges"},
      {"3", "pick faces"},            {"4", "pick hexes"},             {"L", "the face loop under the cursor"},
      {"Shift+L", "adding the face loop under the cursor"},
      {"C", "the sharp edge chain under the cursor"}, {"Shift+C", "adding the sharp edge chain under the cursor"},
  };
  return keys;
}

std::map<std::string, QString> operatorShortcuts(const Registry& registry, std::vector<std::string>* conflicts) {
  std::vector<const Operator*> ops = registry.operators();
  std::sort(ops.begin(), ops.end(), [](const Operator* a, const Operator* b) { return a->declaration().id < b->declaration().id; });
  std::map<std::string, QString> keys;
  std::map<QString, std::string> taken;  // normalized key -> operator
  for (const Operator* op : ops) {
    const auto& d = op->declaration();
    if (d.shortcut.empty()) continue;
    const QString key = QKeySequence(QString::fromStdString(d.shortcut)).toString();
    if (key.isEmpty()) {
      if (conflicts) conflicts->push_back(d.id + ": its shortcut '" + d.shortcut + "' is not a key");
      continue;
    }
    if (auto r = reservedKeys().find(key); r != reservedKeys().end()) {
      if (conflicts) conflicts->push_back(d.id + ": " + key.toStdString() + " is the window's key for " + r->second.toStdString());
      continue;
    }
    if (auto [it, fresh] = taken.try_emplace(key, d.id); !fresh) {
      if (conflicts) conflicts->push_back(d.id + ": " + key.toStdString() + " is already " + it->second + "'s");
      continue;
    }
    keys[d.id] = key;
  }
  return keys;
}

namespace {
// Above this size the summary skips the O(hexes) quality scan on every edit; the
// Statistics dock computes it on request.
constexpr std::size_t kLiveSummaryLimit = 300000;
}  // namespace

MainWindow::MainWindow(Session& session, QWidget* parent) : QMainWindow(parent), session_(session) {
  setWindowTitle("Hexforge");
  resize(1200, 800);
  viewport_ = new Viewport(session_, this);
  setCentralWidget(viewport_);
  summaryTimer_ = new QTimer(this);
  summaryTimer_->setSingleShot(true);
  summaryTimer_->setInterval(120);
  connect(summaryTimer_, &QTimer::timeout, this, [this] { refreshSummary(false); });

  buildActions();
  buildDocks();
  buildMenus();

  // Status bar: message | hover hint | counts. The message and the hint are elided to
  // their room, so neither runs into the counts, which keep their full width.
  counts_ = new QLabel(this);
  counts_->setObjectName("status:counts");
  hint_ = new ElidedLabel(this);
  hint_->setObjectName("status:hint");
  message_ = new ElidedLabel(this);
  message_->setObjectName("status:message");
  auto* separator = new QFrame(this);
  separator->setFrameShape(QFrame::VLine);
  separator->setFrameShadow(QFrame::Sunken);
  statusBar()->addWidget(message_, 3);
  statusBar()->addWidget(separator);
  statusBar()->addWidget(hint_, 2);
  auto* countsSeparator = new QFrame(this);
  countsSeparator->setFrameShape(QFrame::VLine);
  countsSeparator->setFrameShadow(QFrame::Sunken);
  statusBar()->addPermanentWidget(countsSeparator);
  statusBar()->addPermanentWidget(counts_);
  messageTimer_ = new QTimer(this);
  messageTimer_->setSingleShot(true);
  connect(messageTimer_, &QTimer::timeout, this, [this] { message_->setFullText(QString()); });
  connect(viewport_, &Viewport::hintChanged, hint_, &ElidedLabel::setFullText);
  // A modal tool's line (mode, axis, value) stays while it runs; once it ends, the
  // message that followed (what the confirmed event did) is left alone.
  connect(viewport_, &Viewport::toolStatusChanged, this, [this, shown = std::make_shared<QString>()](const QString& text) {
    if (!text.isEmpty()) {
      messageTimer_->stop();
      message_->setFullText(text);
    } else if (message_->text() == *shown) {
      message_->setFullText(QString());
    }
    *shown = text;
  });
  dockTimer_ = new QTimer(this);
  dockTimer_->setSingleShot(true);
  dockTimer_->setInterval(0);
  connect(dockTimer_, &QTimer::timeout, this, &MainWindow::restoreDockProportions);
  connect(&session_, &Session::aboutToReplace, this, &MainWindow::recordSession);
  session_.setGrowthQuestion([this](const std::string& what) {
    const auto answer = QMessageBox::question(
        this, tr("A big growth"),
        QString::fromStdString(what) + tr(".\n\nRun it anyway? (It can be cancelled while it runs, and undone.)"),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    return answer == QMessageBox::Yes;
  });

  auto onMesh = [this] {
    refreshHistory();
    refreshActions();
    summaryTimer_->start();
  };
  connect(&session_, &Session::meshChanged, this, onMesh);
  connect(&session_, &Session::documentReplaced, this, [this, onMesh] {
    ++documentSerial_;
    onMesh();
    const auto* p = session_.project();
    setWindowTitle(QString("Hexforge — %1").arg(session_.unnamed() ? tr("unnamed project")
                                                                   : QString::fromStdString(p->path().string())));
  });
  connect(&session_, &Session::selectionChanged, this, &MainWindow::refreshInspector);
  connect(&session_, &Session::hoverChanged, this, &MainWindow::refreshInspector);
  connect(&session_, &Session::busyChanged, this, &MainWindow::onBusy);
  connect(&session_, &Session::message, this, [this](const QString& text, bool error) {
    // Non-modal: an operator's refusal is a status message, the document is unchanged.
    showStatus((error ? tr("Refused: ") : QString()) + text, error ? 8000 : 4000);
  });
  setWindowTitle(tr("Hexforge — unnamed project"));
  refreshHistory();
  refreshActions();
  refreshSummary();
  refreshInspector();
}

MainWindow::~MainWindow() { session_.setGrowthQuestion({}); }  // it asks through this window

QAction* MainWindow::operatorAction(const std::string& id) const {
  auto it = operatorActions_.find(id);
  return it == operatorActions_.end() ? nullptr : it->second;
}

QAction* MainWindow::action(const QString& objectName) const { return findChild<QAction*>(objectName); }

void MainWindow::buildActions() {
  std::vector<std::string> ids, conflicts;
  for (const Operator* op : session_.registry().operators()) ids.push_back(op->declaration().id);
  std::sort(ids.begin(), ids.end());
  shortcuts_ = operatorShortcuts(session_.registry(), &conflicts);
  for (const std::string& c : conflicts) std::fprintf(stderr, "hexforge: shortcut not bound: %s\n", c.c_str());
  for (const std::string& id : ids) {
    const Operator* op = session_.registry().find(id);
    auto* a = new QAction(op ? QString::fromStdString(op->declaration().label) : QString::fromStdString(id), this);
    a->setObjectName(QString::fromStdString("op:" + id));
    if (auto it = shortcuts_.find(id); it != shortcuts_.end()) a->setShortcut(QKeySequence(it->second));
    a->setToolTip(op ? QString::fromStdString(op->declaration().description) : tr("No plugin provides %1").arg(QString::fromStdString(id)));
    a->setEnabled(op != nullptr);
    connect(a, &QAction::triggered, this, [this, id] { runOperator(id); });
    addAction(a);  // shortcuts work wherever the focus is in the window
    operatorActions_[id] = a;
  }
}

void MainWindow::runOperator(const std::string& id) {
  const Operator* op = session_.registry().find(id);
  if (!op) {
    showError(tr("Operator %1 is not available").arg(QString::fromStdString(id)));
    return;
  }
  // A key press over empty space must not turn into "every hex" (refine3's empty
  // selection): shortcuts act on the selection or what is under the cursor; running an
  // operator on everything is its panel's Apply.
  const auto& d = op->declaration();
  if (d.accepts != kernel::kSelectNothing && session_.selectionFor(d).empty()) {
    showError(tr("%1: nothing selected and nothing under the cursor — hover or select what it works on (its "
                 "panel's Apply runs it with an empty selection)")
                  .arg(QString::fromStdString(d.label)));
    return;
  }
  // The values its panel last showed this session (the defaults if it never did).
  const Parameters params = panel_->parametersFor(*op);
  if (session_.activeOperator() != op) session_.setActiveOperator(op);
  if (panel_->currentOperator() != op) panel_->setOperator(op);
  session_.apply(*op, params);
}

bool MainWindow::showOperatorPanel(const std::string& id) {
  for (int i = 0; i < tools_->count(); ++i) {
    QListWidgetItem* item = tools_->item(i);
    if (item->data(Qt::UserRole).toString().toStdString() != id) continue;
    tools_->setCurrentItem(item);  // the operator becomes the active one, its panel shown
    toolsDock_->show();
    toolsDock_->raise();
    return true;
  }
  showError(tr("Operator %1 is not available (its plugin is not loaded)").arg(QString::fromStdString(id)));
  return false;
}

void MainWindow::startTransform(int kind) {
  QString why;
  if (!viewport_->startTool(std::make_unique<TransformTool>(*viewport_, session_, TransformKind(kind)), &why))
    showError(why);
}

void MainWindow::buildDocks() {
  // Tools: the operators, and the panel of the chosen one.
  auto* toolsBox = new QWidget(this);
  auto* toolsLayout = new QVBoxLayout(toolsBox);
  tools_ = new QListWidget(toolsBox);
  tools_->setObjectName("tools");
  for (const Operator* op : session_.registry().operators()) {
    const auto& d = op->declaration();
    QString text = QString::fromStdString(d.label);
    if (auto it = shortcuts_.find(d.id); it != shortcuts_.end()) text += "   [" + it->second + "]";
    auto* item = new QListWidgetItem(text, tools_);
    item->setData(Qt::UserRole, QString::fromStdString(d.id));
    item->setToolTip(QString::fromStdString(d.id + ": " + d.description));
  }
  panel_ = new OperatorPanel(session_, toolsBox);
  toolsLayout->addWidget(tools_, 1);
  toolsLayout->addWidget(panel_, 2);
  toolsBox->setMinimumWidth(220);
  connect(tools_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    if (!item) return;
    const Operator* op = session_.registry().find(item->data(Qt::UserRole).toString().toStdString());
    session_.setActiveOperator(op);
    panel_->setOperator(op);
  });
  auto* toolsDock = new QDockWidget(tr("Tools"), this);
  toolsDock->setObjectName("dock:tools");
  toolsDock->setWidget(toolsBox);
  addDockWidget(Qt::LeftDockWidgetArea, toolsDock);
  toolsDock_ = toolsDock;

  inspector_ = new QLabel(this);
  inspector_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  inspector_->setWordWrap(true);
  inspector_->setMargin(6);
  auto* inspectorDock = new QDockWidget(tr("Selection / Inspector"), this);
  inspectorDock->setObjectName("dock:inspector");
  inspectorDock->setWidget(inspector_);
  addDockWidget(Qt::RightDockWidgetArea, inspectorDock);

  statistics_ = new StatisticsPanel(session_, this);
  auto* statsDock = new QDockWidget(tr("Statistics"), this);
  statsDock->setObjectName("dock:statistics");
  statsDock->setWidget(statistics_);
  addDockWidget(Qt::RightDockWidgetArea, statsDock);

  groups_ = new GroupsPanel(session_, this);
  connect(groups_, &GroupsPanel::error, this, &MainWindow::showError);
  auto* groupsDock = new QDockWidget(tr("Groups"), this);
  groupsDock->setObjectName("dock:groups");
  groupsDock->setWidget(groups_);
  addDockWidget(Qt::RightDockWidgetArea, groupsDock);

  targets_ = new TargetsPanel(session_, viewport_->targetDisplay(), viewport_->featureCurves(), this);
  connect(targets_, &TargetsPanel::error, this, &MainWindow::showError);
  connect(targets_, &TargetsPanel::projectRequested, this, [this](const QString& target) {
    if (showOperatorPanel("core.project")) panel_->setParameter("target", target.toStdString());
  });
  auto* targetsDock = new QDockWidget(tr("Targets"), this);
  targetsDock->setObjectName("dock:targets");
  targetsDock->setWidget(targets_);
  addDockWidget(Qt::RightDockWidgetArea, targetsDock);

  history_ = new HistoryPanel(session_, this);
  connect(history_, &HistoryPanel::error, this, &MainWindow::showError);
  auto* historyDock = new QDockWidget(tr("History"), this);
  historyDock->setObjectName("dock:history");
  historyDock->setWidget(history_);
  addDockWidget(Qt::RightDockWidgetArea, historyDock);
  // Groups share the Statistics place as a tab: four docks one above the other would not
  // fit a laptop's height.
  tabifyDockWidget(statsDock, groupsDock);
  tabifyDockWidget(statsDock, targetsDock);
  statsDock->raise();
  rightDocks_ = {inspectorDock, statsDock, historyDock};
  // The viewport gets most of the width.
  restoreDockProportions();
}

void MainWindow::buildMenus() {
  auto* file = menuBar()->addMenu(tr("&File"));
  auto add = [this](QMenu* menu, const QString& name, const QString& text, const QKeySequence& key, auto fn) {
    auto* a = menu->addAction(text);
    a->setObjectName(name);
    if (!key.isEmpty()) a->setShortcut(key);
    connect(a, &QAction::triggered, this, fn);
    return a;
  };
  auto guarded = [this](auto fn) {
    return [this, fn] {
      try {
        fn();
      } catch (const std::exception& e) {
        showError(e.what());
      }
    };
  };
  add(file, "file:new", tr("&New (unit cube)"), QKeySequence::New, guarded([this] { session_.newUnitCube(); }));
  add(file, "file:open", tr("&Open project…"), QKeySequence::Open, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open project"), {}, tr("Hexforge projects (*.hexf);;") + meshOpenFilter());
    if (!p.isEmpty()) openFile(p);
  });
  recentMenu_ = file->addMenu(tr("Open &recent"));
  recentMenu_->setObjectName("menu:recent");
  // Spelled out: QKeySequence::SaveAs is empty without a desktop's platform theme (plain
  // X11, openbox), which left Ctrl+Shift+S unbound.
  add(file, "file:saveas", tr("Save project &as…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), guarded([this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Save project as"), {}, tr("Hexforge projects (*.hexf)"));
        if (p.isEmpty()) return;
        QString path = p.endsWith(".hexf") ? p : p + ".hexf";
        // The dialog asked before replacing; storage refuses what must not be replaced
        // (the open project itself, another window's, a file that is no project) and
        // renames the complete copy over the old file.
        session_.saveProjectAs(path.toStdString());
        addRecent(path);
      }));
  // Every action is already on disk: Ctrl+S only says so (or names an unnamed project).
  add(file, "file:save", tr("&Save"), QKeySequence::Save, [this] {
    if (session_.unnamed()) action("file:saveas")->trigger();
    else showStatus(tr("Saved: every action is written to the project as it happens"), 3000);
  });
  file->addSeparator();
  add(file, "file:import", tr("&Import mesh…"), QKeySequence(), [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Import mesh as root"), {}, meshOpenFilter());
    if (!p.isEmpty()) openFile(p);
  });
  add(file, "file:export", tr("&Export mesh…"), QKeySequence(), guarded([this] {
        QString filter;
        const QString p = QFileDialog::getSaveFileName(this, tr("Export mesh"), {}, meshSaveFilter(), &filter);
        if (!p.isEmpty()) session_.exportMesh(p.toStdString(), kernel::kNone, formatOfFilter(filter));
      }));
  add(file, "file:export-journal", tr("Export &journal…"), QKeySequence(), guarded([this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Export journal"), {}, tr("Hexforge journal (*.hexj)"));
        if (!p.isEmpty()) {
          session_.exportJournal(p.toStdString());
          showStatus(tr("Wrote the journal of event %1 to %2").arg(session_.document().head()).arg(p), 5000);
        }
      }));
  add(file, "file:recent-sessions", tr("Recent sessions / recover…"), QKeySequence(), [this] { showRecentSessions(); });
  file->addSeparator();
  add(file, "file:quit", tr("&Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q), [this] { close(); });
  refreshRecentMenu();

  auto* edit = menuBar()->addMenu(tr("&Edit"));
  undo_ = add(edit, "edit:undo", tr("&Undo"), QKeySequence::Undo, guarded([this] { session_.undo(); }));
  redo_ = add(edit, "edit:redo", tr("&Redo"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), guarded([this] { session_.redo(); }));
  redoAlt_ = add(edit, "edit:redo-alt", tr("Redo (Ctrl+Y)"), QKeySequence(Qt::CTRL | Qt::Key_Y), guarded([this] { session_.redo(); }));

  auto* select = menuBar()->addMenu(tr("&Select"));
  add(select, "select:clear", tr("&Clear selection"), QKeySequence(Qt::Key_Escape), [this] { session_.clearSelection(); });
  auto* through = add(select, "select:through", tr("Rectangle selects &through"), QKeySequence(Qt::Key_T),
                      [this](bool on) { viewport_->setSelectThrough(on); });
  through->setCheckable(true);
  // Alt+click's twin on the keyboard: window managers (openbox, most X ones) take
  // Alt+click for moving the window, so the loop must not depend on it.
  add(select, "select:face-loop", tr("Face &loop under the cursor"), QKeySequence(Qt::Key_L),
      [this] { viewport_->faceLoopUnderCursor(false); });
  add(select, "select:face-loop-add", tr("Add the face loop under the cursor"), QKeySequence(Qt::SHIFT | Qt::Key_L),
      [this] { viewport_->faceLoopUnderCursor(true); });
  // Double-click's twin: the hovered edge and the crease it continues (to pair with a
  // target's feature curve from the Target dock).
  add(select, "select:edge-chain", tr("Sharp edge &chain under the cursor"), QKeySequence(Qt::Key_C),
      [this] { viewport_->edgeChainUnderCursor(false); });
  add(select, "select:edge-chain-add", tr("Add the sharp edge chain under the cursor"),
      QKeySequence(Qt::SHIFT | Qt::Key_C), [this] { viewport_->edgeChainUnderCursor(true); });

  // What clicks pick: Blender's 1/2/3 select modes, and hexes; 0 follows the operator.
  auto* pick = select->addMenu(tr("&Pick"));
  pick->setObjectName("menu:pick");
  auto* pickGroup = new QActionGroup(this);
  const std::pair<const char*, std::optional<PickKind>> kinds[] = {
      {"operator", std::nullopt}, {"vertices", PickKind::Vertex}, {"edges", PickKind::Edge},
      {"faces", PickKind::Face},  {"hexes", PickKind::Hex}};
  int pickKey = 0;
  for (const auto& [name, kind] : kinds) {
    const QString text = kind ? tr("Pick %1").arg(name) : tr("Pick what the operator works on");
    auto* a = add(pick, QString("select:pick-") + name, text, QKeySequence(Qt::Key_0 + pickKey++),
                  [this, kind = kind](bool) { session_.selectionModel().setPickOverride(kind); });
    a->setCheckable(true);
    a->setChecked(!kind);
    pickGroup->addAction(a);
  }

  auto* mesh = menuBar()->addMenu(tr("&Mesh"));
  // Modal transforms (Blender's G / R / S) through core.transform; the keys are the
  // window's own (reservedKeys), so no operator's declared shortcut takes them.
  add(mesh, "tool:grab", tr("&Grab (move)"), QKeySequence(Qt::Key_G), [this] { startTransform(int(TransformKind::Grab)); });
  add(mesh, "tool:rotate", tr("&Rotate"), QKeySequence(Qt::Key_R), [this] { startTransform(int(TransformKind::Rotate)); });
  add(mesh, "tool:scale", tr("&Scale"), QKeySequence(Qt::Key_S), [this] { startTransform(int(TransformKind::Scale)); });
  mesh->addSeparator();
  for (const auto& [id, a] : operatorActions_) mesh->addAction(a);

  auto* view = menuBar()->addMenu(tr("&View"));
  add(view, "view:fit", tr("&Fit all"), QKeySequence(Qt::Key_Home), [this] { viewport_->fitAll(); });
  int n = 1;
  for (const char* name : {"iso", "front", "back", "left", "right", "top", "bottom"}) {
    add(view, QString("view:") + name, tr("View %1").arg(name), QKeySequence(QString("Alt+%1").arg(n++)),
        [this, name] { viewport_->setStandardView(name); });
  }
  auto* ortho = add(view, "view:ortho", tr("&Orthographic"), QKeySequence(Qt::Key_O), [this](bool on) {
    viewport_->setOrthographic(on);
  });
  ortho->setCheckable(true);
  auto* sj = add(view, "view:sj", tr("Colour by scaled &Jacobian"), QKeySequence(Qt::Key_J),
                 [this](bool on) { viewport_->setColorBySj(on); });
  sj->setCheckable(true);
  auto* groups = add(view, "view:groups", tr("Show &groups in their colours"), QKeySequence(),
                     [this](bool on) { viewport_->setShowGroups(on); });
  groups->setCheckable(true);
  groups->setChecked(true);
  auto* dark = add(view, "view:dark", tr("&Dark theme"), QKeySequence(), [this](bool on) { setDarkTheme(on); });
  dark->setCheckable(true);
  view->addSeparator();
  // Keys for the clipping plane: they work under every window manager (Alt+drag is often
  // the window manager's own gesture).
  add(view, "view:clip-back", tr("Clip plane back"), QKeySequence(Qt::Key_BracketLeft), [this] { moveClip(-1); });
  add(view, "view:clip-forward", tr("Clip plane forward"), QKeySequence(Qt::Key_BracketRight), [this] { moveClip(1); });

  // The clipping plane: an axis and a slider that drags the plane through the mesh.
  auto* bar = addToolBar(tr("Main"));
  bar->setObjectName("toolbar");
  bar->addAction(action("file:new"));
  bar->addAction(action("file:open"));
  bar->addAction(undo_);
  bar->addAction(redo_);
  bar->addAction(action("view:fit"));
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Clip "), bar));
  auto* axis = new QComboBox(bar);
  axis->setObjectName("clip:axis");
  axis->addItems({tr("off"), "x", "y", "z"});
  clipSlider_ = new QSlider(Qt::Horizontal, bar);
  clipSlider_->setObjectName("clip:slider");
  clipSlider_->setRange(0, 1000);
  clipSlider_->setValue(500);
  clipSlider_->setMaximumWidth(220);
  clipValue_ = new QLabel(bar);
  clipValue_->setObjectName("clip:value");
  clipValue_->setMinimumWidth(clipValue_->fontMetrics().horizontalAdvance("x ≤ -0000.000 (100%)"));
  auto applyClip = [this, axis] {
    viewport_->setClip(axis->currentIndex() - 1, clipSlider_->value() / 1000.0);
    refreshClipValue();
  };
  connect(axis, &QComboBox::currentIndexChanged, this, applyClip);
  connect(clipSlider_, &QSlider::valueChanged, this, applyClip);
  bar->addWidget(axis);
  bar->addWidget(clipSlider_);
  bar->addWidget(clipValue_);
  connect(viewport_, &Viewport::clipMoved, this, [this](double f) {
    const QSignalBlocker quiet(clipSlider_);
    clipSlider_->setValue(int(f * 1000 + 0.5));
    refreshClipValue();
  });
  refreshClipValue();

  auto* help = menuBar()->addMenu(tr("&Help"));
  add(help, "help:shortcuts", tr("&Shortcuts"), QKeySequence(Qt::Key_F1), [this] { showShortcuts(); });
  add(help, "help:about", tr("&About"), QKeySequence(), [this] {
    QMessageBox::about(this, tr("About Hexforge"), tr("Hexforge: all-hexahedral box modeling (HexBox method)."));
  });
}

std::vector<std::pair<QString, QString>> MainWindow::shortcutRows() const {
  std::vector<std::pair<QString, QString>> rows;
  std::vector<const QAction*> seen;
  auto describe = [this](const QAction* a) {
    QString text = a->text().remove('&');
    const QString name = a->objectName();
    if (name.startsWith("op:")) {
      text += " (" + name.mid(3) + ")";
      if (!session_.registry().find(name.mid(3).toStdString())) text += tr(" — not available");
    }
    return text;
  };
  auto take = [&](const QAction* a) {
    if (a->shortcuts().isEmpty() || std::find(seen.begin(), seen.end(), a) != seen.end()) return;
    seen.push_back(a);
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
    rows.emplace_back(keys.join(" / "), describe(a));
  };
  std::function<void(const QMenu*)> walk = [&](const QMenu* menu) {
    for (const QAction* a : menu->actions()) {
      if (a->menu()) walk(a->menu());
      else take(a);
    }
  };
  for (const QAction* top : menuBar()->actions())
    if (top->menu()) walk(top->menu());
  for (const QAction* a : findChildren<QAction*>()) take(a);  // bound outside the menus
  for (const auto& gesture : Viewport::gestures()) rows.push_back(gesture);
  return rows;
}

void MainWindow::showShortcuts() {
  QString html = "<table>";
  for (const auto& [keys, what] : shortcutRows())
    html += "<tr><td><b>" + keys.toHtmlEscaped() + "</b>&nbsp;&nbsp;</td><td>" + what.toHtmlEscaped() + "</td></tr>";
  html += "</table>";
  auto* box = new QMessageBox(QMessageBox::NoIcon, tr("Shortcuts"), html, QMessageBox::Close, this);
  box->setObjectName("shortcuts");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setModal(false);
  box->show();
}

void MainWindow::openFile(const QString& path) {
  try {
    if (path.endsWith(".hexf")) session_.openProject(path.toStdString());
    else session_.importMesh(path.toStdString());
    addRecent(path);
  } catch (const std::exception& e) {
    showError(e.what());
  }
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings("hexforge", "hexforge");
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(path);
  recent.prepend(QFileInfo(path).absoluteFilePath());
  while (recent.size() > 10) recent.removeLast();
  settings.setValue("recent", recent);
  refreshRecentMenu();
}

void MainWindow::refreshRecentMenu() {
  recentMenu_->clear();
  QSettings settings("hexforge", "hexforge");
  for (const QString& p : settings.value("recent").toStringList())
    connect(recentMenu_->addAction(p), &QAction::triggered, this, [this, p] { openFile(p); });
  recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

void MainWindow::refreshHistory() { history_->refresh(); }  // the panel follows the Session itself

void MainWindow::refreshActions() {
  undo_->setEnabled(session_.canUndo());
  redo_->setEnabled(session_.canRedo());
  redoAlt_->setEnabled(session_.canRedo());
  for (const auto& [id, a] : operatorActions_) a->setEnabled(!session_.busy() && session_.registry().find(id));
}

void MainWindow::refreshInspector() {
  if (session_.busy()) return;
  const Selection& s = session_.selection();
  const Mesh& mesh = session_.document().mesh();
  QString text = tr("<b>Selection</b><br>");
  auto list = [](const auto& v, auto fmt) {
    QStringList parts;
    for (std::size_t i = 0; i < v.size() && i < 12; ++i) parts << fmt(v[i]);
    if (v.size() > 12) parts << QString("… (%1)").arg(v.size());
    return parts.join(", ");
  };
  if (s.empty()) text += tr("nothing<br>");
  if (!s.hexes.empty()) text += tr("hexes: ") + list(s.hexes, [](HexId h) { return QString::number(h); }) + "<br>";
  if (!s.faces.empty()) text += tr("faces: ") + list(s.faces, [](FaceRef f) { return QString("%1:%2").arg(f.hex).arg(f.face); }) + "<br>";
  if (!s.edges.empty()) text += tr("edges: ") + list(s.edges, [](auto e) { return QString("%1-%2").arg(e.first).arg(e.second); }) + "<br>";
  if (!s.vertices.empty()) text += tr("vertices: ") + list(s.vertices, [](VertexId v) { return QString::number(v); }) + "<br>";
  if (const auto& h = session_.hover()) {
    const Vec3& p = mesh.position(h->vertex);
    text += tr("<br><b>Under the cursor</b><br>face %1:%2 (%3)<br>hex %1, scaled Jacobian %4<br>edge %5-%6<br>vertex %7 at (%8, %9, %10)")
                .arg(h->face.hex).arg(h->face.face)
                .arg(mesh.isBoundaryFace(h->face) ? tr("boundary") : tr("interior"))
                .arg(scaledJacobian(mesh, h->face.hex), 0, 'f', 3)
                .arg(h->edge.first).arg(h->edge.second).arg(h->vertex)
                .arg(p.x(), 0, 'g', 4).arg(p.y(), 0, 'g', 4).arg(p.z(), 0, 'g', 4);
  }
  inspector_->setText(text);
}

void MainWindow::refreshSummary(bool now) {
  if (session_.busy()) return;
  const Mesh& mesh = session_.document().mesh();
  // Without a clip the shown quads are the boundary faces (kept from deltas); with one
  // the quality scan counts them, and a mesh too big for it is counted here (one pass
  // over the face table, no geometry).
  const bool clipped = session_.scene().surface().clip().axis >= 0;
  const bool scan = mesh.liveHexCount() <= kLiveSummaryLimit;
  const std::size_t hexes = mesh.liveHexCount();
  auto counts = [this, hexes](const QString& boundary) { return tr("%1 hexes · %2 boundary faces").arg(hexes).arg(boundary); };
  const QString shownQuads = QString::number(session_.scene().surface().quadCount());
  if (!scan) {
    counts_->setText(counts(clipped ? QString::number(mesh.boundaryFaces().size()) : shownQuads) +
                     tr(" · — hanging vertices · min SJ —"));
    viewport_->setHangingVertices({});
    return;
  }
  // The kernel's quality summary (O(hexes), computeStatistics' own figures): here when
  // asked for now, else on the background reader, shown if the state is still the one
  // scanned.
  auto show = [this, clipped, shownQuads, counts](QualitySummary q, EventId head) {
    const std::size_t hanging = q.hangingVertices.size();
    // No finite scaled Jacobian at all (every hex collapsed): nothing to call a minimum.
    const QString sj = std::isfinite(q.sjMin) ? QString::number(q.sjMin, 'f', 3) : tr("—");
    counts_->setText(counts(clipped ? QString::number(q.boundaryFaces) : shownQuads) +
                     tr(" · %1 hanging vertices · min SJ %2").arg(hanging).arg(sj));
    history_->rememberQuality(head, hanging, std::isfinite(q.sjMin) ? q.sjMin : 0.0);
    viewport_->setHangingVertices(std::move(q.hangingVertices));
  };
  const EventId head = session_.document().head();
  if (now) {
    show(computeQualitySummary(mesh), head);
    return;
  }
  counts_->setText(counts(clipped ? tr("…") : shownQuads) + tr(" · … hanging vertices · min SJ …"));
  const std::uint64_t serial = documentSerial_;
  const Mesh* scanned = &mesh;
  QPointer<MainWindow> self(this);
  session_.reader().post([=, this]() -> BackgroundReader::Continuation {
    auto q = std::make_shared<QualitySummary>(computeQualitySummary(*scanned));
    return [=, this] {
      // The window may be gone, the document replaced or head moved meanwhile.
      if (!self || documentSerial_ != serial || session_.busy() || session_.document().head() != head) return;
      show(std::move(*q), head);
    };
  });
}

QString MainWindow::statusText() const { return counts_->text(); }

void MainWindow::onBusy(bool busy) {
  refreshActions();
  if (busy) {
    // Titled by what runs ("Undoing …", "Opening …"); Cancel only where it works (an
    // operator's checkpoints), a busy indicator where no fraction is reported.
    const bool cancellable = session_.workerCancellable();
    progress_ = new QProgressDialog(session_.workerTitle(), cancellable ? tr("Cancel") : QString(), 0,
                                    cancellable ? 1000 : 0, this);
    progress_->setObjectName("progress");
    progress_->setWindowTitle(session_.workerTitle());
    if (!cancellable) progress_->setCancelButton(nullptr);
    progress_->setWindowModality(Qt::WindowModal);
    progress_->setMinimumDuration(300);
    connect(progress_, &QProgressDialog::canceled, &session_, &Session::cancel);
    connect(&session_, &Session::progress, progress_, [this](double f) { progress_->setValue(int(f * 1000)); });
  } else if (progress_) {
    progress_->setObjectName(QString());  // gone: the next job's dialog is "progress"
    progress_->disconnect();
    if (progress_->isVisible()) {
      // The modal dialog had the focus. A window manager usually hands it back; bare X
      // does not, and the shortcuts (E, H, Ctrl+Z …) need the active window.
      progress_->hide();
      activateWindow();
      viewport_->setFocus();
    }
    progress_->deleteLater();
    progress_ = nullptr;
    refreshHistory();
    summaryTimer_->start();
  }
}

void MainWindow::showError(const QString& text) { showStatus(tr("Error: ") + text, 8000); }

void MainWindow::showStatus(const QString& text, int milliseconds) {
  message_->setFullText(text);
  messageTimer_->start(milliseconds);
}

void MainWindow::showRecentSessions(bool atStart) {
  const auto* project = session_.project();
  auto sessions = listRecentSessions(8, project ? project->path() : std::filesystem::path());
  if (atStart && sessions.empty()) return;
  auto* dialog = new StartDialog(std::move(sessions), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &StartDialog::openRequested, this, &MainWindow::openFile);
  connect(dialog, &StartDialog::browseRequested, this, [this] {
    const QString dir = QString::fromStdString(Session::unnamedFolder().string());
    const QString p = QFileDialog::getOpenFileName(this, tr("Open a project"), dir, tr("Hexforge projects (*.hexf)"));
    if (!p.isEmpty()) openFile(p);
  });
  dialog->open();  // window-modal, without blocking: the window is usable behind it once closed
}

void MainWindow::recordSession() {
  // An untouched cube is deleted as it closes; a busy document may not be read.
  if (session_.busy() || session_.untouched() || !session_.project()) return;
  const Document& d = session_.document();
  // The whole mesh from the iso view, not the last frame: a close-up of one face says
  // nothing about which model it was.
  QImage thumbnail;
  try {
    thumbnail = renderThumbnail(session_.scene(), viewport_->style());
  } catch (const std::exception&) {
    // No OpenGL context to be had: the session is listed without a picture.
  }
  recordSessionSummary(session_.project()->path(), d.history(), std::int64_t(d.mesh().liveHexCount()), thumbnail);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  recordSession();
  QMainWindow::closeEvent(event);
}

void MainWindow::moveClip(int steps) {
  if (viewport_->clipAxis() < 0) {
    showStatus(tr("The clipping plane is off: choose an axis (x, y or z) in the toolbar's Clip box"), 4000);
    return;
  }
  clipSlider_->setValue(std::clamp(clipSlider_->value() + 50 * steps, 0, 1000));
}

void MainWindow::refreshClipValue() {
  static const char* const axes[] = {"x", "y", "z"};
  const int axis = viewport_->clipAxis();
  clipValue_->setText(axis < 0 ? tr("off")
                               : QString("%1 ≤ %2 (%3%)")
                                     .arg(axes[axis])
                                     .arg(viewport_->clipOffset(), 0, 'f', 3)
                                     .arg(qRound(viewport_->clipFraction() * 100)));
}

namespace {
// Shown in its area of the window (not closed, not floating): the docks whose sizes the
// proportions are about. isHidden, not isVisible: it also holds before the window is shown.
bool docked(const QMainWindow& w, QDockWidget* d, Qt::DockWidgetArea area) {
  return !d->isHidden() && !d->isFloating() && w.dockWidgetArea(d) == area;
}
}  // namespace

void MainWindow::rememberDockProportions() {
  const int w = std::max(width(), 1);
  if (docked(*this, toolsDock_, Qt::LeftDockWidgetArea)) toolsShare_ = double(toolsDock_->width()) / w;
  for (QDockWidget* d : rightDocks_)
    if (docked(*this, d, Qt::RightDockWidgetArea)) {
      rightShare_ = double(d->width()) / w;
      break;
    }
  for (std::size_t i = 0; i < rightDocks_.size(); ++i)
    if (docked(*this, rightDocks_[i], Qt::RightDockWidgetArea)) rightHeights_[i] = std::max(1, rightDocks_[i]->height());
}

void MainWindow::restoreDockProportions() {
  const int w = width();
  QList<QDockWidget*> horizontal, vertical;
  QList<int> widths, heights;
  if (docked(*this, toolsDock_, Qt::LeftDockWidgetArea)) horizontal << toolsDock_, widths << std::max(1, int(toolsShare_ * w));
  for (std::size_t i = 0; i < rightDocks_.size(); ++i) {
    if (!docked(*this, rightDocks_[i], Qt::RightDockWidgetArea)) continue;
    if (vertical.isEmpty()) horizontal << rightDocks_[i], widths << std::max(1, int(rightShare_ * w));
    // Relative sizes: Qt scales them to the room the area has.
    vertical << rightDocks_[i], heights << int(rightHeights_[i] * 100);
  }
  if (!horizontal.isEmpty()) resizeDocks(horizontal, widths, Qt::Horizontal);
  if (vertical.size() > 1) resizeDocks(vertical, heights, Qt::Vertical);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  dockTimer_->start();  // after the layout has settled at the new size
}

bool MainWindow::event(QEvent* event) {
  // Dock separators are dragged on the main window itself: the end of such a drag is the
  // user choosing new proportions (a window resize never sends one).
  const bool result = QMainWindow::event(event);
  if (event->type() == QEvent::MouseButtonRelease) rememberDockProportions();
  return result;
}

void MainWindow::setDarkTheme(bool dark) {
  QApplication::setStyle(QStyleFactory::create("Fusion"));
  QPalette p;
  if (dark) {
    p.setColor(QPalette::Window, QColor(45, 47, 52));
    p.setColor(QPalette::WindowText, QColor(220, 222, 226));
    p.setColor(QPalette::Base, QColor(32, 34, 38));
    p.setColor(QPalette::AlternateBase, QColor(45, 47, 52));
    p.setColor(QPalette::Text, QColor(220, 222, 226));
    p.setColor(QPalette::Button, QColor(55, 58, 64));
    p.setColor(QPalette::ButtonText, QColor(220, 222, 226));
    p.setColor(QPalette::Highlight, QColor(60, 120, 220));
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::ToolTipBase, QColor(45, 47, 52));
    p.setColor(QPalette::ToolTipText, QColor(220, 222, 226));
    viewport_->style().background = QColor(38, 40, 45);
    viewport_->style().edge = QColor(15, 16, 18);
  } else {
    p = QApplication::style()->standardPalette();
    viewport_->style() = RenderStyle{.colorBySj = viewport_->style().colorBySj, .groups = viewport_->style().groups};
  }
  QApplication::setPalette(p);
  viewport_->update();
}

}  // namespace hexforge::gui
