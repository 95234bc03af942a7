#include "hexforge/gui/selection_model.hpp"

#include <algorithm>

#include "hexforge/gui/face_loop.hpp"

namespace hexforge::gui {

using namespace hexforge::kernel;

PickKind pickKindFor(const OperatorDeclaration& d) {
  if (d.accepts & (kSelectBoundaryFaces | kSelectFaces)) return PickKind::Face;
  if (d.accepts & kSelectHexes) return PickKind::Hex;
  if (d.accepts & kSelectEdges) return PickKind::Edge;
  if (d.accepts & kSelectVertices) return PickKind::Vertex;
  return PickKind::Face;
}

namespace {

template <class T>
bool toggleIn(std::vector<T>& v, const T& x) {
  if (auto it = std::find(v.begin(), v.end(), x); it != v.end()) {
    v.erase(it);
    return false;
  }
  v.push_back(x);
  return true;
}

template <class T>
void addTo(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

std::pair<VertexId, VertexId> edgeOf(const spatial::SurfaceHit& hit) {
  return {std::min(hit.edge.first, hit.edge.second), std::max(hit.edge.first, hit.edge.second)};
}

}  // namespace

void SelectionModel::setSelection(Selection selection) {
  selection_ = std::move(selection);
  emit selectionChanged();
}

void SelectionModel::toggle(const spatial::SurfaceHit& hit, PickKind kind) {
  Selection s = selection_;
  switch (kind) {
    case PickKind::Face: toggleIn(s.faces, hit.face); break;
    case PickKind::Hex: toggleIn(s.hexes, hit.face.hex); break;
    case PickKind::Edge: toggleIn(s.edges, edgeOf(hit)); break;
    case PickKind::Vertex: toggleIn(s.vertices, hit.vertex); break;
  }
  setSelection(std::move(s));
}

void SelectionModel::select(const spatial::SurfaceHit& hit, PickKind kind) {
  selection_ = {};
  toggle(hit, kind);
}

void SelectionModel::selectFaceLoop(const Mesh& mesh, const spatial::SurfaceHit& hit, bool add,
                                    const std::function<bool(FaceRef)>& surface) {
  const FaceLoop loop = faceLoop(mesh, hit.face, hit.edge.first, hit.edge.second, surface);
  Selection s = add ? selection_ : Selection{};
  for (const FaceRef& f : loop.faces) addTo(s.faces, f);
  for (VertexId v : loop.vertices) addTo(s.vertices, v);
  setSelection(std::move(s));
}

void SelectionModel::setHover(std::optional<spatial::SurfaceHit> hit) {
  const bool same = hit.has_value() == hover_.has_value() &&
                    (!hit || (hit->slot == hover_->slot && hit->edge == hover_->edge && hit->vertex == hover_->vertex));
  hover_ = std::move(hit);
  if (!same) emit hoverChanged();
}

void SelectionModel::setActiveOperator(const Operator* op) {
  active_ = op;
  emit activeOperatorChanged();
}

Selection SelectionModel::selectionFor(const OperatorDeclaration& d, bool withHover) const {
  Selection s;
  if (d.accepts & kSelectHexes) {
    s.hexes = selection_.hexes;
    // Faces picked for another operator name their hexes when this one wants hexes.
    if (!(d.accepts & (kSelectFaces | kSelectBoundaryFaces)))
      for (const auto& f : selection_.faces) addTo(s.hexes, f.hex);
  }
  if (d.accepts & (kSelectFaces | kSelectBoundaryFaces)) s.faces = selection_.faces;
  if (d.accepts & kSelectEdges) s.edges = selection_.edges;
  if (d.accepts & kSelectVertices) s.vertices = selection_.vertices;
  if (withHover && s.empty() && hover_ && d.accepts != kSelectNothing) {
    switch (pickKindFor(d)) {
      case PickKind::Face: s.faces = {hover_->face}; break;
      case PickKind::Hex: s.hexes = {hover_->face.hex}; break;
      case PickKind::Edge: s.edges = {edgeOf(*hover_)}; break;
      case PickKind::Vertex: s.vertices = {hover_->vertex}; break;
    }
  }
  return s;
}

}  // namespace hexforge::gui
