// Broken target files are refused with a FileError that names the line (text formats) or
// the byte (binary formats) of the problem, and nothing is returned.

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "hexforge/storage/target_surface.hpp"
#include "target_files.hpp"

namespace hexforge::storage {
namespace {

struct BrokenCase {
  const char* name;
  TargetFormat format;
  std::string bytes;
  std::size_t line;     // FileError::line(); 0 for byte positions and whole-file problems
  const char* problem;  // a part of FileError::problem()
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string binaryStlWithNanAt(std::size_t triangle, int corner, int axis) {
  std::string bytes = test::toBinaryStl(test::box());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + 84 + 50 * triangle + 12 + 12 * corner + 4 * axis, &nan, 4);
  return bytes;
}

std::vector<BrokenCase> brokenCases() {
  const auto box = test::box();
  const std::string obj = test::toObj(box), off = test::toOff(box), stla = test::toAsciiStl(box),
                    stlb = test::toBinaryStl(box), ply = test::toAsciiPly(box), plyb = test::toBinaryPly(box);
  test::PolygonSurface flat{.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, .faces = {{0, 1, 2}, {2, 1, 0}}};
  return {
      {"obj_empty", TargetFormat::Obj, "", 0, "file is empty"},
      {"obj_nan", TargetFormat::Obj, replaced(obj, "v 2 1 0.5", "v 2 nan 0.5"), 9, "not finite"},
      {"obj_inf", TargetFormat::Obj, replaced(obj, "v 2 1 0.5", "v 2 1 inf"), 9, "not finite"},
      {"obj_float_overflow", TargetFormat::Obj, replaced(obj, "v 2 1 0.5", "v 2 1 1e39"), 9, "range of a float"},
      {"obj_index_out_of_range", TargetFormat::Obj, replaced(obj, "f 5 6 7 8", "f 5 6 7 9"), 12, "names vertex 9"},
      {"obj_text", TargetFormat::Obj, "hello world\n", 1, "unknown OBJ statement 'hello'"},
      {"obj_binary", TargetFormat::Obj, stlb, 1, "control byte"},
      {"obj_no_faces", TargetFormat::Obj, "v 0 0 0\n", 0, "no faces"},
      {"off_truncated", TargetFormat::Off, off.substr(0, off.rfind("4 3 0")), 15, "file ends before face 6 of 6"},
      {"off_absurd_counts", TargetFormat::Off, replaced(off, "8 6 0", "800000000 6 0"), 2, "cannot fit"},
      {"off_index_out_of_range", TargetFormat::Off, replaced(off, "4 3 0 4 7", "4 3 0 4 8"), 16, "corner 8 is not a vertex"},
      {"off_wrong_format", TargetFormat::Off, obj, 1, "expected 'OFF'"},
      {"off_comment", TargetFormat::Off, replaced(off, "8 6 0\n", "8 6 0\n# points\n"), 3, "comment"},
      {"off_face_colour", TargetFormat::Off, replaced(off, "4 3 0 4 7", "4 3 0 4 7 1 0 0"), 16, "nothing else"},
      {"off_trailing", TargetFormat::Off, off + "1 2 3\n", 17, "after the last face"},
      {"stl_ascii_no_endsolid", TargetFormat::Stl, replaced(stla, "endsolid box\n", ""), 85, "without 'endsolid'"},
      {"stl_ascii_garbage", TargetFormat::Stl, "solid x\nhello\n", 2, "expected 'facet normal'"},
      {"stl_ascii_nan", TargetFormat::Stl, replaced(stla, "vertex 0 0 0", "vertex 0 0 nan"), 4, "not finite"},
      {"stl_binary_truncated", TargetFormat::Stl, stlb.substr(0, stlb.size() - 7), 0, "byte 80: binary STL declares 12 triangles"},
      {"stl_binary_absurd_count", TargetFormat::Stl, replaced(stlb, std::string("\x0c\0\0\0", 4), "\xff\xff\xff\x0f"), 0,
       "byte 80"},
      {"stl_binary_nan", TargetFormat::Stl, binaryStlWithNanAt(3, 1, 2), 0, "byte 266: triangle 4 has a non-finite"},
      {"stl_short", TargetFormat::Stl, "abc", 0, "byte 3: file ends inside the 84-byte binary STL header"},
      {"ply_empty_body", TargetFormat::Ply, ply.substr(0, ply.find("end_header\n") + 11), 10, "cannot fit"},
      {"ply_truncated", TargetFormat::Ply, ply.substr(0, ply.rfind("4 3 0")), 23, "file ends before face 6 of 6"},
      {"ply_nan", TargetFormat::Ply, replaced(ply, "2 1 0.5", "2 nan 0.5"), 17, "not finite"},
      {"ply_absurd_count", TargetFormat::Ply, replaced(ply, "element vertex 8", "element vertex 4000000000"), 10, "cannot fit"},
      {"ply_binary_truncated", TargetFormat::Ply, plyb.substr(0, plyb.size() - 3), 0, "byte"},
      {"ply_binary_index", TargetFormat::Ply, plyb.substr(0, plyb.size() - 4) + std::string("\x09\0\0\0", 4), 0,
       "corner 9 is not a vertex"},
      {"ply_big_endian", TargetFormat::Ply, replaced(ply, "ascii", "binary_big_endian"), 2, "big-endian"},
      {"ply_wrong_format", TargetFormat::Ply, off, 1, "not a PLY file"},
      {"zero_area_only", TargetFormat::Off, test::toOff(flat), 0, "every triangle has zero area"},
  };
}

TEST(TargetBroken, EveryBrokenFileIsRefusedWithItsPosition) {
  for (const BrokenCase& c : brokenCases()) {
    SCOPED_TRACE(c.name);
    try {
      (void)parseTargetSurface(c.bytes, c.format, std::string(c.name));
      ADD_FAILURE() << "accepted";
    } catch (const FileError& e) {
      EXPECT_EQ(e.file(), c.name);
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.problem().find(c.problem), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hexforge::storage
