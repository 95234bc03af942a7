#include "common/labels.hpp"
#include "groups/group_operators.hpp"
#include "groups/group_selection.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/groups.hpp"

namespace hexforge::operators {

using namespace kernel;

const OperatorDeclaration& GroupRemove::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.group-remove",
      .label = "Remove from group",
      .description =
          "Takes the selection out of the named group; with nothing selected, deletes the group (its elements stay "
          "in the mesh).",
      .parameters = {{.name = "name", .type = ParamType::String, .defaultValue = std::string(), .help = "the group"}},
      .accepts = kSelectHexes | kSelectBoundaryFaces | kSelectVertices,
  };
  return d;
}

OperatorResult GroupRemove::run(const OperatorInput& input, Transaction& tx) const {
  const std::string& id = declaration().id;
  const Group group = namedGroup(tx.state(), std::get<std::string>(input.parameters.at("name")), id);
  if (input.selection.empty()) {
    deleteGroup(tx, group.id);
    return {"Delete group " + group.name};
  }
  const GroupMembers members = groupMembers(input.selection, id);
  if (members.kind != group.kind)
    throw KernelError(id + ": group '" + group.name + "' holds " + toString(group.kind) + ", and the selection is " +
                      toString(members.kind));
  std::size_t removed = 0;
  for (std::uint32_t e : members.elements)
    if (tx.state().contains(group.id, e)) {
      tx.removeFromSet(group.id, e);
      ++removed;
    }
  if (removed == 0) return {"Group " + group.name + ": none of the selection is in it"};
  return {"Group " + group.name + ": −" + countMembers(removed, group.kind)};
}

std::optional<WorkEstimate> GroupRemove::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
