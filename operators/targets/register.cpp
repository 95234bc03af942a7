#include <memory>

#include "targets/target_operators.hpp"

namespace hexforge::operators {

void registerTargetOperators(kernel::Registry& registry) {
  registry.addOperator(std::make_unique<TargetAdd>());
  registry.addOperator(std::make_unique<TargetTransform>());
  registry.addOperator(std::make_unique<TargetRemove>());
}

}  // namespace hexforge::operators
