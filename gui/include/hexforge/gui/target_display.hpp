#pragma once
// How the viewport shows each target: shown or not, its colour and opacity. View settings
// of this window, not document state: changing them makes no event, and they are not
// stored in the project. Keyed by target id (stable across undo, redo and moves); a new
// document starts over with the defaults.

#include <cstdint>
#include <map>

#include <QColor>
#include <QObject>

namespace hexforge::gui {

struct TargetLook {
  bool shown = true;
  QColor colour{70, 150, 230};
  double opacity = 0.35;  // 0 (invisible) … 1 (opaque)
  friend bool operator==(const TargetLook&, const TargetLook&) = default;
};

class TargetDisplay : public QObject {
  Q_OBJECT

 public:
  explicit TargetDisplay(QObject* parent = nullptr) : QObject(parent) {}
  TargetLook look(std::uint32_t target) const {
    auto it = looks_.find(target);
    return it == looks_.end() ? TargetLook{} : it->second;
  }
  void setLook(std::uint32_t target, const TargetLook& look) {
    if (this->look(target) == look) return;
    looks_[target] = look;
    emit changed();
  }
  void reset() {
    if (looks_.empty()) return;
    looks_.clear();
    emit changed();
  }

 signals:
  void changed();

 private:
  std::map<std::uint32_t, TargetLook> looks_;
};

}  // namespace hexforge::gui
