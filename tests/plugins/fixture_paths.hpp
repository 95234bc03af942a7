#pragma once
// Where the fixture plugins of tests/plugins/fixtures are built.

#include <filesystem>
#include <string>

namespace hexforge::test {

inline std::filesystem::path fixtureDir() { return HEXFORGE_FIXTURE_PLUGIN_DIR; }
inline std::filesystem::path fixturePlugin(const std::string& name) {
  return fixtureDir() / ("hexforge-plugin-fixture-" + name + ".so");
}

}  // namespace hexforge::test
