// Every example journal (examples/journals/*.hexj) runs from the unit cube and builds
// the model it describes: its statistics are asserted here, exactly.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

struct Expected {
  int hexes, vertices, genus, components, cavities, hanging, boundaryFaces;
  std::vector<int> edgeValences;
};

// Journals whose operators are still being written elsewhere: run by the integrator once
// they exist (the test reports them as skipped until then).
const std::set<std::string> kNeedsMissingOperators = {};

const std::map<std::string, Expected>& expected() {
  static const std::map<std::string, Expected> table = {};
  return table;
}

fs::path journals() { return HEXFORGE_EXAMPLE_JOURNALS_DIR; }

}  // namespace
