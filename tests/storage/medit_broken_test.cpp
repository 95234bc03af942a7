// Every file in broken/ must fail with a FileError that names the right line and problem.

#include <fstream>
#include <set>
#include <unistd.h>

#include "hexforge/storage/medit.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "test_support.hpp"

namespace hexforge::storage {
namespace {

struct Broken {
  const char* file;
  std::size_t line;     // 0 = about the whole file
  const char* problem;  // a substring of FileError::problem()
};

const Broken kBroken[] = {
    {"truncated_vertices.mesh", 9, "Vertices: expected 8 records, file ends after 5"},
    {"truncated_mid_record.mesh", 10, "Vertices: expected 8 records, file ends after 5"},
    {"truncated_hexahedra.mesh", 15, "Hexahedra: expected 2 records, file ends after 1"},
    {"truncated_after_keyword.mesh", 13, "Hexahedra: file ends before the count"},
    {"skipped_section_truncated.mesh", 18, "Quadrilaterals: expected 2 records, file ends after 1"},
    {"count_larger_than_records.mesh", 13,
     "Vertices: expected 9 records, found 'Hexahedra' after 8"},
    {"count_smaller_than_records.mesh", 12,
     "expected a keyword, got the number '0' (does the count of Vertices at line 3 match"},
    {"bad_count.mesh", 4, "Vertices: expected the count, got 'eight'"},
    {"negative_count.mesh", 4, "Vertices: negative count -8"},
    {"huge_count.mesh", 13, "Vertices: expected 4000000000 records, found 'Hexahedra' after 8"},
    {"count_too_large.mesh", 4, "Vertices: count 999999999999 is too large (at most 4294967295)"},
    {"count_overflow.mesh", 4, "Vertices: count '99999999999999999999999' is out of range"},
    {"index_out_of_range.mesh", 15, "Hexahedra record 1: vertex index 99 out of range 1..8"},
    {"index_zero.mesh", 15, "Hexahedra record 1: vertex index 0 out of range 1..8"},
    {"index_negative.mesh", 15, "Hexahedra record 1: vertex index -5 out of range 1..8"},
    {"index_overflow.mesh", 15,
     "Hexahedra record 1: vertex index '99999999999999999999' is out of the 64-bit integer range"},
    {"index_not_integer.mesh", 15,
     "Hexahedra record 1: expected an integer (vertex index), got '4.0'"},
    {"index_out_of_range_hexahedra_first.mesh", 7,
     "Hexahedra record 2: vertex index 42 out of range 1..8"},
    {"repeated_vertex.mesh", 15, "Hexahedra record 1: vertex 3 appears twice (corners 3 and 8)"},
    {"nan_coordinate.mesh", 7, "Vertices record 3: coordinate 'nan' is not finite"},
    {"inf_coordinate.mesh", 9, "Vertices record 5: coordinate '-inf' is not finite"},
    {"coordinate_overflow.mesh", 11,
     "Vertices record 7: coordinate '1e999' is out of the range of a double"},
    {"non_numeric_coordinate.mesh", 6,
     "Vertices record 2: expected a number (coordinate), got '1.0abc'"},
    {"ref_overflow.mesh", 12, "Vertices record 8: reference 3000000000 does not fit in 32 bits"},
    {"missing_hexahedra.mesh", 0, "no Hexahedra section; the file has Quadrilaterals (1)"},
    {"missing_vertices.mesh", 0, "no Vertices section"},
    {"missing_dimension.mesh", 0, "no Dimension keyword"},
    {"unknown_keyword.mesh", 3, "unknown keyword 'Vertexes'"},
    {"lowercase_keyword.mesh", 13,
     "unknown keyword 'hexahedra' (keywords are case-sensitive: 'Hexahedra')"},
    {"dimension2.mesh", 2, "Dimension 2 is not supported"},
    {"bad_version.mesh", 1, "MeshVersionFormatted 7 is not supported"},
    {"duplicate_vertices.mesh", 16, "second Vertices section (the first is at line 3)"},
    {"duplicate_hexahedra.mesh", 17, "second Hexahedra section (the first is at line 13)"},
    {"binary_garbage.mesh", 6, "control byte \\x00"},
    {"binary_meshb.mesh", 0, "binary MEDIT (.meshb) is not supported"},
    {"empty.mesh", 0, "file is empty"},
    {"only_comments.mesh", 0, "file is empty"},
    {"unterminated_string.mesh", 4, "Identifier: unterminated string"},
};

TEST(MeditBroken, EachFileGivesItsError) {
  for (const Broken& b : kBroken) {
    SCOPED_TRACE(b.file);
    const auto path = test::brokenDir() / b.file;
    ASSERT_TRUE(std::filesystem::exists(path));
    try {
      readMedit(path);
      ADD_FAILURE() << "parsed without an error";
    } catch (const FileError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_EQ(e.line(), b.line) << e.what();
      EXPECT_NE(e.problem().find(b.problem), std::string::npos) << e.what();
      // One line, printable: the CLI prints it as is.
      for (char c : std::string(e.what())) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << e.what();
    }
  }
}

TEST(MeditBroken, EveryFileInTheCorpusHasAnExpectation) {
  std::set<std::string> listed;
  for (const Broken& b : kBroken) listed.insert(b.file);
  for (const auto& entry : std::filesystem::directory_iterator(test::brokenDir()))
    EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path();
}

// A corrupt count must not turn into a large allocation before the records run out.
TEST(MeditBroken, HugeCountsAllocateNothingBig) {
  for (const char* count : {"4294967295", "4000000000"}) {
    const std::string text = std::string("Dimension 3\nVertices\n") + count + "\n0 0 0 0\n" +
                             "Hexahedra " + count + " 1 2 3 4 5 6 7 8 0\n";
    EXPECT_THROW(parseMedit(text, "huge.mesh"), FileError);
  }
}

}  // namespace
}  // namespace hexforge::storage

namespace {

// A hex written in mirrored node order (top first) is refused by every reader's glue,
// naming the hexahedron in file order; nothing is imported.
TEST(MeshFilesInsideOut, AMirroredHexIsRefusedNamingIt) {
  const auto dir = std::filesystem::temp_directory_path() / ("hexforge-insideout-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string text =
      "MeshVersionFormatted 2\nDimension 3\nVertices\n12\n"
      "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
      "2 0 0 0\n2 1 0 0\n2 0 1 0\n2 1 1 0\n"
      "Hexahedra\n2\n1 2 3 4 5 6 7 8 0\n6 11 12 7 2 9 10 3 0\nEnd\n";
  std::ofstream(dir / "mirrored.mesh") << text;
  try {
    (void)hexforge::storage::loadMesh(dir / "mirrored.mesh");
    ADD_FAILURE() << "expected a refusal";
  } catch (const hexforge::storage::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("hexahedron 2 (in file order, from 1) is inside out"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
