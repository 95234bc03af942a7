#include <memory>

#include "groups/group_operators.hpp"

namespace hexforge::operators {

void registerGroupOperators(kernel::Registry& registry) {
  registry.addOperator(std::make_unique<GroupAdd>());
  registry.addOperator(std::make_unique<GroupRemove>());
  registry.addOperator(std::make_unique<GroupRename>());
}

}  // namespace hexforge::operators
