// Every .msh Hexforge writes is checked by Gmsh itself (`gmsh - FILE -check`: node and
// element counts, no error or warning; a .geo script counting the physical groups; Gmsh's
// own MSH 2.2 re-save, ASCII and binary, read back with the same group sizes) and by
// python3-meshio (the same points, hexes and sets). A missing tool is a failure: tools/setup
// installs both.

#include <algorithm>
#include <cstdlib>
#include <regex>

#include "grouped_test_mesh.hpp"
#include "hexforge/storage/gmsh.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "meshio_groups.hpp"

namespace hexforge::storage {
namespace {

bool haveGmsh() {
  static const bool have = std::system("gmsh -version >/dev/null 2>&1") == 0;
  return have;
}

// Runs `command`, its stdout and stderr into `log`; the exit status.
int run(const std::string& command, const std::filesystem::path& log) {
  return std::system((command + " >'" + log.string() + "' 2>&1").c_str());
}

std::size_t countIn(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) {
    ADD_FAILURE() << "no '" << pattern << "' in:\n" << text;
    return 0;
  }
  return std::stoul(m[1]);
}

std::size_t groupCount(const GroupedSoup& m, FileGroupKind kind) {
  return std::size_t(std::count_if(m.groups.begin(), m.groups.end(), [&](const FileGroup& g) { return g.kind == kind; }));
}

void checkWithGmsh(const GroupedSoup& m, const std::filesystem::path& file, const test::ScratchDir& dir) {
  ASSERT_TRUE(haveGmsh()) << "gmsh is not installed (tools/setup installs it)";
  const auto log = dir / "gmsh.log";
  ASSERT_EQ(run("gmsh - '" + file.string() + "' -check", log), 0) << test::readText(log);
  const std::string check = test::readText(log);
  EXPECT_EQ(check.find("Error"), std::string::npos) << check;
  EXPECT_EQ(check.find("Warning"), std::string::npos) << check;
  std::size_t elements = m.soup.hexes.size();
  // Quads: one per distinct face of any side set; points: one per node of any node set.
  std::vector<std::uint32_t> faces, nodes;
  for (const auto& g : m.groups) {
    if (g.kind == FileGroupKind::Faces) faces.insert(faces.end(), g.members.begin(), g.members.end());
    if (g.kind == FileGroupKind::Vertices) nodes.insert(nodes.end(), g.members.begin(), g.members.end());
  }
  for (auto* v : {&faces, &nodes}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
    elements += v->size();
  }
  EXPECT_EQ(countIn(check, R"(Info +: (\d+) nodes)"), m.soup.points.size());
  EXPECT_EQ(countIn(check, R"(Info +: (\d+) elements)"), elements);

  // The physical groups Gmsh sees, per dimension.
  const auto geo = dir / "count.geo";
  test::writeText(geo, "Merge \"" + file.string() +
                           "\";\nv() = Physical Volume{:};\ns() = Physical Surface{:};\np() = Physical Point{:};\n"
                           "Printf(\"hexforge-physicals %g %g %g\", #v(), #s(), #p());\n");
  ASSERT_EQ(run("gmsh - '" + geo.string() + "'", log), 0) << test::readText(log);
  const std::string counted = test::readText(log);
  std::smatch match;
  ASSERT_TRUE(std::regex_search(counted, match, std::regex(R"(hexforge-physicals (\d+) (\d+) (\d+))"))) << counted;
  std::vector<bool> grouped(m.soup.hexes.size(), false);
  for (const auto& g : m.groups)
    if (g.kind == FileGroupKind::Hexes)
      for (auto h : g.members) grouped[h] = true;
  const bool ungrouped = std::find(grouped.begin(), grouped.end(), false) != grouped.end();
  EXPECT_EQ(std::stoul(match[1]), groupCount(m, FileGroupKind::Hexes) + (ungrouped ? 1 : 0));  // hexforge:ungrouped
  EXPECT_EQ(std::stoul(match[2]), groupCount(m, FileGroupKind::Faces));
  EXPECT_EQ(std::stoul(match[3]), groupCount(m, FileGroupKind::Vertices));

  // Gmsh's own MSH 2.2 output keeps only elements of physical groups (each copy of an
  // element in several groups with its own tag): with the ungrouped hexes' physical group,
  // every hex and every group reads back at its size.
  for (const char* flags : {"", " -bin"}) {
    SCOPED_TRACE(std::string("gmsh -format msh22") + flags);
    const auto resaved = dir / "resaved.msh";
    ASSERT_EQ(run("gmsh - '" + file.string() + "' -save -format msh22" + flags + " -o '" + resaved.string() + "'", log), 0)
        << test::readText(log);
    const GroupedSoup back = readGmsh(resaved);
    EXPECT_EQ(back.soup.hexes.size(), m.soup.hexes.size());
    EXPECT_EQ(back.groups.size(), m.groups.size());
    for (const auto& g : m.groups) {
      const auto it = std::find_if(back.groups.begin(), back.groups.end(),
                                   [&](const FileGroup& b) { return b.name == g.name && b.kind == g.kind; });
      ASSERT_NE(it, back.groups.end()) << g.name;
      EXPECT_EQ(it->members.size(), g.members.size()) << g.name;
      EXPECT_EQ(it->fileId, g.fileId == 0 ? it->fileId : g.fileId) << g.name;
    }
  }
}

using Cell = std::vector<std::uint32_t>;

void checkWithMeshio(const GroupedSoup& m, const std::filesystem::path& file, const test::ScratchDir& dir) {
  const test::MeshioGroups d = test::readWithMeshioGroups(file, dir);
  ASSERT_EQ(d.points.size(), m.soup.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(d.points[i][k]), std::bit_cast<std::uint64_t>(m.soup.points[i][k])) << i;
  // Hexes come in entity blocks: the same hexes as a multiset, and each set's cells.
  std::vector<Cell> hexes, expected;
  for (const auto& b : d.blocks)
    if (b.type == "hexahedron") hexes.insert(hexes.end(), b.cells.begin(), b.cells.end());
  for (const auto& h : m.soup.hexes) expected.emplace_back(h.begin(), h.end());
  std::sort(hexes.begin(), hexes.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(hexes, expected);
  for (const auto& g : m.groups) {
    SCOPED_TRACE(g.name);
    const auto set = d.cellSets.find(g.name);
    ASSERT_NE(set, d.cellSets.end());
    std::vector<Cell> got, want;
    for (const auto& [block, indices] : set->second)
      for (auto i : indices) got.push_back(d.blocks.at(block).cells.at(i));
    for (auto member : g.members) {
      if (g.kind == FileGroupKind::Hexes) {
        want.emplace_back(m.soup.hexes[member].begin(), m.soup.hexes[member].end());
      } else if (g.kind == FileGroupKind::Faces) {
        Cell quad;  // outward, as Hexforge's local faces are
        for (int c : kernel::hex::kFaceCorners[member % 6]) quad.push_back(m.soup.hexes[member / 6][c]);
        want.push_back(quad);
      } else {
        want.push_back({member});
      }
    }
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(got, want);
  }
}

struct Case {
  const char* name;
  GroupedSoup (*mesh)();
};

GroupedSoup grid() { return test::groupedGrid(); }
GroupedSoup cad6() { return test::groupedModel("CAD6.mesh"); }
GroupedSoup cogwheel() { return test::groupedModel("Cogwheel1.mesh"); }

TEST(GmshTools, GmshAndMeshioReadEveryExport) {
  HEXFORGE_REQUIRE_MODELS();
  for (const Case& c : {Case{"grid", grid}, Case{"CAD6", cad6}, Case{"Cogwheel1", cogwheel}})
    for (const char* format : {"msh", "msh-binary"}) {
      SCOPED_TRACE(std::string(c.name) + " " + format);
      const test::ScratchDir dir;
      const auto file = dir / (std::string(c.name) + ".msh");
      const GroupedSoup m = c.mesh();
      saveMesh(file, m, {.overwrite = false, .format = format});
      checkWithGmsh(m, file, dir);
      checkWithMeshio(m, file, dir);
    }
}

}  // namespace
}  // namespace hexforge::storage
