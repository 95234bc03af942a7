#include <memory>

#include "topology/topology_operators.hpp"

namespace hexforge::operators {

void registerTopologyOperators(kernel::Registry& registry) {
  registry.addOperator(std::make_unique<Extrude>());
  registry.addOperator(std::make_unique<LoopCut>());
  registry.addOperator(std::make_unique<Pad>());
  registry.addOperator(std::make_unique<Remove>());
}

}  // namespace hexforge::operators
