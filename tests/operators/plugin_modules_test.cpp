// The operator families as the program sees them: modules loaded through the plugin host,
// registering their namespaced ids, runnable through the registry.

#include <gtest/gtest.h>

#include "hexforge/kernel/registry.hpp"
#include "hexforge/plugins/host.hpp"
#include "operator_test_support.hpp"

namespace hexforge::operators::test {
namespace {

struct Expected {
  const char* file;
  const char* plugin;
  std::vector<std::string> ids;
};

TEST(PluginModules, LoadAndRegisterTheirOperators) {
  const Expected expected[] = {
      {HEXFORGE_REFINE_MODULE, "core-refine", {"core.face-refine", "core.refine3", "core.subdivide2"}},
      {HEXFORGE_TOPOLOGY_MODULE, "core-topology", {"core.extrude", "core.loop-cut", "core.pad", "core.remove"}},
      {HEXFORGE_CONFORM_MODULE, "core-conform", {"core.make-conforming"}},
      {HEXFORGE_GEOMETRY_MODULE, "core-geometry", {"core.fit", "core.smooth", "core.transform"}},
      {HEXFORGE_GROUPS_MODULE, "core-groups", {"core.group-add", "core.group-remove", "core.group-rename"}},
      {HEXFORGE_TARGETS_MODULE, "core-targets", {"core.target-add", "core.target-remove", "core.target-transform"}},
      {HEXFORGE_PROJECT_MODULE, "core-project", {"core.feature-pair", "core.feature-unpair", "core.project"}},
      {HEXFORGE_UNTANGLE_MODULE, "core-untangle", {"core.untangle"}},
  };
  Registry registry;
  plugins::PluginHost host(registry);
  for (const auto& e : expected) host.loadFrom(e.file);
  for (const auto& s : host.skipped()) ADD_FAILURE() << s.reason;
  ASSERT_EQ(host.loaded().size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    EXPECT_EQ(host.loaded()[i].name, expected[i].plugin);
    EXPECT_EQ(host.loaded()[i].version, "0.1.0");
    EXPECT_EQ(host.loaded()[i].operatorIds, expected[i].ids);
  }
  // Run one through the registry, the way the CLI does.
  const Operator* refine = registry.find("refine3");
  ASSERT_NE(refine, nullptr);
  EXPECT_EQ(registry.pluginOf(*refine), "core-refine@0.1.0");
  Document doc = Document::withUnitCube();
  EXPECT_EQ(applyChecked(doc, *refine, {}, {}).label, "Refine 1 hex 3×3×3");
  EXPECT_EQ(doc.mesh().liveHexCount(), 27u);
}

}  // namespace
}  // namespace hexforge::operators::test
