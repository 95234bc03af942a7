// An independent reader: Debian's python3-meshio must read both VTK outputs back to the same
// points, cells and cell data. Skipped where meshio is not installed.

#include <bit>
#include <charconv>
#include <cstdlib>
#include <map>
#include <sstream>

#include "hexforge/storage/vtk.hpp"
#include "test_support.hpp"
#include "vtk_test_mesh.hpp"

namespace hexforge::storage {
namespace {

bool haveMeshio() {
  static const bool have = std::system("/usr/bin/python3 -c 'import meshio' >/dev/null 2>&1") == 0;
  return have;
}

double toDouble(const std::string& s) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_TRUE(ec == std::errc() && p == s.data() + s.size()) << s;
  return v;
}

struct MeshioDump {
  std::vector<std::array<double, 3>> points;
  std::map<std::string, std::vector<std::array<std::uint32_t, 8>>> cells;  // by cell type
  std::map<std::string, std::vector<double>> cellData;
};

MeshioDump readWithMeshio(const std::filesystem::path& file, const test::ScratchDir& dir) {
  const auto dump = dir / (file.filename().string() + ".txt");
  const std::string command = std::string("/usr/bin/python3 '") + HEXFORGE_MESHIO_SCRIPT + "' '" +
                              file.string() + "' '" + dump.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  MeshioDump d;
  std::istringstream in(test::readText(dump));
  for (std::string word; in >> word;) {
    std::size_t n = 0;
    if (word == "points") {
      in >> n;
      for (std::size_t i = 0; i < n; ++i) {
        std::string x, y, z;
        in >> x >> y >> z;
        d.points.push_back({toDouble(x), toDouble(y), toDouble(z)});
      }
    } else if (word == "cells") {
      std::string type;
      in >> type >> n;
      auto& list = d.cells[type];
      for (std::size_t i = 0; i < n; ++i) {
        std::array<std::uint32_t, 8> hex;
        for (auto& v : hex) in >> v;
        list.push_back(hex);
      }
    } else if (word == "celldata") {
      std::string name;
      in >> name >> n;
      auto& values = d.cellData[name];
      for (std::size_t i = 0; i < n; ++i) {
        std::string v;
        in >> v;
        values.push_back(toDouble(v));
      }
    } else {
      ADD_FAILURE() << "unexpected word in meshio dump: " << word;
      break;
    }
  }
  return d;
}

void expectMatches(const MeshioDump& d, const VtkHexMesh& m) {
  ASSERT_EQ(d.points.size(), m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(d.points[i][k]),
                std::bit_cast<std::uint64_t>(m.points[i][k]))
          << "point " << i;
  ASSERT_EQ(d.cells.size(), 1u);
  ASSERT_EQ(d.cells.begin()->first, "hexahedron");
  EXPECT_EQ(d.cells.begin()->second, m.hexes);
  ASSERT_EQ(d.cellData.size(), m.cellData.size());
  for (const auto& data : m.cellData) {
    const auto it = d.cellData.find(data.name);
    ASSERT_NE(it, d.cellData.end()) << data.name;
    EXPECT_EQ(it->second, data.values) << data.name;
  }
}

TEST(VtkMeshio, ReadsLegacyBack) {
  if (!haveMeshio()) GTEST_SKIP() << "python3-meshio not installed";
  const test::ScratchDir dir;
  const auto file = dir / "two.vtk";
  test::writeText(file, formatVtkLegacy(test::twoHexes()));
  expectMatches(readWithMeshio(file, dir), test::twoHexes());
}

TEST(VtkMeshio, ReadsVtuBack) {
  if (!haveMeshio()) GTEST_SKIP() << "python3-meshio not installed";
  const test::ScratchDir dir;
  const auto file = dir / "two.vtu";
  test::writeText(file, formatVtu(test::twoHexes()));
  expectMatches(readWithMeshio(file, dir), test::twoHexes());
}

}  // namespace
}  // namespace hexforge::storage
