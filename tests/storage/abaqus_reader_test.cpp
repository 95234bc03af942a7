// The Abaqus reader on files Hexforge did not write: keywords in any case, comments,
// continuation lines, GENERATE, sets named in sets, surfaces on elements and on sets,
// other keywords skipped with a note, other element types refused; and broken files.

#include "grouped_test_mesh.hpp"
#include "hexforge/storage/abaqus.hpp"

namespace hexforge::storage {
namespace {

// Two hexes along x with sparse, unordered ids, as a preprocessor might write them.
const char* const kInp = R"(** written by hand
*Heading
 two bricks
*Node, nset=AllNodes
 30, 0., 0., 0.
 10, 1., 0., 0.
 11, 1., 1., 0.
 31, 0., 1., 0.
 32, 0., 0., 1.
 12, 1., 0., 1.
 13, 1., 1., 1.
 33, 0., 1., 1.
 20, 2., 0., 0.
 21, 2., 1., 0.
 22, 2., 0., 1.
 23, 2., 1., 1.
*element, type=C3D8R,
  elset=Left
 105, 30, 10, 11, 31,
      32, 12, 13, 33
*ELEMENT, TYPE=C3D8R, ELSET=Right
 101, 10, 20, 21, 11, 12, 22, 23, 13
*Elset, elset=Both, generate
 101, 105, 4
*Elset, elset=Named
 Right
*Nset, nset=Base, generate
 10, 11
 20, 21
*Nset, nset=Base
 30, 31
*Material, name=Steel
*Elastic
 210000., 0.3
*Surface, type=ELEMENT, name=Ends
 Left, S6
 101, s4
*SURFACE, NAME=Nodes, TYPE=NODE
 Base
)";

TEST(AbaqusReader, HandWrittenFile) {
  const GroupedSoup m = parseAbaqus(kInp, "hand.inp");
  ASSERT_EQ(m.soup.points.size(), 12u);
  EXPECT_EQ(m.soup.points[1], kernel::Vec3(1, 0, 0));
  ASSERT_EQ(m.soup.hexes.size(), 2u);
  EXPECT_EQ(m.soup.hexes[0], (kernel::HexVertices{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.soup.hexes[1], (kernel::HexVertices{1, 8, 9, 2, 5, 10, 11, 6}));
  const std::vector<FileGroup> expected = {
      {.name = "AllNodes", .kind = FileGroupKind::Vertices, .members = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, .fileId = 0},
      {.name = "Left", .kind = FileGroupKind::Hexes, .members = {0}, .fileId = 0},
      {.name = "Right", .kind = FileGroupKind::Hexes, .members = {1}, .fileId = 0},
      {.name = "Both", .kind = FileGroupKind::Hexes, .members = {0, 1}, .fileId = 0},
      {.name = "Named", .kind = FileGroupKind::Hexes, .members = {1}, .fileId = 0},
      {.name = "Base", .kind = FileGroupKind::Vertices, .members = {0, 1, 2, 3, 8, 9}, .fileId = 0},
      {.name = "Ends", .kind = FileGroupKind::Faces, .members = {0 * 6 + 5, 1 * 6 + 3}, .fileId = 0},
  };
  EXPECT_EQ(m.groups, expected);
  std::string notes;
  for (const auto& n : m.notes) notes += n + "\n";
  EXPECT_NE(notes.find("skipped keywords Hexforge does not read: *MATERIAL, *ELASTIC"), std::string::npos) << notes;
  EXPECT_NE(notes.find("skipped *SURFACE, TYPE=NODE at line 38"), std::string::npos) << notes;
  EXPECT_NE(notes.find("element type C3D8R read as C3D8"), std::string::npos) << notes;
}

struct Broken {
  const char* name;
  std::string text;
  std::size_t line;
  const char* problem;
};

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::vector<Broken> brokenFiles() {
  const std::string ok = kInp;
  return {
      {"empty", "", 0, "file is empty"},
      {"data first", "1, 2, 3\n", 1, "data line before any keyword: '1, 2, 3'"},
      {"truncated record", ok.substr(0, ok.find("      32, 12")), 19,
       "*ELEMENT, TYPE=C3D8R record: expected an element id and 8 node ids, got 5 numbers"},
      {"short record", replaced(ok, " 13, 1., 1., 1.", " 13, 1., 1."), 11, "expected a node id and 3 coordinates, got 3"},
      {"nan", replaced(ok, " 13, 1., 1., 1.", " 13, 1., nan, 1."), 11, "coordinate 'nan' is not finite"},
      {"inf", replaced(ok, " 13, 1., 1., 1.", " 13, inf, 1., 1."), 11, "coordinate 'inf' is not finite"},
      {"overflow", replaced(ok, " 13, 1., 1., 1.", " 13, 1e999, 1., 1."), 11, "coordinate '1e999' is out of the range"},
      {"bad coordinate", replaced(ok, " 13, 1., 1., 1.", " 13, 1.0D0, 1., 1."), 11, "expected a coordinate, got '1.0D0'"},
      {"node twice", replaced(ok, " 12, 1., 0., 1.", " 10, 1., 0., 1."), 10, "node 10 is defined twice"},
      {"element twice", replaced(ok, " 101, 10, 20", " 105, 10, 20"), 22, "element 105 is defined twice"},
      {"missing node", replaced(ok, " 101, 10, 20", " 101, 99, 20"), 22, "node 99 is not defined"},
      {"repeated node", replaced(ok, " 101, 10, 20", " 101, 13, 20"), 22, "node 13 appears twice"},
      {"negative id", replaced(ok, " 101, 10, 20", " 101, -10, 20"), 22, "a node id -10 is not positive"},
      {"other types", replaced(ok, "*Elset, elset=Both", "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n2, 2, 3, 4, 5\n"
                                                         "*ELEMENT, TYPE=C3D10\n3, 1, 2, 3, 4,\n5, 6, 7, 8, 9, 10\n"
                                                         "*Elset, elset=Both"),
       23, "1 element of type C3D10, 2 elements of type C3D4: Hexforge imports hexahedral meshes only"},
      {"huge generate", replaced(ok, " 101, 105, 4", " 1, 4000000000, 1"), 24,
       "set 'Both': GENERATE range 1, 4000000000 spans 4000000000 ids, more than the 2 elements the file defines"},
      {"generate gap", replaced(ok, " 101, 105, 4", " 101, 102, 1"), 24, "set 'Both': element 102 is not defined"},
      {"generate backwards", replaced(ok, " 101, 105, 4", " 105, 101"), 24, "GENERATE range 105, 101 runs backwards"},
      {"generate fields", replaced(ok, " 101, 105, 4", " 101"), 24, "GENERATE: expected first, last[, step], got 1"},
      {"undefined id in set", replaced(ok, " 30, 31\n", " 30, 77\n"), 31, "set 'Base': node 77 is not defined"},
      {"unknown set", replaced(ok, " Right\n", " Middle\n"), 26, "unknown set 'Middle'"},
      {"bad face", replaced(ok, " 101, s4", " 101, S7"), 37, "face label 'S7' is not S1 to S6"},
      {"surface set", replaced(ok, " Left, S6", " Lft, S6"), 36, "unknown element set 'Lft'"},
      {"surface element", replaced(ok, " 101, s4", " 102, s4"), 37, "*SURFACE 'Ends': element 102 is not defined"},
      {"no type", replaced(ok, "*ELEMENT, TYPE=C3D8R, ELSET=Right", "*ELEMENT, ELSET=Right"), 21, "*ELEMENT without TYPE="},
      {"no set name", replaced(ok, "*Elset, elset=Named", "*Elset"), 25, "*ELSET without ELSET="},
      {"instance", replaced(ok, "*Elset, elset=Named", "*Elset, elset=Named, instance=Part-1"), 25,
       "INSTANCE=... is not supported"},
      {"2d nodes", replaced(ok, "*Node, nset=AllNodes", "*Node, system=C"), 4, "SYSTEM=C is not supported"},
      {"control byte", replaced(ok, " two bricks", " two\x02 bricks"), 3, "control byte \\x02"},
      {"open keyword", "*NODE,", 1, "keyword line ends with a comma but the file ends"},
  };
}

TEST(AbaqusReader, BrokenFilesGiveTheirErrors) {
  for (const Broken& b : brokenFiles()) {
    SCOPED_TRACE(b.name);
    try {
      parseAbaqus(b.text, "broken.inp");
      ADD_FAILURE() << "parsed without an error";
    } catch (const FileError& e) {
      EXPECT_EQ(e.file(), "broken.inp");
      EXPECT_EQ(e.line(), b.line) << e.what();
      EXPECT_NE(e.problem().find(b.problem), std::string::npos) << e.what();
      for (char c : std::string(e.what())) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << e.what();
    }
  }
}

TEST(AbaqusReader, EveryTruncationAndByteChangeIsHandled) {
  const std::string text = formatAbaqus(test::groupedGrid());
  for (std::size_t n = 0; n < text.size(); ++n) {
    try {
      parseAbaqus(text.substr(0, n), "cut.inp");
    } catch (const FileError&) {
    }
  }
  for (std::size_t i = 0; i < text.size(); ++i)
    for (char c : {'\0', '\n', '9', ',', '*'}) {
      std::string changed = text;
      changed[i] = c;
      try {
        parseAbaqus(changed, "changed.inp");
      } catch (const FileError&) {
      }
    }
}

}  // namespace
}  // namespace hexforge::storage
