// The HexBox sample models must all load, with the counts their TABLE1.md gives.

#include <charconv>
#include <map>
#include <set>
#include <sstream>

#include "hexforge/storage/medit.hpp"
#include "test_support.hpp"

namespace hexforge::storage {
namespace {

using test::modelsDir;

struct Counts {
  std::size_t vertices = 0;
  std::size_t hexes = 0;
};

// Rows of the table look like "| CAD2.mesh | 72 | 17 | ...".
std::map<std::string, Counts> countsFromTable() {
  std::map<std::string, Counts> table;
  std::istringstream in(test::readText(modelsDir() / "TABLE1.md"));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, '|');) {
      const auto b = cell.find_first_not_of(' ');
      const auto e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (cells.size() < 4 || !cells[1].ends_with(".mesh")) continue;
    Counts c;
    std::from_chars(cells[2].data(), cells[2].data() + cells[2].size(), c.vertices);
    std::from_chars(cells[3].data(), cells[3].data() + cells[3].size(), c.hexes);
    table[cells[1]] = c;
  }
  return table;
}

TEST(MeditModels, Val3AndCogwheel1HaveTheirKnownCounts) {
  HEXFORGE_REQUIRE_MODELS();
  const MeditMesh val3 = readMedit(modelsDir() / "val3.mesh");
  EXPECT_EQ(val3.vertices.size(), 14u);
  EXPECT_EQ(val3.vertexRefs.size(), 14u);
  EXPECT_EQ(val3.hexes.size(), 3u);
  EXPECT_EQ(val3.hexRefs.size(), 3u);
  const MeditMesh cog = readMedit(modelsDir() / "Cogwheel1.mesh");
  EXPECT_EQ(cog.vertices.size(), 1360u);
  EXPECT_EQ(cog.hexes.size(), 688u);
}

TEST(MeditModels, EveryModelParsesWithTheCountsOfTable1) {
  HEXFORGE_REQUIRE_MODELS();
  const auto table = countsFromTable();
  ASSERT_GE(table.size(), 12u) << "TABLE1.md rows not found";
  std::set<std::string> seen;
  for (const auto& entry : std::filesystem::directory_iterator(modelsDir())) {
    if (entry.path().extension() != ".mesh") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    seen.insert(name);
    MeditMesh m;
    ASSERT_NO_THROW(m = readMedit(entry.path()));
    const auto row = table.find(name);
    ASSERT_NE(row, table.end()) << "model missing from TABLE1.md";
    EXPECT_EQ(m.vertices.size(), row->second.vertices);
    EXPECT_EQ(m.hexes.size(), row->second.hexes);
    EXPECT_TRUE(m.skippedSections.empty());
    for (const auto& hex : m.hexes)
      for (std::uint32_t v : hex) ASSERT_LT(v, m.vertices.size());
  }
  for (const auto& [name, counts] : table) EXPECT_TRUE(seen.count(name)) << name << " not in dir";
}

TEST(MeditModels, FirstRecordsOfVal3AreReadExactly) {
  HEXFORGE_REQUIRE_MODELS();
  const MeditMesh m = readMedit(modelsDir() / "val3.mesh");
  const std::array<double, 3> third{1, 0.29972300000000002, -1};
  EXPECT_EQ(m.vertices[2], third);
  EXPECT_EQ(m.vertexRefs[2], 0);
  // "2 3 7 6 12 9 10 11 0" in the file: indices become 0-based.
  const std::array<std::uint32_t, 8> second{1, 2, 6, 5, 11, 8, 9, 10};
  EXPECT_EQ(m.hexes[1], second);
  EXPECT_EQ(m.hexRefs[1], 0);
}

TEST(MeditModels, MissingFileIsAFileErrorWithoutALine) {
  const auto path = test::brokenDir() / "does-not-exist.mesh";
  try {
    readMedit(path);
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), 0u);
    EXPECT_NE(e.problem().find("No such file or directory"), std::string::npos) << e.what();
  }
}

TEST(MeditModels, DirectoryIsAFileError) { EXPECT_THROW(readMedit(test::brokenDir()), FileError); }

}  // namespace
}  // namespace hexforge::storage
