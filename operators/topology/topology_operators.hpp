#pragma once
// The topology family (plugin "core-topology"): remove and extrude. The classes are
// public so tests and benchmarks can run them without loading the plugin module.

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/registry.hpp"

namespace hexforge::operators {

// core.remove: the selected hexes, and every hex at a selected vertex or edge.
class Remove : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.extrude: new hexes on boundary faces (one face, a concave/convex edge or corner,
// or a near-flat patch); see extrude_plan.hpp for the cases.
class Extrude : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.loop-cut: splits the sheet of hexes a selected edge crosses in two.
class LoopCut : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.pad: pillowing, a layer of hexes under boundary faces.
class Pad : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

void registerTopologyOperators(kernel::Registry& registry);

}  // namespace hexforge::operators
