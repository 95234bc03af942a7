// Every example journal (examples/journals/*.hexj) runs from the unit cube and builds
// the model it describes: its statistics are asserted here, exactly. A journal added
// without an entry below fails, and so does an entry without its journal.

#include <gtest/gtest.h>

#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

struct Expected {
  std::optional<int> hexes, vertices;
  int genus, components, cavities, hanging, boundaryFaces;  // boundaryFaces -1: not known yet
  std::optional<std::vector<int>> edgeValences;
  // Extrude, refine and remove on the cube's lattice keep perfect hexes; transitions do not.
  double sjMinAbove = 0.99;
};

const std::map<std::string, Expected>& expected() {
  static const std::map<std::string, Expected> table = {
      {"ring.hexj", {16, 48, 1, 1, 0, 0, 48, {{1, 2, 3, 4}}}},
      {"tic-tac-toe.hexj", {228, 400, 5, 1, 0, 0, 320, {{1, 2, 3, 4}}}},
      {"cavity.hexj", {26, 64, -1, 1, 1, 0, 60, {{1, 2, 3, 4}}}},  // genus 1 - chi: -1 for one cavity
      {"components.hexj", {12, 64, -3, 4, 0, 0, 56, {{1, 2}}}},     // four boxes: chi 4
      {"valence3-corner.hexj", {3, 16, 0, 1, 0, 0, 14, {{1, 2, 3}}}},
      // 27 refined + 3 face (13) + 3 edge (5) transitions + the far corner child.
      {"refine-conform.hexj", {82, 125, 0, 1, 0, 0, 66, {{1, 2, 3, 4, 5}}, 0.49}},  // min SJ 0.5
  };
  return table;
}

fs::path journals() { return HEXFORGE_EXAMPLE_JOURNALS_DIR; }

TEST(ExampleJournals, EveryJournalHasExpectedStatistics) {
  std::size_t found = 0;
  for (const auto& entry : fs::directory_iterator(journals())) {
    if (entry.path().extension() != ".hexj") continue;
    ++found;
    EXPECT_TRUE(expected().count(entry.path().filename().string())) << entry.path() << " has no expected statistics";
  }
  for (const auto& [name, e] : expected()) EXPECT_TRUE(fs::exists(journals() / name)) << name;
  EXPECT_EQ(found, expected().size());
}

class ExampleJournal : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleJournal, RunsAndMeetsItsStatistics) {
  const Expected& want = expected().at(GetParam());
  const CommandResult r = hexforge("run '" + (journals() / GetParam()).string() + "' --stats --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto s = nlohmann::json::parse(r.out)["statistics"];
  if (want.hexes) {
    EXPECT_EQ(s["H"], *want.hexes);
  }
  if (want.vertices) {
    EXPECT_EQ(s["V"], *want.vertices);
  }
  EXPECT_EQ(s["genus"], want.genus);
  EXPECT_EQ(s["components"], want.components);
  EXPECT_EQ(s["cavities"], want.cavities);
  EXPECT_EQ(s["hanging_vertices"], want.hanging);
  if (want.boundaryFaces >= 0) {
    EXPECT_EQ(s["boundary_faces"], want.boundaryFaces);
  }
  if (want.edgeValences) {
    EXPECT_EQ(s["edge_valences"], nlohmann::json(*want.edgeValences));
  }
  EXPECT_EQ(s["inverted_hexes"], 0);
  EXPECT_EQ(s["nonmanifold_faces"], 0);
  EXPECT_GT(s["sj"]["min"].get<double>(), want.sjMinAbove);
}

std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const auto& [name, e] : expected()) out.push_back(name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleJournal, ::testing::ValuesIn(names()),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.size() - 5);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
