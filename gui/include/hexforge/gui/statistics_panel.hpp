#pragma once
// The Statistics dock: the Table-1 statistics of the state at head, computed on the
// Session's background reader, never figures of another state. When the shown figures
// are not head's (an edit, undo, another project), they are replaced by "out of date"
// and a Compute button; small meshes (autoLimit() hexes) are recomputed by themselves.
// Genus is reported as undefined, with the reason, when the kernel says so (hanging
// vertices, cracks, non-manifold faces).

#include <QWidget>

class QLabel;
class QPushButton;
class QTimer;

namespace hexforge::gui {

class Session;

class StatisticsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StatisticsPanel(Session& session, QWidget* parent = nullptr);

  // Meshes up to this many live hexes are recomputed after every change (default 50,000:
  // ~15 ms on the reader).
  std::size_t autoLimit() const { return autoLimit_; }
  void setAutoLimit(std::size_t hexes) { autoLimit_ = hexes; }
  QString text() const;  // what the panel says
  QPushButton* computeButton() const { return compute_; }

 private:
  void refresh();
  void onStateChanged();

  Session& session_;
  QLabel* state_ = nullptr;  // "out of date", "computing …"
  QLabel* figures_ = nullptr;
  QPushButton* compute_ = nullptr;
  std::size_t autoLimit_ = 50000;
  QTimer* autoCompute_ = nullptr;
};

}  // namespace hexforge::gui
