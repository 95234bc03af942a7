#include "core/core_operators.hpp"

#include "conform/conform_operators.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators {

void registerCoreOperators(kernel::Registry& registry) {
  registerRefineOperators(registry);
  registerTopologyOperators(registry);
  registerConformOperators(registry);
}

}  // namespace hexforge::operators
