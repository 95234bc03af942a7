#include <memory>

#include "conform/conform_operators.hpp"

namespace hexforge::operators {

void registerConformOperators(kernel::Registry& registry) { registry.addOperator(std::make_unique<MakeConforming>()); }

}  // namespace hexforge::operators
