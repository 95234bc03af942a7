// The Gmsh reader on files Hexforge did not write: MSH 2.2 and 4.1 by hand, sparse and
// unordered node tags, element types it skips or refuses, and broken files, each with
// the line (text) or byte offset (binary) and problem it must report.

#include <cstring>
#include <limits>
#include <string>

using namespace std::string_literals;

#include "grouped_test_mesh.hpp"
#include "hexforge/storage/gmsh.hpp"

namespace hexforge::storage {
namespace {

// One unit hex with sparse, unordered node tags; its top face as a quad in physical 2, a
// boundary triangle and line (ignored), an unnamed physical 5 on the hex too.
const char* const kMsh22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
2
3 1 "solid"
2 2 "lid"
$EndPhysicalNames
$Comments
anything at all
$EndComments
$Nodes
8
80 0 1 1
10 0 0 0
20 1 0 0
30 1 1 0
40 0 1 0
50 0 0 1
60 1 0 1
70 1 1 1
$EndNodes
$Elements
5
7 5 2 1 1 10 20 30 40 50 60 70 80
8 5 2 5 1 10 20 30 40 50 60 70 80
3 3 2 2 1 50 60 70 80
4 2 2 0 1 10 20 30
5 1 2 0 1 10 20
$EndElements
)";

TEST(GmshReader, Msh22Ascii) {
  const GroupedSoup m = parseGmsh(kMsh22, "hand.msh");
  ASSERT_EQ(m.soup.points.size(), 8u);
  EXPECT_EQ(m.soup.points[0], kernel::Vec3(0, 1, 1));  // file order, not tag order
  ASSERT_EQ(m.soup.hexes.size(), 1u);  // the repeat for physical 5 is merged
  EXPECT_EQ(m.soup.hexes[0], (kernel::HexVertices{1, 2, 3, 4, 5, 6, 7, 0}));
  ASSERT_EQ(m.groups.size(), 3u);
  EXPECT_EQ(m.groups[0], (FileGroup{.name = "solid", .kind = FileGroupKind::Hexes, .members = {0}, .fileId = 1}));
  EXPECT_EQ(m.groups[1], (FileGroup{.name = "lid", .kind = FileGroupKind::Faces, .members = {1}, .fileId = 2}));
  EXPECT_EQ(m.groups[2], (FileGroup{.name = "physical 5", .kind = FileGroupKind::Hexes, .members = {0}, .fileId = 5}));
  std::string notes;
  for (const auto& n : m.notes) notes += n + "\n";
  EXPECT_NE(notes.find("skipped section $Comments"), std::string::npos) << notes;
  EXPECT_NE(notes.find("merged 1 repeated hexahedra"), std::string::npos) << notes;
  EXPECT_NE(notes.find("ignored 1 triangles (type 2)"), std::string::npos) << notes;
  EXPECT_NE(notes.find("ignored 1 lines (type 1)"), std::string::npos) << notes;
}

// The same in binary MSH 2.2, built byte by byte as Gmsh lays it out.
std::string msh22Binary() {
  std::string s = "$MeshFormat\n2.2 1 8\n";
  auto i32 = [&](std::int32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); };
  auto f64 = [&](double v) { s.append(reinterpret_cast<const char*>(&v), 8); };
  i32(1);
  s += "\n$EndMeshFormat\n$PhysicalNames\n1\n2 4 \"lid\"\n$EndPhysicalNames\n$Nodes\n8\n";
  const double corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int i = 0; i < 8; ++i) {
    i32(100 - i);  // descending tags
    for (double c : corners[i]) f64(c);
  }
  s += "\n$EndNodes\n$Elements\n2\n";
  i32(5), i32(1), i32(2);  // one hex, two tags
  i32(1), i32(0), i32(1);
  for (int i = 0; i < 8; ++i) i32(100 - i);
  i32(3), i32(1), i32(2);  // its bottom face, reversed (inward): still that face
  i32(2), i32(4), i32(1);
  for (int i : {0, 1, 2, 3}) i32(100 - i);
  s += "\n$EndElements\n";
  return s;
}

TEST(GmshReader, Msh22Binary) {
  const GroupedSoup m = parseGmsh(msh22Binary(), "hand.msh");
  ASSERT_EQ(m.soup.hexes.size(), 1u);
  EXPECT_EQ(m.soup.hexes[0], (kernel::HexVertices{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.soup.points[6], kernel::Vec3(1, 1, 1));
  ASSERT_EQ(m.groups.size(), 1u);
  EXPECT_EQ(m.groups[0], (FileGroup{.name = "lid", .kind = FileGroupKind::Faces, .members = {0}, .fileId = 4}));
}

// MSH 4.1 as another program may write it: no $Entities, node blocks on several entities,
// tags unordered and sparse (far apart, so the sorted index is used), parametric nodes.
const char* const kMsh41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
2 8 5 9000000000
0 1 0 2
9000000000
5
0 0 0
1 0 0
2 1 1 6
7
8
9
10
11
12
1 1 0 0.5 0.5
0 1 0 0.5 0.5
0 0 1 0.5 0.5
1 0 1 0.5 0.5
1 1 1 0.5 0.5
0 1 1 0.5 0.5
$EndNodes
$Elements
1 1 1 1
3 1 5 1
1 9000000000 5 7 8 9 10 11 12
$EndElements
)";

TEST(GmshReader, Msh41SparseTagsAndParametricNodes) {
  const GroupedSoup m = parseGmsh(kMsh41, "other.msh");
  ASSERT_EQ(m.soup.points.size(), 8u);
  ASSERT_EQ(m.soup.hexes.size(), 1u);
  EXPECT_EQ(m.soup.hexes[0], (kernel::HexVertices{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.soup.points[7], kernel::Vec3(0, 1, 1));
  EXPECT_TRUE(m.groups.empty());
}

TEST(GmshReader, RefusesOtherVolumeElementsWithTheirCounts) {
  std::string text = kMsh22;
  text.replace(text.find("5\n7 5 2"), 7, "7\n7 5 2");
  text.replace(text.find("$EndElements"), 0, "1 4 0 10 20 30 50\n2 4 0 20 30 40 50\n");
  text.replace(text.find("1 4 0"), 0, "");
  try {
    parseGmsh(text, "tets.msh");
    FAIL() << "read a file with tetrahedra";
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 29u) << e.what();
    EXPECT_EQ(e.problem(), "2 tetrahedra (type 4): Hexforge imports hexahedral meshes only");
  }
}

TEST(GmshReader, UnknownSectionsAreSkippedWithANote) {
  std::string text = kMsh22;
  text.insert(text.find("$Nodes"), "$Hexforge\n1 2 3\n$EndHexforge\n$NodeData\n1\n\"u\"\n$EndNodeData\n");
  const GroupedSoup m = parseGmsh(text, "more.msh");
  EXPECT_EQ(m.soup.hexes.size(), 1u);
  EXPECT_NE(std::find(m.notes.begin(), m.notes.end(), "skipped section $Hexforge"), m.notes.end());
}

struct Broken {
  const char* name;
  std::string text;
  std::size_t line;
  const char* problem;  // a substring of FileError::problem()
};

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::vector<Broken> brokenFiles() {
  const std::string ok = kMsh22;
  const std::string bin = msh22Binary();
  const std::string v41 = formatGmsh(test::groupedGrid(), GmshEncoding::Ascii);
  const std::string v41b = formatGmsh(test::groupedGrid(), GmshEncoding::Binary);
  const std::size_t nodesAt = v41b.find("$Nodes\n") + 7;
  std::string hugeBinary = v41b;
  const std::uint64_t huge = 1ull << 40;
  std::memcpy(hugeBinary.data() + nodesAt + 8, &huge, 8);
  std::string nanBinary = v41b;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(nanBinary.data() + nodesAt + 32 + 20 + 36 * 8, &nan, 8);
  const std::string noNodes = replaced(replaced(ok, "$Nodes", "$Junk"), "$EndNodes", "$EndJunk");
  std::string bigEndian = bin;
  bigEndian.replace(bigEndian.find("\n\1\0\0\0"s), 5, "\n\0\0\0\1"s);
  return {
      {"empty", "", 0, "file is empty"},
      {"not msh", "solid cube\n", 1, "not a Gmsh .msh file: expected $MeshFormat, got 'solid'"},
      {"version 4.0", replaced(ok, "2.2 0 8", "4 0 8"), 2, "MSH version '4' is not supported"},
      {"file type", replaced(ok, "2.2 0 8", "2.2 2 8"), 2, "file type 2 is neither 0 (ASCII) nor 1 (binary)"},
      {"no end of format", replaced(ok, "$EndMeshFormat", "$PhysicalNames"), 3,
       "$MeshFormat: expected $EndMeshFormat, got '$PhysicalNames'"},
      {"truncated nodes", ok.substr(0, ok.find("70 1 1 1")), 21, "$Nodes record 8: node tag: file ends here"},
      {"truncated elements", ok.substr(0, ok.find("3 3 2 2")), 27, "$Elements record 3: element tag: file ends here"},
      {"count larger", replaced(ok, "$Nodes\n8", "$Nodes\n9"), 22,
       "$Nodes record 9: node tag: expected a number, found '$EndNodes'"},
      {"count smaller", replaced(ok, "$Nodes\n8", "$Nodes\n7"), 21, "$Nodes: expected $EndNodes, got '70'"},
      {"huge count", replaced(ok, "$Nodes\n8", "$Nodes\n99999999999"), 13,
       "$Nodes: 99999999999 nodes are more than Hexforge's 32-bit ids allow"},
      {"count beyond the file", replaced(ok, "$Nodes\n8", "$Nodes\n99999999"), 13,
       "$Nodes: number of nodes 99999999 is more than the"},
      {"negative count", replaced(ok, "$Nodes\n8", "$Nodes\n-8"), 13, "$Nodes: number of nodes '-8' is negative"},
      {"nan", replaced(ok, "20 1 0 0", "20 nan 0 0"), 16, "$Nodes record 3: coordinate 'nan' is not finite"},
      {"inf", replaced(ok, "20 1 0 0", "20 1 -inf 0"), 16, "$Nodes record 3: coordinate '-inf' is not finite"},
      {"overflow", replaced(ok, "20 1 0 0", "20 1 0 1e999"), 16, "coordinate '1e999' is out of range"},
      {"node tag zero", replaced(ok, "\n10 0 0 0", "\n0 0 0 0"), 14, "$Nodes record 2: node tag 0 (tags start at 1)"},
      {"repeated node tag", replaced(ok, "\n20 1 0 0", "\n10 1 0 0"), 12, "$Nodes: node tag 10 appears twice"},
      {"node tag out of range", replaced(ok, "1 10 20 30 40 50 60 70 80\n8", "1 10 20 30 99 50 60 70 80\n8"), 25,
       "$Elements record 1: node tag 99 is not in $Nodes"},
      {"repeated corner", replaced(ok, "1 10 20 30 40 50 60 70 80\n8", "1 10 20 30 40 50 60 70 10\n8"), 25,
       "$Elements record 1: node tag 10 appears twice"},
      {"unknown type", replaced(ok, "4 2 2 0", "4 99 2 0"), 27, "$Elements record 4: unknown element type 99"},
      {"missing end", replaced(ok, "$EndNodes", "$EndNode"), 22, "$Nodes: expected $EndNodes, got '$EndNode'"},
      {"unterminated section", replaced(ok, "$EndComments", "$EndComment"), 9, "'$Comments' has no $EndComments"},
      {"elements first", replaced(ok, "$Nodes", "$Elements\n0\n$EndElements\n$Nodes"), 12, "$Elements before $Nodes"},
      {"no elements", ok.substr(0, ok.find("$Elements")), 0, "no $Elements section"},
      {"no nodes", noNodes.substr(0, noNodes.find("$Elements")), 0,
       "no $Nodes section"},
      {"second nodes", replaced(ok, "$Elements", "$Nodes\n0\n$EndNodes\n$Elements"), 23, "second $Nodes section"},
      {"not a section", replaced(ok, "$Comments", "Comments"), 9, "expected a section such as $Nodes, got 'Comments'"},
      {"control byte", replaced(ok, "0 1 1\n10", "0 1 1\x01\n10"), 14, "control byte \\x01"},
      {"unterminated name", replaced(ok, "\"lid\"", "\"lid"), 7, "$PhysicalNames entry 2: unterminated name"},
      {"partitioned", replaced(v41, "$Entities", "$PartitionedEntities"), 12, "partitioned meshes"},
      {"4.1 block too big", replaced(v41, "3 1 0 36\n", "3 1 0 37\n"), 23,
       "$Nodes block 1 holds 37 nodes, more than the 36 the section declares"},
      {"4.1 entity missing", replaced(v41, "$Elements\n6 31 1 31\n3 1 5", "$Elements\n6 31 1 31\n3 9 5"), 98,
       "volume entity 9 is not in $Entities"},
      {"4.1 element count", replaced(v41, "$Elements\n6 31 1 31", "$Elements\n6 32 1 32"), 135,
       "$Elements declares 32 elements, its blocks hold 31"},
      {"binary truncated", bin.substr(0, bin.size() - 40), 0, "byte "},
      {"binary huge count", hugeBinary, 0, "$Nodes: 1099511627776 nodes are more than Hexforge's 32-bit ids allow"},
      {"binary nan", nanBinary, 0, "is not finite"},
      {"binary other byte order", bigEndian, 0, "byte 20: binary .msh written with the other byte order"},
  };
}

TEST(GmshReader, BrokenFilesGiveTheirErrors) {
  for (const Broken& b : brokenFiles()) {
    SCOPED_TRACE(b.name);
    try {
      parseGmsh(b.text, "broken.msh");
      ADD_FAILURE() << "parsed without an error";
    } catch (const FileError& e) {
      EXPECT_EQ(e.file(), "broken.msh");
      EXPECT_EQ(e.line(), b.line) << e.what();
      EXPECT_NE(e.problem().find(b.problem), std::string::npos) << e.what();
      for (char c : std::string(e.what())) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << e.what();
    }
  }
}

// Every cut of a file before its last section ends is an error, never a crash or a
// partial mesh; and every single-byte change either reads or is a FileError.
TEST(GmshReader, EveryTruncationAndByteChangeIsHandled) {
  for (GmshEncoding encoding : {GmshEncoding::Ascii, GmshEncoding::Binary}) {
    const std::string bytes = formatGmsh(test::groupedGrid(), encoding);
    const std::size_t end = bytes.rfind("$EndElements");
    for (std::size_t n = 0; n < end; ++n) EXPECT_THROW(parseGmsh(bytes.substr(0, n), "cut.msh"), FileError) << n;
    for (std::size_t i = 0; i < bytes.size(); ++i)
      for (char c : {'\0', '\n', '9', '\xff'}) {
        std::string changed = bytes;
        changed[i] = c;
        try {
          parseGmsh(changed, "changed.msh");
        } catch (const FileError&) {
        }
      }
  }
}

}  // namespace
}  // namespace hexforge::storage
