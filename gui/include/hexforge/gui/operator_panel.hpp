#pragma once
// The operator panel, generated from an OperatorDeclaration alone: one typed widget
// per parameter (check box, spin boxes with the declared range, a combo box for
// choices, a line edit otherwise) initialised to its default, the selection the
// operator needs, and Apply. A plugin's operator gets its controls with no GUI code.
// Values the user set are kept per operator for the session: switching to another panel
// and back (or running the operator by its key) uses them, not the defaults again.
//
// Live preview ("Preview while editing", on by default): every change of a field shows
// the operator's result on the *selected* elements (not the hovered one, which changes
// as the mouse goes to the panel) through OperatorRunner::schedulePreview; Apply then
// confirms that preview as the one event. Work the worker would get (the async
// threshold) is not previewed: Apply runs it. Changing the selection or the operator,
// unchecking the box, or any other edit cancels the preview (bit for bit).

#include <map>
#include <string>

#include <QWidget>

#include "hexforge/kernel/operator.hpp"

class QCheckBox;
class QFormLayout;
class QLabel;
class QPushButton;

namespace hexforge::gui {

class Session;

class OperatorPanel : public QWidget {
  Q_OBJECT

 public:
  explicit OperatorPanel(Session& session, QWidget* parent = nullptr);

  // Shows the controls of `op` (nullptr: none).
  void setOperator(const kernel::Operator* op);
  const kernel::Operator* currentOperator() const { return op_; }
  // The values in the widgets, as the operator's parameters.
  kernel::Parameters parameters() const;
  // What `op` runs with: the values last shown in its panel this session, else its defaults.
  kernel::Parameters parametersFor(const kernel::Operator& op) const;
  // Sets one field of the shown operator (the Target dock fills in core.project's target);
  // false when it has no such parameter or the value does not fit its widget. No preview
  // runs for it: the user looks at the panel and presses Apply.
  bool setParameter(const std::string& name, const kernel::ParamValue& value);
  // The widget of one parameter (its objectName is "param:<name>"), for tests.
  QWidget* parameterWidget(const std::string& name) const;
  QPushButton* applyButton() const { return apply_; }
  QCheckBox* previewBox() const { return previewBox_; }
  // Whether the open preview is this panel's.
  bool previewing() const;

 private:
  void rebuild();
  void applyClicked();
  void refreshNeeds();
  void remember();  // the widgets' values, as those of the shown operator
  void fieldChanged();
  void cancelOwnPreview();
  void refreshPreviewNote();

  std::map<std::string, kernel::Parameters> remembered_;  // by operator id
  Session& session_;
  const kernel::Operator* op_ = nullptr;
  QLabel* title_;
  QLabel* description_;
  QLabel* needs_;
  QWidget* form_;
  QFormLayout* formLayout_;
  QPushButton* apply_;
  QCheckBox* previewBox_;
  QLabel* previewNote_;
};

}  // namespace hexforge::gui
