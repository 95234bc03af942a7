// OpenVolumeMesh ASCII: round trips with groups as bool properties, the layout FileManager
// reads (sections, half-edge and half-face numbering, inward half-faces), and bad input.

#include "format_test_mesh.hpp"
#include "hexforge/storage/ovm.hpp"
#include "test_support.hpp"

namespace hexforge::storage {
namespace {

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Ovm, GridRoundTripKeepsPointsHexesAndGroups) {
  const GroupedSoup m = test::threeGroupGrid();
  const test::ScratchDir dir;
  const auto file = dir / "grid.ovm";
  writeOvm(file, m);
  const GroupedSoup back = readOvm(file);
  test::expectSamePoints(m.soup, back.soup);
  EXPECT_EQ(m.soup.hexes, back.soup.hexes);
  test::expectSameGroups(m.groups, back.groups);
  EXPECT_TRUE(back.notes.empty());
  // Deterministic: written again, the same text.
  EXPECT_EQ(formatOvm(back, "again"), test::readText(file));
}

TEST(Ovm, ModelRoundTrip) {
  HEXFORGE_REQUIRE_MODELS();
  GroupedSoup m = test::formatNamed("medit").read(test::modelsDir() / "Torus.mesh");
  const auto n = static_cast<std::uint32_t>(m.soup.hexes.size());
  FileGroup hexes{.name = "odd", .kind = FileGroupKind::Hexes}, faces{.name = "sides", .kind = FileGroupKind::Faces};
  for (std::uint32_t h = 1; h < n; h += 2) hexes.members.push_back(h);
  for (std::uint32_t h = 0; h < n; h += 3) faces.members.insert(faces.members.end(), {h * 6 + 2, h * 6 + 5});
  m.groups = {hexes, faces};
  const GroupedSoup back = parseOvm(formatOvm(m, "torus.ovm"), "torus.ovm");
  test::expectSamePoints(m.soup, back.soup);
  EXPECT_EQ(m.soup.hexes, back.soup.hexes);
  test::expectSameGroups(m.groups, back.groups);
}

// One unit hex (makeGrid(1, 1, 1): corners 0 1 3 2 4 5 7 6) in FileManager's layout,
// checked by hand: the bottom half-face 0 runs 0 1 3 2, counter-clockwise seen from above,
// so its normal points up into the cell, as OpenVolumeMesh's half-faces do.
const std::string kOneHex =
    "OVM ASCII\nVertices\n8\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "Edges\n12\n0 1\n1 3\n3 2\n2 0\n4 6\n6 7\n7 5\n5 4\n0 4\n5 1\n7 3\n6 2\n"
    "Faces\n6\n4 0 2 4 6\n4 8 10 12 14\n4 16 15 18 1\n4 19 13 20 3\n4 21 11 22 5\n4 23 9 17 7\n"
    "Polyhedra\n1\n6 0 2 4 6 8 10\n";

TEST(Ovm, ReadsAHexAsFileManagerWritesIt) {
  const GroupedSoup m = parseOvm(kOneHex, "one.ovm");
  ASSERT_EQ(m.soup.hexes.size(), 1u);
  EXPECT_EQ(m.soup.hexes[0], (kernel::HexVertices{0, 1, 3, 2, 4, 5, 7, 6}));
  EXPECT_EQ(formatOvm(m, "one.ovm"), kOneHex);
  // Another first half-face (the top, 8) is another corner numbering of the same hex.
  const GroupedSoup top = parseOvm(replaced(kOneHex, "6 0 2 4 6 8 10", "6 2 0 4 6 8 10"), "top.ovm");
  ASSERT_EQ(top.soup.hexes.size(), 1u);
  EXPECT_EQ(top.soup.hexes[0][0], 4u);
}

TEST(Ovm, PropertiesAsFileManagerWritesThem) {
  const GroupedSoup m = parseOvm(kOneHex + "VProp bool \"corner\"\n1\n0\n0\n0\n0\n0\n0\n0\n"
                                           "CProp int \"block\"\n1\nCProp double \"quality\"\n0.5\n"
                                           "HFProp bool \"bottom\"\n1\n0\n0\n0\n0\n0\n0\n0\n0\n0\n0\n1\n",
                                 "props.ovm");
  ASSERT_EQ(m.groups.size(), 3u);
  EXPECT_EQ(m.groups[0], (FileGroup{.name = "corner", .kind = FileGroupKind::Vertices, .members = {0}}));
  EXPECT_EQ(m.groups[1], (FileGroup{.name = "block", .kind = FileGroupKind::Hexes, .members = {0}}));
  EXPECT_EQ(m.groups[2], (FileGroup{.name = "bottom", .kind = FileGroupKind::Faces, .members = {0}}));
  ASSERT_EQ(m.notes.size(), 2u);
  EXPECT_EQ(m.notes[0], "ignored cprop double 'quality': not a Hexforge group property");
  EXPECT_EQ(m.notes[1], "hfprop 'bottom': 1 flagged half-faces belong to no hexahedron");
}

std::pair<std::size_t, std::string> problem(const std::string& text) {
  try {
    parseOvm(text, "bad.ovm");
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), "bad.ovm");
    return {e.line(), e.problem()};
  }
  ADD_FAILURE() << "parsed:\n" << text;
  return {};
}

TEST(OvmBroken, Errors) {
  using P = std::pair<std::size_t, std::string>;
  EXPECT_EQ(problem(kOneHex.substr(0, kOneHex.find("6 0 2 4 6 8"))).second,
            "the polyhedron count 1 is more than the rest of the file can hold");
  EXPECT_EQ(problem(kOneHex.substr(0, kOneHex.find("2 4 6 8 10")) + std::string(12, ' ')).second,
            "file ends before polyhedron 0: half-face");
  EXPECT_EQ(problem(replaced(kOneHex, "1 1 1\n", "1 1 nan\n")), (P{11, "a coordinate 'nan' is not finite"}));
  EXPECT_EQ(problem(replaced(kOneHex, "Edges\n12\n0 1\n", "Edges\n12\n0 8\n")),
            (P{14, "edge 0: vertex 8 out of range 0..7"}));
  EXPECT_EQ(problem(replaced(kOneHex, "4 0 2 4 6", "4 0 2 4 24")), (P{28, "face 0: half-edge 24 out of range 0..23"}));
  EXPECT_EQ(problem(replaced(kOneHex, "4 0 2 4 6", "4 0 2 6 4")).second,
            "face 0: half-edge 6 does not start where half-edge 2 ends");
  EXPECT_EQ(problem(replaced(kOneHex, "6 0 2 4 6 8 10", "6 0 2 4 6 8 12")),
            (P{36, "polyhedron 0: half-face 12 out of range 0..11"}));
  EXPECT_EQ(problem(replaced(kOneHex, "6 0 2 4 6 8 10", "5 0 2 4 6 8")),
            (P{36, "polyhedron 0 is not a hexahedron (5 faces): Hexforge reads hexahedra only"}));
  // The bottom turned outwards: the faces no longer close up one way round.
  EXPECT_NE(problem(replaced(kOneHex, "6 0 2 4 6 8 10", "6 1 2 4 6 8 10")).second.find("polyhedron 0 is not a hexahedron ("),
            std::string::npos);
  EXPECT_EQ(problem(replaced(kOneHex, "Vertices\n8", "Vertices\n4000000000")).second,
            "the vertex count 4000000000 is more than the rest of the file can hold");
  EXPECT_EQ(problem(replaced(kOneHex, "Vertices\n8", "Vertices\n-1")).second, "the vertex count -1 is negative");
  EXPECT_EQ(problem(replaced(kOneHex, "Polyhedra\n1\n6 0 2 4 6 8 10\n", "Polyhedra\n2\n6 0 2 4 6 8 10\n6 2 0 4 6 8 10\n")),
            (P{37, "polyhedron 1 uses half-face 2 of polyhedron 0 (duplicate or overlapping cells)"}));
  EXPECT_EQ(problem(replaced(kOneHex, "Faces\n6\n", "Faces\n7\n4 0 2 4 6\n")),
            (P{29, "face 1 has the same vertices as face 0"}));
  EXPECT_EQ(problem("OVM BINARY\n").second, "binary OVM is not supported; write OVM ASCII");
  EXPECT_EQ(problem("").second, "file is empty");
  EXPECT_EQ(problem(kOneHex + "CProp bool \"x\"\n1\n1\n").second, "file ends before a property's type");
  EXPECT_EQ(problem(kOneHex + "CProp bool \"x\"\n").second, "property 'x' is longer than the rest of the file");
  EXPECT_EQ(problem(replaced(kOneHex, "Polyhedra\n1\n", "Polyhedra\n2\n") + std::string(30, ' ')).second,
            "file ends before polyhedron 1: valence");
  EXPECT_EQ(problem(kOneHex + "XProp bool \"x\"\n1\n"), (P{37, "unknown property entity 'xprop' (vprop, eprop, heprop, fprop, hfprop, cprop, mprop)"}));
}

TEST(OvmBroken, NamesOvmCannotQuoteAreRefused) {
  GroupedSoup m = test::threeGroupGrid();
  m.groups[0].name = "say \"hi\"";
  EXPECT_THROW(formatOvm(m, "x.ovm"), FileError);
}

}  // namespace
}  // namespace hexforge::storage
