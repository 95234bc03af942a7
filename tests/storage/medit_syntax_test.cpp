// The layouts real writers (HexBox, Gmsh, MMG, hand edits) produce must all read the same.

#include <cmath>

#include "hexforge/storage/medit.hpp"
#include "test_support.hpp"

namespace hexforge::storage {
namespace {

const std::string kVertices =
    "Vertices\n8\n"
    "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 5\n";
const std::string kHexahedra = "Hexahedra\n1\n1 2 3 4 5 6 7 8 2\n";
const std::string kCanonical =
    "MeshVersionFormatted 2\nDimension 3\n" + kVertices + kHexahedra + "End\n";

MeditMesh expected() {
  MeditMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.vertexRefs = {0, 0, 0, 0, 0, 0, 0, 5};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  m.hexRefs = {2};
  return m;
}

MeditMesh parse(const std::string& text) { return parseMedit(text, "test.mesh"); }

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

TEST(MeditSyntax, Canonical) { EXPECT_EQ(parse(kCanonical), expected()); }

TEST(MeditSyntax, CrlfLineEnds) {
  EXPECT_EQ(parse(replaceAll(kCanonical, "\n", "\r\n")), expected());
}

TEST(MeditSyntax, CrlfKeepsLineNumbersRight) {
  const std::string bad =
      replaceAll(replaceAll(kCanonical, "5 6 7 8 2", "5 6 7 9 2"), "\n", "\r\n");
  try {
    parse(bad);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 15u) << e.what();
  }
}

TEST(MeditSyntax, TabsAndRepeatedBlanks) {
  EXPECT_EQ(parse(replaceAll(kCanonical, " ", " \t  \t")), expected());
}

TEST(MeditSyntax, Comments) {
  const std::string text =
      "# written by hand\nMeshVersionFormatted 2 # ASCII\n#\nDimension 3\n" +
      replaceAll(kVertices, "1 1 1 0\n", "1 1 # a comment between numbers\n1 0\n") +
      "# the hexes\n" + replaceAll(kHexahedra, " 2\n", " 2#no blank before it\n") + "End # done\n";
  EXPECT_EQ(parse(text), expected());
}

TEST(MeditSyntax, KeywordsInAnyOrder) {
  EXPECT_EQ(parse(kHexahedra + "Dimension 3\n" + kVertices + "MeshVersionFormatted 2\n"),
            expected());
}

TEST(MeditSyntax, NumbersSplitAcrossLines) {
  // Gmsh writes "Dimension\n3"; any blank may be a newline.
  EXPECT_EQ(parse(replaceAll(kCanonical, " ", "\n")), expected());
  EXPECT_EQ(parse(replaceAll(kCanonical, "\n", " ")), expected());
}

TEST(MeditSyntax, EndIsOptionalAndEndsTheFile) {
  EXPECT_EQ(parse(replaceAll(kCanonical, "End\n", "")), expected());
  EXPECT_EQ(parse(kCanonical + "whatever follows End is not read\n\x01"), expected());
}

TEST(MeditSyntax, AllVersionsAndNoVersion) {
  for (const char* v : {"1", "2", "3", "4"})
    EXPECT_EQ(parse(replaceAll(kCanonical, "Formatted 2", std::string("Formatted ") + v)),
              expected())
        << v;
  EXPECT_EQ(parse(replaceAll(kCanonical, "MeshVersionFormatted 2\n", "")), expected());
}

TEST(MeditSyntax, NumberSpellings) {
  std::string text = replaceAll(kCanonical, "0 1 1 5\n", "0.0e0 +1 1.0E+00 +5\n");
  text = replaceAll(text, "1 0 1 0\n", ".1e1 -0 10e-1 0\n");
  const MeditMesh m = parse(text);
  EXPECT_EQ(m, expected());
  EXPECT_TRUE(std::signbit(m.vertices[5][1]));
}

TEST(MeditSyntax, ByteOrderMark) { EXPECT_EQ(parse("\xEF\xBB\xBF" + kCanonical), expected()); }

// Quadrilaterals are kept (their refs are side sets), everything else is skipped.
TEST(MeditSyntax, SkippedSectionsAreCheckedAndRecorded) {
  const std::string text = "MeshVersionFormatted 2\nDimension\n3\n" + kVertices +
                           "Identifier\n\"made by hand\"\nGeometry\nmodel.mesh\n"
                           "Edges\n1\n1 2 0\n"
                           "Triangles\n1\n1 2 3 0\n"
                           "Quadrilaterals\n2\n1 2 3 4 1\n5 6 7 8 1\n"
                           "Tetrahedra\n0\n"
                           "Prisms\n1\n1 2 3 4 5 6 0\n"
                           "Pyramids\n1\n1 2 3 4 5 0\n"
                           "Corners 2 1 2\nRidges 1 1\nRequiredVertices 1 3\n"
                           "RequiredEdges 1 1\nRequiredTriangles 1 1\nRequiredQuadrilaterals 1 2\n"
                           "Normals\n1\n0 0 1\nTangents\n1\n1 0 0\n"
                           "NormalAtVertices\n1\n1 1\nTangentAtVertices\n1\n2 1\n" +
                           kHexahedra + "End\n";
  const MeditMesh m = parse(text);
  MeditMesh want = expected();
  want.quads = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  want.quadRefs = {1, 1};
  want.skippedSections = {"Identifier ('made by hand')",
                          "Geometry ('model.mesh')",
                          "Edges (1)",
                          "Triangles (1)",
                          "Tetrahedra (0)",
                          "Prisms (1)",
                          "Pyramids (1)",
                          "Corners (2)",
                          "Ridges (1)",
                          "RequiredVertices (1)",
                          "RequiredEdges (1)",
                          "RequiredTriangles (1)",
                          "RequiredQuadrilaterals (1)",
                          "Normals (1)",
                          "Tangents (1)",
                          "NormalAtVertices (1)",
                          "TangentAtVertices (1)"};
  EXPECT_EQ(m, want);
}

TEST(MeditSyntax, SkippedSectionWithWrongArityIsAnError) {
  // Quadrilaterals have 4 indices and a ref: a record of 4 shifts everything after it.
  const std::string text = "MeshVersionFormatted 2\nDimension 3\n" + kVertices +
                           "Quadrilaterals\n2\n1 2 3 4\n5 6 7 8\n" + kHexahedra;
  EXPECT_THROW(parse(text), FileError);
  // Pyramids are still skipped, and checked the same way.
  EXPECT_THROW(parse("MeshVersionFormatted 2\nDimension 3\n" + kVertices + "Pyramids\n1\n1 2 3 4 5\n" + kHexahedra),
               FileError);
}

TEST(MeditSyntax, QuadrilateralIndicesAreChecked) {
  try {
    parse("MeshVersionFormatted 2\nDimension 3\n" + kVertices + "Quadrilaterals\n2\n1 2 3 4 1\n5 6 9 8 1\n" +
          kHexahedra);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 16u);
    EXPECT_EQ(e.problem(), "Quadrilaterals record 2: vertex index 9 out of range 1..8");
  }
  EXPECT_THROW(parse("MeshVersionFormatted 2\nDimension 3\n" + kVertices + "Quadrilaterals\n1\n1 2 2 4 1\n" +
                     kHexahedra),
               FileError);
}

TEST(MeditSyntax, ErrorsNameTheSource) {
  try {
    parseMedit("Dimension 3\n", "dir/some model.mesh");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), "dir/some model.mesh");
    EXPECT_EQ(std::string(e.what()).find("dir/some model.mesh: "), 0u) << e.what();
  }
}

}  // namespace
}  // namespace hexforge::storage
