#pragma once
// The main window: viewport in the centre; docks for Tools (operators and the
// generated operator panel), Selection/Inspector, Statistics (tabbed with Groups and
// Targets) and History (the event tree); menus File / Edit / Select / Mesh / View / Help; a toolbar with the clipping
// plane; a status bar with counts and the current hint.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <QMainWindow>

#include "hexforge/kernel/registry.hpp"

class QAction;
class QDockWidget;
class QLabel;
class QListWidget;
class QMenu;
class QProgressDialog;
class QSlider;
class QTimer;

namespace hexforge::gui {

class ElidedLabel;
class GroupsPanel;
class HistoryPanel;
class OperatorPanel;
class Session;
class StatisticsPanel;
class TargetsPanel;
class Viewport;

// Operator id -> the key the window binds to it: each operator's declared shortcut
// (OperatorDeclaration::shortcut), the first by id when two claim one key; `conflicts`
// gets a line per key left unbound for an operator. The window's own modal-tool and pick
// keys (reservedKeys()) are never given to an operator: they are the window's, as in
// Blender (a plugin asking for G is reported, not bound).
std::map<std::string, QString> operatorShortcuts(const kernel::Registry& registry, std::vector<std::string>* conflicts = nullptr);
// Key -> what the window binds it to (G grab, R rotate, S scale, 0…4 pick kinds).
const std::map<QString, QString>& reservedKeys();

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(Session& session, QWidget* parent = nullptr);
  ~MainWindow() override;

  Viewport* viewport() const { return viewport_; }
  OperatorPanel* operatorPanel() const { return panel_; }
  HistoryPanel* historyPanel() const { return history_; }
  StatisticsPanel* statisticsPanel() const { return statistics_; }
  GroupsPanel* groupsPanel() const { return groups_; }
  TargetsPanel* targetsPanel() const { return targets_; }
  // The action of an operator (Mesh menu), or nullptr.
  QAction* operatorAction(const std::string& id) const;
  QAction* action(const QString& objectName) const;
  // Runs an operator as its shortcut does: it becomes the active one, and runs with the
  // panel's values when the panel shows it.
  void runOperator(const std::string& id);
  // G / R / S: the modal transform tool on the selection or what is hovered.
  void startTransform(int kind);  // TransformKind
  // Chooses the operator in Tools (it becomes the active one) and brings its panel to
  // front; false, with a status message, when no plugin provides it.
  bool showOperatorPanel(const std::string& id);
  void setDarkTheme(bool dark);
  void openFile(const QString& path);  // .hexf opens, a mesh file imports
  QString statusText() const;          // the counts in the status bar
  // The status-bar counts and quality: `now` computes the quality scan here (tests);
  // otherwise (after each change, coalesced by a timer) on the background reader.
  void refreshSummary(bool now = true);
  // The recent sessions (StartDialog). `atStart`: only when there is one to offer.
  void showRecentSessions(bool atStart = false);
  // Status-bar message, beside the counts (never over them); elided to its room.
  void showStatus(const QString& text, int milliseconds);
  // Help → Shortcuts as rows (keys, what): every action with a shortcut, by menu, then the
  // viewport's gestures — generated from the bound actions, so it cannot drift.
  std::vector<std::pair<QString, QString>> shortcutRows() const;

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  bool event(QEvent* event) override;

 private:
  void buildActions();
  void buildDocks();
  void buildMenus();
  void refreshHistory();
  void refreshInspector();
  void refreshActions();
  void addRecent(const QString& path);
  void refreshRecentMenu();
  void showShortcuts();
  void showError(const QString& text);
  void onBusy(bool busy);
  void recordSession();  // the head's hex count and a thumbnail, for the recent sessions
  void moveClip(int steps);  // [ and ]: the slider by steps of 5%
  void refreshClipValue();
  // Docks keep the share of the window the user gave them: a smaller window shrinks them,
  // a larger one gives their room back (Qt would give it all to the viewport).
  void rememberDockProportions();
  void restoreDockProportions();

  Session& session_;
  Viewport* viewport_;
  OperatorPanel* panel_ = nullptr;
  QListWidget* tools_ = nullptr;
  HistoryPanel* history_ = nullptr;
  QLabel* inspector_ = nullptr;
  StatisticsPanel* statistics_ = nullptr;
  GroupsPanel* groups_ = nullptr;
  TargetsPanel* targets_ = nullptr;
  QLabel* counts_ = nullptr;
  ElidedLabel* hint_ = nullptr;
  ElidedLabel* message_ = nullptr;
  QTimer* messageTimer_ = nullptr;
  QLabel* clipValue_ = nullptr;
  QDockWidget* toolsDock_ = nullptr;
  std::vector<QDockWidget*> rightDocks_;  // inspector, statistics (tabbed with groups), history (top to bottom)
  double toolsShare_ = 270.0 / 1200, rightShare_ = 250.0 / 1200;  // of the window's width
  // Relative; at the default size the Statistics dock shows its eleven lines whole (its
  // figures scroll when it is given less) and the inspector the hover's eight.
  std::vector<double> rightHeights_ = {170, 220, 290};
  QTimer* dockTimer_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QSlider* clipSlider_ = nullptr;
  QTimer* summaryTimer_ = nullptr;
  std::uint64_t documentSerial_ = 0;  // a scan of a replaced document is not shown
  QProgressDialog* progress_ = nullptr;
  std::map<std::string, QAction*> operatorActions_;
  std::map<std::string, QString> shortcuts_;  // operator id -> bound key
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QAction* redoAlt_ = nullptr;
};

}  // namespace hexforge::gui
