#pragma once
// The targets family (plugin "core-targets"): target surfaces as document state
// (kernel/targets.hpp). Adding, placing and removing a target are operator runs, so each
// is an event like any other: undoable, stored (the triangles once, in the project's blob
// table), journaled (`target-add file=torus.stl`).

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/registry.hpp"
#include "hexforge/kernel/targets.hpp"

namespace hexforge::operators {

// core.target-add: the surface of parameter `file` (read by the host) becomes a target.
class TargetAdd : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.target-transform: moves a target (scale, then rotate, then translate), after its
// present placement or instead of it.
class TargetTransform : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.target-remove: the target is gone from this state on (undo brings it back).
class TargetRemove : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// The target a `target` parameter names: by name, or the only one when empty. KernelError
// prefixed with `operatorId` saying which targets there are.
const kernel::Target& namedTarget(const kernel::DocumentState& state, const std::string& name,
                                  const std::string& operatorId);

// Scale s about the origin, then rotations about x, y, z (degrees, in that order), then t.
kernel::Placement placementOf(const kernel::Vec3& translate, const kernel::Vec3& rotateDegrees, double scale);

void registerTargetOperators(kernel::Registry& registry);

}  // namespace hexforge::operators
