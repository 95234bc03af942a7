// Abaqus .inp written by Hexforge reads back to the same points (bit for bit), hexes and
// groups, and python3-meshio reads it to the same nodes, elements and sets.

#include "grouped_test_mesh.hpp"
#include "hexforge/storage/abaqus.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "meshio_groups.hpp"

namespace hexforge::storage {
namespace {

// Abaqus labels have no blanks: the models' group names as the writer spells them.
GroupedSoup labelled(GroupedSoup m) {
  for (auto& g : m.groups) std::replace(g.name.begin(), g.name.end(), ' ', '_');
  return m;
}

TEST(AbaqusRoundTrip, GridWithOverlappingGroups) {
  const GroupedSoup m = test::groupedGrid();
  const std::string text = formatAbaqus(m);
  const GroupedSoup back = parseAbaqus(text, "grid.inp");
  test::expectSameMesh(m, back, /*fileIds=*/false);
  EXPECT_TRUE(back.notes.empty()) << back.notes.front();
  EXPECT_EQ(text, formatAbaqus(m));
  // The side set "top": f1 of hexes 7..12 is S2, f2 of hex 1 is S3.
  EXPECT_NE(text.find("*ELSET, ELSET=top_S2, INTERNAL\n7, 8, 9, 10, 11, 12\n*ELSET, ELSET=top_S3, INTERNAL\n1\n"
                      "*SURFACE, TYPE=ELEMENT, NAME=top\ntop_S2, S2\ntop_S3, S3\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("*NSET, NSET=fixed\n1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12\n"), std::string::npos);
}

TEST(AbaqusRoundTrip, HexBoxModels) {
  HEXFORGE_REQUIRE_MODELS();
  for (const char* file : {"CAD6.mesh", "Torus.mesh", "Cogwheel1.mesh"}) {
    SCOPED_TRACE(file);
    const GroupedSoup m = labelled(test::groupedModel(file));
    test::expectSameMesh(m, parseAbaqus(formatAbaqus(m), file), false);
  }
}

TEST(AbaqusRoundTrip, SixteenIdsPerLine) {
  GroupedSoup m;
  m.soup = test::gridSoup(20, 1, 1);
  FileGroup all{.name = "all", .kind = FileGroupKind::Hexes, .members = {}, .fileId = 0};
  for (std::uint32_t h = 0; h < 20; ++h) all.members.push_back(h);
  m.groups = {all};
  const std::string text = formatAbaqus(m);
  EXPECT_NE(text.find("*ELSET, ELSET=all\n1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16\n17, 18, 19, 20\n"),
            std::string::npos);
  test::expectSameMesh(m, parseAbaqus(text, "long.inp"), false);
}

TEST(AbaqusWriter, NamesBecomeUniqueLabels) {
  GroupedSoup m;
  m.soup = test::gridSoup(1, 1, 1);
  m.groups = {{.name = "left side", .kind = FileGroupKind::Hexes, .members = {0}, .fileId = 0},
              {.name = "Left_Side", .kind = FileGroupKind::Vertices, .members = {0}, .fileId = 0},
              {.name = "3rd", .kind = FileGroupKind::Faces, .members = {5}, .fileId = 0}};
  const GroupedSoup back = parseAbaqus(formatAbaqus(m), "names.inp");
  ASSERT_EQ(back.groups.size(), 3u);
  EXPECT_EQ(back.groups[0].name, "left_side");
  EXPECT_EQ(back.groups[1].name, "Left_Side_2");  // Abaqus ignores case
  EXPECT_EQ(back.groups[2].name, "G3rd");
  EXPECT_EQ(back.groups[2].members, std::vector<std::uint32_t>{5});
}

TEST(AbaqusFormatTable, SaveAndLoad) {
  const test::ScratchDir dir;
  const GroupedSoup m = test::groupedGrid();
  saveMesh(dir / "grid.inp", m);
  const LoadedMesh loaded = loadMesh(dir / "grid.inp");
  EXPECT_EQ(loaded.mesh.liveHexCount(), m.soup.hexes.size());
  ASSERT_EQ(loaded.groups.size(), m.groups.size());
  for (std::size_t g = 0; g < m.groups.size(); ++g) EXPECT_EQ(loaded.groups[g].members, m.groups[g].members);
}

void checkWithMeshio(const GroupedSoup& m, const std::filesystem::path& file, const test::ScratchDir& dir) {
  const test::MeshioGroups d = test::readWithMeshioGroups(file, dir);
  ASSERT_EQ(d.points.size(), m.soup.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(d.points[i][k]), std::bit_cast<std::uint64_t>(m.soup.points[i][k])) << i;
  ASSERT_EQ(d.blocks.size(), 1u);
  EXPECT_EQ(d.blocks[0].type, "hexahedron");
  ASSERT_EQ(d.blocks[0].cells.size(), m.soup.hexes.size());
  for (std::size_t h = 0; h < m.soup.hexes.size(); ++h)
    EXPECT_EQ(d.blocks[0].cells[h], std::vector<std::uint32_t>(m.soup.hexes[h].begin(), m.soup.hexes[h].end()));
  for (const auto& g : m.groups) {
    SCOPED_TRACE(g.name);
    if (g.kind == FileGroupKind::Vertices) {
      ASSERT_TRUE(d.pointSets.count(g.name));
      EXPECT_EQ(d.pointSets.at(g.name), g.members);
    } else if (g.kind == FileGroupKind::Hexes) {
      ASSERT_TRUE(d.cellSets.count(g.name));
      EXPECT_EQ(d.cellSets.at(g.name).at(0), g.members);
    } else {
      // meshio has no surfaces; their element sets, one per face number, it reads.
      for (std::uint32_t f = 0; f < 6; ++f) {
        std::vector<std::uint32_t> hexes;
        for (auto member : g.members)
          if (member % 6 == f) hexes.push_back(member / 6);
        const std::string set = g.name + "_S" + std::to_string(f + 1);
        if (hexes.empty()) {
          EXPECT_FALSE(d.cellSets.count(set)) << set;
        } else {
          ASSERT_TRUE(d.cellSets.count(set)) << set;
          EXPECT_EQ(d.cellSets.at(set).at(0), hexes) << set;
        }
      }
    }
  }
}

TEST(AbaqusMeshio, ReadsEveryExportBack) {
  HEXFORGE_REQUIRE_MODELS();
  for (const GroupedSoup& m : {test::groupedGrid(), labelled(test::groupedModel("CAD6.mesh")),
                               labelled(test::groupedModel("Cogwheel1.mesh"))}) {
    const test::ScratchDir dir;
    const auto file = dir / "mesh.inp";
    saveMesh(file, m);
    checkWithMeshio(m, file, dir);
  }
}

}  // namespace
}  // namespace hexforge::storage
