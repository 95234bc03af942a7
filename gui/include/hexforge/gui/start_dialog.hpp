#pragma once
// The recent sessions, offered when the window starts and by File → Recent sessions…:
// one row per session (thumbnail, name, time, hexes, events, head); one click opens it.
// "New unit cube" keeps the fresh start; "Browse…" is the plain file dialog on the
// unnamed folder. Rows without a recorded hex count or thumbnail are completed by
// reading their project after the dialog is shown, one per event-loop turn, so the
// dialog appears at once.

#include <vector>

#include <QDialog>

#include "hexforge/gui/recent_sessions.hpp"

class QListWidget;
class QListWidgetItem;

namespace hexforge::gui {

class StartDialog : public QDialog {
  Q_OBJECT

 public:
  explicit StartDialog(std::vector<RecentSession> sessions, QWidget* parent = nullptr);

  QListWidget* list() const { return list_; }
  const std::vector<RecentSession>& sessions() const { return sessions_; }
  // Completes rows without counts from their files (projects up to this many bytes).
  static constexpr std::uintmax_t kReadLimitBytes = 16u << 20;

 signals:
  void openRequested(const QString& path);
  void browseRequested();
  void completed();  // every row that could be completed is

 private:
  void fill(int row);
  void completeNext(int row);

  std::vector<RecentSession> sessions_;
  QListWidget* list_;
};

}  // namespace hexforge::gui
