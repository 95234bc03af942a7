#include <memory>

#include "geometry/geometry_operators.hpp"

namespace hexforge::operators {

void registerGeometryOperators(kernel::Registry& registry) {
  registry.addOperator(std::make_unique<Fit>());
  registry.addOperator(std::make_unique<Smooth>());
  registry.addOperator(std::make_unique<Transform>());
}

}  // namespace hexforge::operators
