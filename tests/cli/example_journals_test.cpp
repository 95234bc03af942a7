// Every example journal (examples/journals/*.hexj) runs from the unit cube and builds
// the model it describes: its statistics are asserted here, exactly. A journal added
// without an entry below fails, and so does an entry without its journal. A journal that
// rebuilds one of the HexBox paper's models (tests/data/hexbox-models) is also compared
// with that file's statistics: every count equal, the scaled Jacobian within
// kModelSjTolerance.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

struct Expected {
  std::optional<int> hexes, vertices;
  int genus, components, cavities, hanging, boundaryFaces;  // boundaryFaces -1: not known yet
  std::optional<std::vector<int>> edgeValences;
  // Extrude, refine and remove on the cube's lattice keep perfect hexes; transitions and
  // moved vertices do not.
  double sjMinAbove = 0.99;
  const char* model = nullptr;  // the paper's model (in tests/data/hexbox-models) it rebuilds
};

// The Fig. 2 prism journals put every vertex on the model's coordinates bit for bit, but
// their hexes list their corners from other starting corners than the file's, so the
// scaled Jacobians may differ by rounding, not more.
constexpr double kModelSjTolerance = 1e-9;

// The statistics a rebuilt model must share with the file, exactly.
const char* const kModelCounts[] = {"V", "H", "E", "F", "boundary_faces", "boundary_components", "components",
                                    "cavities", "genus", "euler_characteristic", "blocks", "singular_vertices",
                                    "singular_edges", "singular_boundary_edges", "edge_valences",
                                    "hanging_vertices", "inverted_hexes", "nonmanifold_faces"};

// The vertex positions of a MEDIT .mesh file, sorted.
std::vector<std::array<double, 3>> sortedVertices(const fs::path& file) {
  std::ifstream in(file);
  std::string word;
  while (in >> word && word != "Vertices") {
  }
  std::size_t n = 0;
  in >> n;
  std::vector<std::array<double, 3>> out(n);
  int ref;
  for (auto& p : out) in >> p[0] >> p[1] >> p[2] >> ref;
  EXPECT_TRUE(in) << "cannot read the vertices of " << file;
  std::sort(out.begin(), out.end());
  return out;
}

const std::map<std::string, Expected>& expected() {
  static const std::map<std::string, Expected> table = {
      {"ring.hexj", {16, 48, 1, 1, 0, 0, 48, {{1, 2, 3, 4}}}},
      {"tic-tac-toe.hexj", {228, 400, 5, 1, 0, 0, 320, {{1, 2, 3, 4}}}},
      {"cavity.hexj", {26, 64, -1, 1, 1, 0, 60, {{1, 2, 3, 4}}}},  // genus 1 - chi: -1 for one cavity
      {"components.hexj", {12, 64, -3, 4, 0, 0, 56, {{1, 2}}}},     // four boxes: chi 4
      // The HexBox paper's Fig. 2 prisms: k hexes around one interior edge of valence k.
      {"valence3-prism.hexj", {3, 14, 0, 1, 0, 0, 12, {{1, 2, 3}}, 0.80, "val3.mesh"}},    // SJ min 0.8031
      {"valence5-prism.hexj", {5, 22, 0, 1, 0, 0, 20, {{1, 2, 5}}, 0.88, "val5.mesh"}},    // SJ min 0.8802
      {"valence11-prism.hexj", {11, 46, 0, 1, 0, 0, 44, {{1, 2, 11}}, 0.28, "val11.mesh"}},  // SJ min 0.2817
      // 27 refined + 3 face (13) + 3 edge (5) transitions + the far corner child.
      {"refine-conform.hexj", {82, 125, 0, 1, 0, 0, 66, {{1, 2, 3, 4, 5}}, 0.49}},  // min SJ 0.5
      // 9³ hexes padded (+486) and projected onto examples/targets/sphere.obj: min SJ 0.526.
      {"sphere.hexj", {1215, 1488, 0, 1, 0, 0, 486, {{2, 3, 4}}, 0.5}},
      // A 16-sector ring padded and projected onto the paper's Torus: min SJ 0.156 (paper 0.082).
      {"torus-remesh.hexj", {192, 272, 1, 1, 0, 0, 128, {{2, 3, 4}}, 0.15}},
      // A free move inverts 9 hexes of the 8×8×8 cube; core.untangle mends them (inverted_hexes 0).
      {"untangle.hexj", {512, 729, 0, 1, 0, 0, 384, {{1, 2, 4}}, 0.15}},  // min SJ 0.159
      // 4³ hexes freely projected onto examples/targets/sphere.obj (27 folded), untangled on it.
      {"free-projection.hexj", {64, 125, 0, 1, 0, 0, 96, {{1, 2, 4}}, 0.2}},  // min SJ 0.202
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

// The journals that rebuild a paper model: its statistics, and its vertex positions exactly.
class PaperModelJournal : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperModelJournal, RebuildsTheModel) {
  const Expected& want = expected().at(GetParam());
  TempDir dir;
  const fs::path built = dir / "built.mesh";
  const CommandResult r =
      hexforge("run '" + (journals() / GetParam()).string() + "' --export '" + built.string() + "' --stats --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto s = nlohmann::json::parse(r.out).at("statistics");
  const CommandResult m = hexforge("stats '" + model(want.model) + "' --json");
  ASSERT_EQ(m.exitCode, 0) << m.err;
  const auto paper = nlohmann::json::parse(m.out);
  for (const char* key : kModelCounts) EXPECT_EQ(s.at(key), paper.at(key)) << key << " differs from " << want.model;
  for (const char* key : {"min", "max", "avg"})
    EXPECT_NEAR(s.at("sj").at(key).get<double>(), paper.at("sj").at(key).get<double>(), kModelSjTolerance)
        << "SJ " << key << " differs from " << want.model;
  EXPECT_EQ(sortedVertices(built), sortedVertices(model(want.model))) << "the vertices are not " << want.model << "'s";
}

std::vector<std::string> names(bool onlyPaperModels) {
  std::vector<std::string> out;
  for (const auto& [name, e] : expected())
    if (!onlyPaperModels || e.model) out.push_back(name);
  return out;
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param.substr(0, info.param.size() - 5);
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleJournal, ::testing::ValuesIn(names(false)), testName);
INSTANTIATE_TEST_SUITE_P(Examples, PaperModelJournal, ::testing::ValuesIn(names(true)), testName);

}  // namespace
