#pragma once
// The conforming family (plugin "core-conform"): make-conforming. The class is public so
// tests and benchmarks can run it without loading the plugin module.

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/registry.hpp"

namespace hexforge::operators {

// core.make-conforming: transition templates (and, where none fits, 3×3×3 refinement)
// around every refinement since the last pass, until no vertex hangs.
class MakeConforming : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
};

void registerConformOperators(kernel::Registry& registry);

}  // namespace hexforge::operators
