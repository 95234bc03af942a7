#pragma once
// The main window: viewport in the centre; docks for Tools (operators and the
// generated operator panel), Selection/Inspector, Statistics and History (the
// event tree); menus File / Edit / Select / Mesh / View / Help; a toolbar with the clipping
// plane; a status bar with counts and the current hint.

#include <cstdint>
#include <map>
#include <string>

#include <QMainWindow>

class QAction;
class QLabel;
class QListWidget;
class QMenu;
class QProgressDialog;
class QSlider;
class QTimer;

namespace hexforge::gui {

class HistoryPanel;
class OperatorPanel;
class Session;
class StatisticsPanel;
class Viewport;

// The HexBox tutorials' keys, bound by operator id; an operator no plugin provides
// keeps its key, disabled.
const std::map<std::string, QString>& operatorShortcuts();

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(Session& session, QWidget* parent = nullptr);
  ~MainWindow() override;

  Viewport* viewport() const { return viewport_; }
  OperatorPanel* operatorPanel() const { return panel_; }
  HistoryPanel* historyPanel() const { return history_; }
  StatisticsPanel* statisticsPanel() const { return statistics_; }
  // The action of an operator (Mesh menu), or nullptr.
  QAction* operatorAction(const std::string& id) const;
  QAction* action(const QString& objectName) const;
  // Runs an operator as its shortcut does: it becomes the active one, and runs with the
  // panel's values when the panel shows it.
  void runOperator(const std::string& id);
  void setDarkTheme(bool dark);
  void openFile(const QString& path);  // .hexf opens, a mesh file imports
  QString statusText() const;          // the counts in the status bar
  // The status-bar counts and quality: `now` computes the quality scan here (tests);
  // otherwise (after each change, coalesced by a timer) on the background reader.
  void refreshSummary(bool now = true);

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

  Session& session_;
  Viewport* viewport_;
  OperatorPanel* panel_ = nullptr;
  QListWidget* tools_ = nullptr;
  HistoryPanel* history_ = nullptr;
  QLabel* inspector_ = nullptr;
  StatisticsPanel* statistics_ = nullptr;
  QLabel* counts_ = nullptr;
  QLabel* hint_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QSlider* clipSlider_ = nullptr;
  QTimer* summaryTimer_ = nullptr;
  std::uint64_t documentSerial_ = 0;  // a scan of a replaced document is not shown
  QProgressDialog* progress_ = nullptr;
  std::map<std::string, QAction*> operatorActions_;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QAction* redoAlt_ = nullptr;
};

}  // namespace hexforge::gui
