#include "core/core_operators.hpp"

#include <map>
#include <mutex>
#include <string>

#include "conform/conform_operators.hpp"
#include "geometry/geometry_operators.hpp"
#include "groups/group_operators.hpp"
#include "project/project_operators.hpp"
#include "refine/refine_operators.hpp"
#include "targets/target_operators.hpp"
#include "topology/topology_operators.hpp"
#include "untangle/untangle_operators.hpp"

namespace hexforge::operators {

void registerCoreOperators(kernel::Registry& registry) {
  registerRefineOperators(registry);
  registerTopologyOperators(registry);
  registerConformOperators(registry);
  registerGeometryOperators(registry);
  registerGroupOperators(registry);
  registerTargetOperators(registry);
  registerProjectOperators(registry);
  registerUntangleOperators(registry);
}

const kernel::Registry& coreRegistry(const char* version) {
  static std::mutex mutex;
  static std::map<std::string, kernel::Registry> registries;
  const std::lock_guard lock(mutex);
  auto [it, inserted] = registries.try_emplace(version);
  if (inserted) {
    it->second.beginPlugin("core", version);
    registerCoreOperators(it->second);
    it->second.commitPlugin();
  }
  return it->second;
}

}  // namespace hexforge::operators
