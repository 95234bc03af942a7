#include "groups/group_operators.hpp"
#include "groups/group_selection.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/groups.hpp"

namespace hexforge::operators {

using namespace kernel;

const OperatorDeclaration& GroupRename::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.group-rename",
      .label = "Rename group",
      .description = "Gives the named group a new name; its members and its place among the groups stay.",
      .parameters = {{.name = "name", .type = ParamType::String, .defaultValue = std::string(), .help = "the group"},
                     {.name = "to", .type = ParamType::String, .defaultValue = std::string(), .help = "its new name"}},
  };
  return d;
}

OperatorResult GroupRename::run(const OperatorInput& input, Transaction& tx) const {
  const std::string& id = declaration().id;
  const Group group = namedGroup(tx.state(), std::get<std::string>(input.parameters.at("name")), id);
  const std::string to = std::get<std::string>(input.parameters.at("to"));
  if (to == group.name) return {"Group " + to + " keeps its name"};
  try {
    renameGroup(tx, group.id, to);
  } catch (const KernelError& e) {
    throw KernelError(id + ": " + e.what());
  }
  return {"Rename group " + group.name + " to " + to};
}

std::optional<WorkEstimate> GroupRename::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
