#include "common/labels.hpp"
#include "groups/group_operators.hpp"
#include "groups/group_selection.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/groups.hpp"

namespace hexforge::operators {

using namespace kernel;

const OperatorDeclaration& GroupAdd::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.group-add",
      .label = "Add to group",
      .description =
          "Adds the selection to the named group: hexes to an element block, boundary faces to a side set, vertices to "
          "a node set. A group that does not exist yet is made, of the selection's kind. Groups follow later edits: "
          "a refined hex's children, a split face's sub-faces and an extrusion's cap inherit them.",
      .parameters = {{.name = "name",
                      .type = ParamType::String,
                      .defaultValue = std::string(),
                      .help = "the group: letters, digits, '_', '-', '.', starting with a letter or '_'"}},
      .accepts = kSelectHexes | kSelectBoundaryFaces | kSelectVertices,
      .selectionRequired = true,
  };
  return d;
}

OperatorResult GroupAdd::run(const OperatorInput& input, Transaction& tx) const {
  const std::string& id = declaration().id;
  const std::string name = std::get<std::string>(input.parameters.at("name"));
  const GroupMembers members = groupMembers(input.selection, id);
  const Group* group = tx.state().findGroup(name);
  if (group && group->kind != members.kind)
    throw KernelError(id + ": group '" + name + "' holds " + toString(group->kind) + ", not " + toString(members.kind) +
                      "; add the selection to a group of " + toString(members.kind) + " (a new name makes one)");
  if (!group && !groupNameProblem(name).empty()) throw KernelError(id + ": " + groupNameProblem(name));
  const SetId set = group ? group->id : createGroup(tx, name, members.kind);
  std::size_t added = 0;
  for (std::uint32_t e : members.elements)
    if (!tx.state().contains(set, e)) {
      tx.addToSet(set, e);
      ++added;
    }
  if (group && added == 0) return {"Group " + name + ": the selection is in it already"};
  return {std::string(group ? "Group " : "New group ") + name + ": +" + countMembers(added, members.kind)};
}

std::optional<WorkEstimate> GroupAdd::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
