#include <memory>

#include "untangle/untangle_operators.hpp"

namespace hexforge::operators {

void registerUntangleOperators(kernel::Registry& registry) { registry.addOperator(std::make_unique<Untangle>()); }

}  // namespace hexforge::operators
