#pragma once
// The Target dock: the target surfaces of the state at head (name, triangle count, shown
// or not), and the edits of them. It changes targets only by running the core-targets
// operators through the Session, so each edit is one event in the History and Ctrl+Z
// undoes it: Add… (a triangle-surface file, read by the host as a file parameter),
// Remove, and Move (typed translate / rotate / scale: one core.target-transform event per
// confirmed move). How a target is shown — the Show box, its colour and opacity — is a
// view setting of the window (TargetDisplay), never an event. "Project…" hands the
// selected target to the operator panel's core.project.
//
// Feature curves: the selected target's sharp curves (at 30°, the ones the viewport draws,
// each with its colour swatch) and "Pair with selection", which runs core.feature-pair on
// the selected hex surface vertices / edges (one event; the chosen curve, or the nearest
// one); the state's pairings with their colour (their curve's), and "Unpair"
// (core.feature-unpair) for the chosen one.

#include <QColor>
#include <QString>
#include <QWidget>

#include <string>

#include "hexforge/kernel/ids.hpp"
#include "hexforge/kernel/parameters.hpp"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace hexforge::gui {

class FeatureCurveCache;
class Session;
class TargetDisplay;

class TargetsPanel : public QWidget {
  Q_OBJECT

 public:
  TargetsPanel(Session& session, TargetDisplay& display, FeatureCurveCache& curves, QWidget* parent = nullptr);

  // What the buttons do (tests call these; the buttons call them after their dialogs).
  // Adds the surface file at `path` (made absolute: the host reads it relative to the
  // working folder otherwise); `name` empty: the operator names it after the file.
  bool addFile(const QString& path, const QString& name = {});
  bool removeTarget(const std::string& name);
  bool moveTarget(const std::string& name, const kernel::Vec3& translate, const kernel::Vec3& rotate, double scale);
  // The Move button: the selected target by the typed fields; they go back to "no move"
  // once the event is made.
  bool moveByFields();
  void setShown(const std::string& name, bool shown);
  void setColour(const std::string& name, const QColor& colour);
  void setOpacity(const std::string& name, double opacity);
  void selectTarget(const std::string& name);
  std::string currentName() const;  // the selected target's, "" for none
  QTreeWidget* list() const { return list_; }
  // The typed move: translate and rotate are x, y, z (0…2), scale is index 0.
  QDoubleSpinBox* translateField(int axis) const { return translate_[axis]; }
  QDoubleSpinBox* rotateField(int axis) const { return rotate_[axis]; }
  QDoubleSpinBox* scaleField() const { return scale_; }

  // ---- feature curves ----
  // Runs core.feature-pair target=`name` curve=`curve` (-1: the nearest to the selection)
  // on the selected vertices and edges; refuses (no event) when none are selected.
  bool pairSelection(const std::string& name, std::int64_t curve);
  // The button: the selected target and the curve chosen in the list ("nearest" row: -1).
  bool pairByList();
  bool unpair(std::uint32_t feature);  // core.feature-unpair feature=N
  bool unpairSelected();               // the button: the pairing chosen in its list
  // The curve list's rows: "nearest", then one per curve ("0 closed 256"): index, closed
  // or open, points. Row r > 0 is curve r - 1.
  QTreeWidget* curveList() const { return curves_; }
  // One row per pairing of the state: "feature N", "curve C of T", vertices.
  QTreeWidget* pairingList() const { return pairings_; }
  void selectCurve(std::int64_t curve);  // -1: the "nearest" row

  static QString fileFilter();  // for the Add… dialog: OBJ, OFF, STL, PLY

 signals:
  void error(const QString& message);
  void projectRequested(const QString& target);  // the window opens core.project's panel

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void refresh();
  void refreshLooks();     // check boxes and swatches, rows kept
  void refreshControls();  // buttons, placement line and look of the selected target
  void refreshCurves();    // the selected target's curve list
  void refreshPairings();  // the state's pairings
  bool run(const char* operatorId, const kernel::Parameters& parameters);
  std::uint32_t idOf(const std::string& name) const;  // 0: none
  void resetMoveFields();

  Session& session_;
  TargetDisplay& display_;
  FeatureCurveCache& curveCache_;
  QTreeWidget* curves_ = nullptr;
  QTreeWidget* pairings_ = nullptr;
  QPushButton* pair_ = nullptr;
  QPushButton* unpair_ = nullptr;
  std::string curvesOf_;  // the target whose curves the list shows
  QTreeWidget* list_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QPushButton* project_ = nullptr;
  QPushButton* move_ = nullptr;
  QDoubleSpinBox* translate_[3] = {};
  QDoubleSpinBox* rotate_[3] = {};
  QDoubleSpinBox* scale_ = nullptr;
  QToolButton* colour_ = nullptr;
  QSlider* opacity_ = nullptr;
  QLabel* placement_ = nullptr;
  bool stale_ = true;  // the list shows an older state (refreshed when shown)
};

}  // namespace hexforge::gui
