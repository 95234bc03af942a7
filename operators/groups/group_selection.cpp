#include "groups/group_selection.hpp"

#include "common/labels.hpp"
#include "common/sorted_unique.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/groups.hpp"
#include "hexforge/kernel/operator.hpp"

namespace hexforge::operators {

using namespace kernel;

GroupMembers groupMembers(const Selection& s, const std::string& operatorId) {
  const int kinds = !s.hexes.empty() + !s.faces.empty() + !s.vertices.empty();
  if (!s.edges.empty())
    throw KernelError(operatorId + ": groups hold hexes, boundary faces or vertices, not edges; select the faces or "
                                   "vertices along them instead");
  if (kinds > 1)
    throw KernelError(operatorId + ": a group holds one kind of element, and the selection has " +
                      describeSelectionKinds((s.hexes.empty() ? 0u : unsigned(kSelectHexes)) |
                                             (s.faces.empty() ? 0u : unsigned(kSelectBoundaryFaces)) |
                                             (s.vertices.empty() ? 0u : unsigned(kSelectVertices))) +
                      "; select one kind");
  GroupMembers m;
  if (!s.hexes.empty()) {
    m.kind = GroupKind::Hexes;
    m.elements.assign(s.hexes.begin(), s.hexes.end());
  } else if (!s.faces.empty()) {
    m.kind = GroupKind::Faces;
    for (FaceRef f : s.faces) m.elements.push_back(groupElement(f));
  } else {
    m.kind = GroupKind::Vertices;
    m.elements.assign(s.vertices.begin(), s.vertices.end());
  }
  m.elements = sortedUnique(std::move(m.elements));
  return m;
}

const Group& namedGroup(const DocumentState& state, const std::string& name, const std::string& operatorId) {
  if (const Group* g = state.findGroup(name)) return *g;
  std::string names;
  for (const Group& g : state.groups()) names += (names.empty() ? "" : ", ") + g.name;
  throw KernelError(operatorId + ": there is no group '" + name + "' (" +
                    (names.empty() ? std::string("the model has no groups yet") : "groups: " + names) + ")");
}

std::string countMembers(std::size_t n, GroupKind kind) {
  switch (kind) {
    case GroupKind::Hexes: return count(n, "hex", "hexes");
    case GroupKind::Faces: return count(n, "face", "faces");
    case GroupKind::Vertices: return count(n, "vertex", "vertices");
  }
  return count(n, "element", "elements");
}

}  // namespace hexforge::operators
