#pragma once
// The groups family (plugin "core-groups"): named element blocks, side sets and node
// sets as document state (kernel/groups.hpp). Each change of a group is an operator run,
// so it is an event like any other: undoable, stored, journaled (`group-add name=inlet
// faces=3:1`), and the GUI's Groups dock runs them as it runs any operator.

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/registry.hpp"

namespace hexforge::operators {

// core.group-add: the selection joins group `name`, which is made (of the selection's
// kind) when there is none.
class GroupAdd : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.group-remove: the selection leaves group `name`; with nothing selected, the group
// is deleted.
class GroupRemove : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.group-rename: group `name` is called `to` from now on.
class GroupRename : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

void registerGroupOperators(kernel::Registry& registry);

}  // namespace hexforge::operators
