#include <memory>

#include "refine/refine_operators.hpp"

namespace hexforge::operators {

void registerRefineOperators(kernel::Registry& registry) {
  registry.addOperator(std::make_unique<Subdivide2>());
  registry.addOperator(std::make_unique<Refine3>());
  registry.addOperator(std::make_unique<FaceRefine>());
}

}  // namespace hexforge::operators
