// Gmsh .msh written by Hexforge reads back to the same points (bit for bit), hexes and
// groups, in both encodings, directly and through the format table (saveMesh/loadMesh).

#include "grouped_test_mesh.hpp"
#include "hexforge/storage/gmsh.hpp"
#include "hexforge/storage/mesh_files.hpp"

namespace hexforge::storage {
namespace {

class GmshRoundTrip : public ::testing::TestWithParam<GmshEncoding> {};

TEST_P(GmshRoundTrip, GridWithOverlappingGroups) {
  const GroupedSoup m = test::groupedGrid();
  const std::string bytes = formatGmsh(m, GetParam());
  const GroupedSoup back = parseGmsh(bytes, "grid.msh");
  test::expectSameMesh(m, back);
  EXPECT_TRUE(back.notes.empty()) << back.notes.front();
  // Deterministic: the same mesh gives the same bytes.
  EXPECT_EQ(bytes, formatGmsh(m, GetParam()));
}

TEST_P(GmshRoundTrip, HexBoxModels) {
  HEXFORGE_REQUIRE_MODELS();
  for (const char* file : {"CAD6.mesh", "Torus.mesh", "Cogwheel1.mesh"}) {
    SCOPED_TRACE(file);
    const GroupedSoup m = test::groupedModel(file);
    ASSERT_FALSE(m.groups[1].members.empty());
    test::expectSameMesh(m, parseGmsh(formatGmsh(m, GetParam()), file));
  }
}

TEST_P(GmshRoundTrip, MeshWithoutGroups) {
  GroupedSoup m;
  m.soup = test::gridSoup(2, 1, 1);
  const std::string bytes = formatGmsh(m, GetParam());
  EXPECT_EQ(bytes.find("$PhysicalNames"), std::string::npos);
  test::expectSameMesh(m, parseGmsh(bytes, "plain.msh"));
}

TEST_P(GmshRoundTrip, EmptyMesh) {
  const GroupedSoup back = parseGmsh(formatGmsh(GroupedSoup{}, GetParam()), "empty.msh");
  EXPECT_TRUE(back.soup.points.empty());
  EXPECT_TRUE(back.soup.hexes.empty());
}

INSTANTIATE_TEST_SUITE_P(Encodings, GmshRoundTrip, ::testing::Values(GmshEncoding::Ascii, GmshEncoding::Binary),
                         [](const auto& info) { return info.param == GmshEncoding::Ascii ? "Ascii" : "Binary"; });

TEST(GmshWriter, HeaderAndEntities) {
  const std::string ascii = formatGmsh(test::groupedGrid(), GmshEncoding::Ascii);
  // Hex 11 is in no group: it gets the next free volume tag under the reserved name.
  EXPECT_EQ(ascii.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n5\n3 1 \"block\"\n3 2 \"corner\"\n"
                        "2 3 \"top\"\n0 4 \"fixed\"\n3 3 \"hexforge:ungrouped\"\n$EndPhysicalNames\n$Entities\n",
                        0),
            0u)
      << ascii.substr(0, 200);
  // Hexes split by their exact group sets: {block, corner}, {block}, {corner}, {} -> 4
  // volumes; one surface, one point entity.
  EXPECT_NE(ascii.find("$Entities\n1 0 1 4\n"), std::string::npos);
  const std::string binary = formatGmsh(test::groupedGrid(), GmshEncoding::Binary);
  EXPECT_EQ(binary.rfind(std::string("$MeshFormat\n4.1 1 8\n\1\0\0\0\n$EndMeshFormat\n", 33), 0), 0u);
}

TEST(GmshWriter, NamesAndTags) {
  GroupedSoup m;
  m.soup = test::gridSoup(1, 1, 1);
  // A quote cannot be written in a Gmsh name; two groups asking for one tag get two.
  m.groups = {{.name = "say \"hi\"", .kind = FileGroupKind::Hexes, .members = {0}, .fileId = 5},
              {.name = "again", .kind = FileGroupKind::Hexes, .members = {0}, .fileId = 5},
              {.name = "faces", .kind = FileGroupKind::Faces, .members = {1}, .fileId = 5}};
  const GroupedSoup back = parseGmsh(formatGmsh(m, GmshEncoding::Ascii), "names.msh");
  ASSERT_EQ(back.groups.size(), 3u);
  EXPECT_EQ(back.groups[0].name, "say _hi_");
  EXPECT_EQ(back.groups[0].fileId, 5);
  EXPECT_EQ(back.groups[1].fileId, 1);
  EXPECT_EQ(back.groups[2].fileId, 5);  // tags are per dimension
  EXPECT_EQ(back.groups[2].members, std::vector<std::uint32_t>{1});
}

TEST(GmshWriter, RefusesDanglingMembers) {
  GroupedSoup m;
  m.soup = test::gridSoup(1, 1, 1);
  m.groups = {{.name = "bad", .kind = FileGroupKind::Faces, .members = {6}, .fileId = 0}};
  EXPECT_THROW(formatGmsh(m, GmshEncoding::Ascii), std::invalid_argument);
  const test::ScratchDir dir;
  EXPECT_THROW(saveMesh(dir / "bad.msh", m), FileError);
}

TEST(GmshFormatTable, ExtensionAndFormatNames) {
  const test::ScratchDir dir;
  const GroupedSoup m = test::groupedGrid();
  saveMesh(dir / "a.msh", m);
  saveMesh(dir / "b.msh", m, {.overwrite = false, .format = "msh-binary"});
  EXPECT_EQ(test::readText(dir / "a.msh").substr(12, 8), "4.1 0 8\n");
  EXPECT_EQ(test::readText(dir / "b.msh").substr(12, 8), "4.1 1 8\n");
  for (const char* name : {"a.msh", "b.msh"}) {
    SCOPED_TRACE(name);
    const LoadedMesh loaded = loadMesh(dir / name);
    EXPECT_EQ(loaded.mesh.liveHexCount(), m.soup.hexes.size());
    ASSERT_EQ(loaded.groups.size(), m.groups.size());
    for (std::size_t g = 0; g < m.groups.size(); ++g) EXPECT_EQ(loaded.groups[g].members, m.groups[g].members);
  }
  const auto names = meshFormatNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "msh-binary"), names.end());
  EXPECT_NE(describeMeshFormats().find("Gmsh 4.1 binary (.msh)"), std::string::npos);
}

}  // namespace
}  // namespace hexforge::storage
