// Target surfaces: every format gives the same triangles for the same surface, the reader
// is deterministic, and the report counts holes, non-manifold edges, degenerate, duplicate
// and dropped faces.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hexforge/storage/target_surface.hpp"
#include "target_files.hpp"

namespace hexforge::storage {
namespace {

using test::PolygonSurface;

// Triangles as corner coordinates: formats with a vertex list keep the file's numbering,
// STL merges corners in order of first appearance, so indices may differ but corners not.
std::vector<std::array<kernel::Vec3, 3>> corners(const TargetSurface& s) {
  std::vector<std::array<kernel::Vec3, 3>> out;
  for (const auto& t : s.triangles) out.push_back({s.points[t[0]], s.points[t[1]], s.points[t[2]]});
  return out;
}

struct FormatCase {
  const char* name;
  TargetFormat format;
  std::string (*write)(const PolygonSurface&);
};

const FormatCase kFormats[] = {
    {"obj", TargetFormat::Obj, test::toObj},          {"off", TargetFormat::Off, test::toOff},
    {"ascii_stl", TargetFormat::Stl, test::toAsciiStl}, {"binary_stl", TargetFormat::Stl, test::toBinaryStl},
    {"ascii_ply", TargetFormat::Ply, test::toAsciiPly}, {"binary_ply", TargetFormat::Ply, test::toBinaryPly},
};

TEST(TargetFormats, EveryFormatGivesTheSameTriangles) {
  const PolygonSurface box = test::box();
  TargetSurface expected;
  expected.points = box.points;
  expected.triangles = test::fan(box);
  for (const FormatCase& f : kFormats) {
    SCOPED_TRACE(f.name);
    const TargetRead read = parseTargetSurface(f.write(box), f.format, std::string("box.") + f.name);
    EXPECT_EQ(read.surface.triangles.size(), 12u);
    EXPECT_EQ(corners(read.surface), corners(expected));
    EXPECT_EQ(read.report.boundaryLoops, 0u);
    EXPECT_EQ(read.report.nonManifoldEdges, 0u);
    EXPECT_EQ(read.report.degenerateTriangles, 0u);
    EXPECT_EQ(read.report.duplicateTriangles, 0u);
    EXPECT_EQ(read.report.droppedFaces, 0u);
    EXPECT_TRUE(read.report.notes.empty()) << read.report.notes.front();
    // Formats with a vertex list keep its numbering exactly.
    if (f.format != TargetFormat::Stl) {
      EXPECT_EQ(read.surface, expected);
    }
  }
}

TEST(TargetFormats, SameFileGivesTheSameArraysBitForBit) {
  const PolygonSurface box = test::box();
  for (const FormatCase& f : kFormats) {
    SCOPED_TRACE(f.name);
    const std::string bytes = f.write(box);
    EXPECT_EQ(parseTargetSurface(bytes, f.format, "a").surface, parseTargetSurface(bytes, f.format, "b").surface);
  }
}

TEST(TargetFormats, ReadsFilesByExtensionCaseInsensitively) {
  const auto dir = std::filesystem::temp_directory_path() / ("hexforge-targets-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "Box.STL";
  std::ofstream(path, std::ios::binary) << test::toBinaryStl(test::box());
  const TargetRead read = readTargetSurface(path);
  EXPECT_EQ(read.surface.triangles.size(), 12u);
  EXPECT_EQ(read.surface.points.size(), 8u);      // merged: 36 corners, 8 points
  EXPECT_EQ(read.report.mergedCorners, 36u - 8u);
  EXPECT_EQ(targetFormatOf("a.Obj"), TargetFormat::Obj);
  EXPECT_EQ(targetFormatOf("a.ply"), TargetFormat::Ply);
  EXPECT_FALSE(targetFormatOf("a.mesh"));
  EXPECT_THROW(readTargetSurface(dir / "missing.obj"), FileError);
  std::filesystem::remove_all(dir);
}

TEST(TargetReport, CountsHolesNonManifoldEdgesDegenerateAndDuplicateTriangles) {
  PolygonSurface open = test::box();
  open.faces.pop_back();  // one quad missing: one hole
  EXPECT_EQ(parseTargetSurface(test::toObj(open), TargetFormat::Obj, "open.obj").report.boundaryLoops, 1u);

  PolygonSurface odd = test::box();
  odd.points.push_back({1, -1, 0.25});
  odd.faces.push_back({0, 1, 8});      // a fin on edge 0-1: used by three triangles
  odd.faces.push_back({4, 5, 6, 7});   // the top quad again: two duplicate triangles
  odd.faces.push_back({0, 1, 1, 1});   // collapses to two corners: dropped
  odd.points.push_back({1, 0, 0});
  odd.faces.push_back({0, 9, 1});      // on the edge 0-1: zero area
  const TargetRead read = parseTargetSurface(test::toOff(odd), TargetFormat::Off, "odd.off");
  EXPECT_GE(read.report.nonManifoldEdges, 1u);
  EXPECT_EQ(read.report.duplicateTriangles, 2u);
  EXPECT_EQ(read.report.droppedFaces, 1u);
  EXPECT_EQ(read.report.degenerateTriangles, 1u);
  EXPECT_GE(read.report.notes.size(), 4u);
  for (const auto& note : read.report.notes) EXPECT_FALSE(note.empty());
}

TEST(TargetFormats, ObjWithAMaterialLibraryReads) {
  // OpenMesh would open the named file; the reader turns the line into a comment first
  // (target_reader.cpp), so what that file holds cannot matter.
  const std::string obj = "mtllib /etc/passwd\nusemtl x\n" + test::toObj(test::box());
  const TargetRead read = parseTargetSurface(obj, TargetFormat::Obj, "m.obj");
  EXPECT_EQ(read.surface.triangles.size(), 12u);
}

TEST(TargetReport, ObjFacesOpenMeshDropsAreCountedAsDropped) {
  PolygonSurface s = test::box();
  s.faces.push_back({0, 0, 1});  // OpenMesh's OBJ reader leaves this face out itself
  const TargetRead read = parseTargetSurface(test::toObj(s), TargetFormat::Obj, "s.obj");
  EXPECT_EQ(read.surface.triangles.size(), 12u);
  EXPECT_EQ(read.report.droppedFaces, 1u);
}

}  // namespace
}  // namespace hexforge::storage
