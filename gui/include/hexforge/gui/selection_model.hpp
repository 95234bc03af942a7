#pragma once
// What the user has selected, what is under the cursor, and the active operator (which
// decides what a click picks): one model the viewport, the panels and the tools share.
// Split from the Session (which owns it, keeps the Scene's highlight in step and forwards
// its signals) so that a modal tool or a panel can read "what would this act on" without
// going through the document, project or worker code.
//
// The selection names elements of head's state. A preview does not change it (the
// Session only hides what a preview killed from the highlight); a committed change keeps
// what is still live (kernel::liveSubset).

#include <functional>
#include <optional>

#include <QObject>

#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/operator.hpp"
#include "hexforge/spatial/surface_bvh.hpp"

namespace hexforge::gui {

// What a click on the hovered element selects, from the operator's accepted kinds.
enum class PickKind { Face, Hex, Edge, Vertex };
PickKind pickKindFor(const kernel::OperatorDeclaration& declaration);

class SelectionModel : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  const kernel::Selection& selection() const { return selection_; }
  void setSelection(kernel::Selection selection);
  void clear() { setSelection({}); }
  // Adds or (when present) removes one element; `kind` says which part of the hit.
  void toggle(const spatial::SurfaceHit& hit, PickKind kind);
  void select(const spatial::SurfaceHit& hit, PickKind kind);  // replaces the selection
  // The face loop across the hit's edge (faceLoop(), face_loop.hpp: on the faces
  // `surface` says are shown) and its vertices: replaces the selection, or is added to it.
  void selectFaceLoop(const kernel::Mesh& mesh, const spatial::SurfaceHit& hit, bool add,
                      const std::function<bool(kernel::FaceRef)>& surface = {});

  const std::optional<spatial::SurfaceHit>& hover() const { return hover_; }
  void setHover(std::optional<spatial::SurfaceHit> hit);  // hoverChanged only when it changed

  // The operator whose panel is shown; decides what clicks select.
  const kernel::Operator* activeOperator() const { return active_; }
  void setActiveOperator(const kernel::Operator* op);
  // What a click picks: the kind chosen in Select → Pick, else what the active operator
  // wants (faces when there is none).
  PickKind pickKind() const {
    if (pickOverride_) return *pickOverride_;
    return active_ ? pickKindFor(active_->declaration()) : PickKind::Face;
  }
  void setPickOverride(std::optional<PickKind> kind) {
    pickOverride_ = kind;
    emit activeOperatorChanged();  // what clicks pick changed: the hover highlight too
  }
  std::optional<PickKind> pickOverride() const { return pickOverride_; }

  // What an operator with this declaration acts on: the selected elements of the kinds it
  // accepts (selected faces become their hexes for one that wants hexes but not faces)
  // or, when that is empty and `withHover`, the hovered element as it wants it (context
  // picking).
  kernel::Selection selectionFor(const kernel::OperatorDeclaration& declaration, bool withHover = true) const;

  // For the Session's catch-up after a change, which notifies in its own order: no signal.
  void replaceQuietly(kernel::Selection selection) { selection_ = std::move(selection); }
  void resetHoverQuietly() { hover_.reset(); }

 signals:
  void selectionChanged();
  void hoverChanged();
  void activeOperatorChanged();

 private:
  kernel::Selection selection_;
  std::optional<spatial::SurfaceHit> hover_;
  const kernel::Operator* active_ = nullptr;
  std::optional<PickKind> pickOverride_;
};

}  // namespace hexforge::gui
