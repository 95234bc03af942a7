// The search path: its order, duplicates, HEXFORGE_PLUGIN_PATH parsing, file names.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "fixture_paths.hpp"
#include "hexforge/plugins/host.hpp"
#include "hexforge/plugins/search_path.hpp"

namespace hexforge::test {
namespace {

namespace fs = std::filesystem;
using plugins::pluginSearchPath;

TEST(SearchPath, OrderIsExecutableThenPrefixThenVariable) {
  const auto path = pluginSearchPath("/opt/hf/bin/hexforge", "/usr/local/lib/hexforge/plugins", "/x:/y/");
  ASSERT_GE(path.size(), 5u);
  EXPECT_EQ(path[0], fs::path("/opt/hf/bin"));
  EXPECT_EQ(path[1], fs::path("/opt/hf/lib/hexforge/plugins"));
  EXPECT_EQ(path[path.size() - 3], fs::path("/usr/local/lib/hexforge/plugins"));
  EXPECT_EQ(path[path.size() - 2], fs::path("/x"));
  EXPECT_EQ(path[path.size() - 1], fs::path("/y"));
}

TEST(SearchPath, EmptyEntriesAndRepeatsAreDropped) {
  const auto path = pluginSearchPath({}, {}, ":/a::/b/../a:/c:");
  EXPECT_EQ(path, (std::vector<fs::path>{"/a", "/c"}));
}

TEST(SearchPath, RelativeEntriesBecomeAbsolute) {
  const auto path = pluginSearchPath({}, {}, "plugins");
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0], (fs::current_path() / "plugins").lexically_normal());
}

TEST(SearchPath, PluginFileNames) {
  EXPECT_TRUE(plugins::isPluginFileName("hexforge-plugin-core.so"));
  EXPECT_FALSE(plugins::isPluginFileName("hexforge-plugin-.so"));
  EXPECT_FALSE(plugins::isPluginFileName("libhexforge-plugin-core.so"));
  EXPECT_FALSE(plugins::isPluginFileName("hexforge-plugin-core.so.1"));
  EXPECT_FALSE(plugins::isPluginFileName("hexforge-plugin-core.dll"));
  EXPECT_EQ(plugins::pluginNameFromFileName("hexforge-plugin-acme.so"), "acme");
  EXPECT_EQ(plugins::pluginNameFromFileName("mine.so"), "mine");
}

// The host's own search path and loadDefault(), through the environment.
class PluginPathVariable : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* v = std::getenv("HEXFORGE_PLUGIN_PATH")) saved = v, hadValue = true;
  }
  void TearDown() override {
    if (hadValue) setenv("HEXFORGE_PLUGIN_PATH", saved.c_str(), 1);
    else unsetenv("HEXFORGE_PLUGIN_PATH");
  }
  std::string saved;
  bool hadValue = false;
};

TEST_F(PluginPathVariable, HostSearchPathStartsNextToTheExecutableAndEndsWithTheVariable) {
  const fs::path missing = fs::temp_directory_path() / "hexforge-no-such-plugin-dir";
  setenv("HEXFORGE_PLUGIN_PATH", (fixtureDir().string() + ":" + missing.string()).c_str(), 1);
  kernel::Registry registry;
  plugins::PluginHost host(registry);
  const auto path = host.searchPath();
  ASSERT_GE(path.size(), 4u);
  EXPECT_EQ(path[0], plugins::currentExecutable().parent_path());
  EXPECT_EQ(path[path.size() - 2], fixtureDir());
  EXPECT_EQ(path[path.size() - 1], missing);
}

TEST_F(PluginPathVariable, LoadDefaultLoadsFilesNamedInTheVariableAndReportsMissingEntries) {
  const fs::path missing = fs::temp_directory_path() / "hexforge-no-such-plugin-dir";
  setenv("HEXFORGE_PLUGIN_PATH", (fixturePlugin("basic").string() + ":" + missing.string()).c_str(), 1);
  kernel::Registry registry;
  plugins::PluginHost host(registry);
  host.loadDefault();
  bool basic = false;
  for (const auto& l : host.loaded()) basic |= l.name == "fixture-basic" && l.path == fixturePlugin("basic");
  EXPECT_TRUE(basic);
  bool reported = false;
  for (const auto& s : host.skipped()) reported |= s.path == missing;
  EXPECT_TRUE(reported);
}

}  // namespace
}  // namespace hexforge::test
