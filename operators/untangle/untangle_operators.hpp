#pragma once
// The untangle family (plugin "core-untangle"): core.untangle restores positive
// Jacobians after a free move or projection, or of an inverted input. The class is public
// so tests and benchmarks can run it without loading the plugin module.

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/registry.hpp"

namespace hexforge::operators {

// core.untangle: moves the free vertices (interior ones, or those inside a selected
// region) until every hex's scaled Jacobian is positive (above sj-floor), or refuses
// naming the hexes that stay inverted.
class Untangle : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

void registerUntangleOperators(kernel::Registry& registry);

}  // namespace hexforge::operators
