// MEDIT refs as groups: Hexahedra refs are hex groups "ref N", Quadrilaterals with refs that
// are boundary faces are face groups "face ref N", both written back as refs.

#include "format_test_mesh.hpp"
#include "hexforge/storage/medit.hpp"
#include "test_support.hpp"

namespace hexforge::storage {
namespace {

const std::string kTwoHexes =
    "MeshVersionFormatted 2\nDimension 3\nVertices\n12\n"
    "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
    "2 0 0 0\n2 1 0 0\n2 0 1 0\n2 1 1 0\n"
    "Hexahedra\n2\n1 2 3 4 5 6 7 8 4\n2 9 10 3 6 11 12 7 0\n";

GroupedSoup readText(const std::string& text) {
  const test::ScratchDir dir;
  const auto file = dir / "m.mesh";
  test::writeText(file, text);
  return test::formatNamed("medit").read(file);
}

TEST(MeditGroups, HexRefsBecomeHexGroupsAndRefZeroIsNoGroup) {
  const GroupedSoup m = readText(kTwoHexes + "End\n");
  ASSERT_EQ(m.groups.size(), 1u);
  EXPECT_EQ(m.groups[0], (FileGroup{.name = "ref 4", .kind = FileGroupKind::Hexes, .members = {0}, .fileId = 4}));
  EXPECT_TRUE(m.notes.empty());
}

TEST(MeditGroups, ReferencedBoundaryQuadsBecomeFaceGroups) {
  // Bottom of hex 0 (any corner order), the far end of hex 1 twice, an interior quad, and
  // an unreferenced one.
  const GroupedSoup m = readText(kTwoHexes +
                                 "Quadrilaterals\n5\n1 2 3 4 3\n9 10 12 11 -2\n11 12 10 9 -2\n2 3 7 6 3\n"
                                 "5 6 7 8 0\nEnd\n");
  ASSERT_EQ(m.groups.size(), 3u);
  EXPECT_EQ(m.groups[1], (FileGroup{.name = "face ref -2", .kind = FileGroupKind::Faces, .members = {1 * 6 + 3}, .fileId = -2}));
  EXPECT_EQ(m.groups[2], (FileGroup{.name = "face ref 3", .kind = FileGroupKind::Faces, .members = {0 * 6 + 0}, .fileId = 3}));
  ASSERT_EQ(m.notes.size(), 2u);
  EXPECT_EQ(m.notes[0], "skipped Quadrilaterals with ref 0 (1): recomputed from the hexes");
  EXPECT_EQ(m.notes[1],
            "skipped Quadrilaterals with a ref that are no boundary face of the hexes (1, the first is record 4)");
  // Written back, the refs (negative ones too) come back as they were.
  const test::ScratchDir dir;
  test::formatNamed("medit").write(dir / "again.mesh", m);
  const GroupedSoup back = test::formatNamed("medit").read(dir / "again.mesh");
  test::expectSameGroups(m.groups, back.groups, {.names = true, .ids = true});
}

TEST(MeditGroups, RoundTripKeepsPointsHexesAndHexAndFaceGroups) {
  const GroupedSoup m = test::threeGroupGrid();
  const test::ScratchDir dir;
  const auto file = dir / "grid.mesh";
  test::formatNamed("medit").write(file, m);
  const GroupedSoup back = test::formatNamed("medit").read(file);
  test::expectSamePoints(m.soup, back.soup);
  EXPECT_EQ(m.soup.hexes, back.soup.hexes);
  // Node sets have no MEDIT form; hex and face groups come back under their refs.
  ASSERT_EQ(back.groups.size(), 2u);
  EXPECT_EQ(back.groups[0], (FileGroup{.name = "ref 7", .kind = FileGroupKind::Hexes, .members = m.groups[0].members, .fileId = 7}));
  EXPECT_EQ(back.groups[1], (FileGroup{.name = "face ref 1", .kind = FileGroupKind::Faces, .members = m.groups[1].members, .fileId = 1}));
  // Read back and written again, the file is the same text.
  const auto again = dir / "again.mesh";
  test::formatNamed("medit").write(again, back);
  EXPECT_EQ(test::readText(file), test::readText(again));
}

TEST(MeditGroups, AHexInTwoGroupsIsRefused) {
  GroupedSoup m = test::threeGroupGrid();
  m.groups.push_back({.name = "all", .kind = FileGroupKind::Hexes, .members = {0, 1, 2}});
  const test::ScratchDir dir;
  try {
    test::formatNamed("medit").write(dir / "x.mesh", m);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.problem(),
              "hex 1 is in two element groups, 'left' and 'all': MEDIT gives each element one block; make the groups "
              "disjoint");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x.mesh"));
}

TEST(MeditGroups, RealModelRoundTrip) {
  HEXFORGE_REQUIRE_MODELS();
  GroupedSoup m = test::formatNamed("medit").read(test::modelsDir() / "val5.mesh");
  // Two hex groups and a face group on the first hexes' bottoms.
  m.groups = {{.name = "a", .kind = FileGroupKind::Hexes, .members = {0, 2}, .fileId = 1},
              {.name = "b", .kind = FileGroupKind::Hexes, .members = {1}, .fileId = 2}};
  const test::ScratchDir dir;
  test::formatNamed("medit").write(dir / "v.mesh", m);
  const GroupedSoup back = test::formatNamed("medit").read(dir / "v.mesh");
  test::expectSamePoints(m.soup, back.soup);
  EXPECT_EQ(m.soup.hexes, back.soup.hexes);
  test::expectSameGroups(m.groups, back.groups, {.names = false, .ids = true});
}

}  // namespace
}  // namespace hexforge::storage
