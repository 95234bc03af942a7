// VTK readers: Hexforge's own files back bit for bit with their groups, what meshio writes
// (ascii, base64, zlib; legacy 4.2 and 5.1), and damaged input refused with a FileError
// naming the line.

#include <cstdlib>

#include "format_test_mesh.hpp"
#include "hexforge/storage/vtk.hpp"
#include "meshio_dump.hpp"
#include "test_support.hpp"

namespace hexforge::storage {
namespace {

void expectSameMesh(const GroupedSoup& want, const GroupedSoup& got) {
  test::expectSamePoints(want.soup, got.soup);
  EXPECT_EQ(want.soup.hexes, got.soup.hexes);
  test::expectSameGroups(want.groups, got.groups);
}

class VtkFormats : public ::testing::TestWithParam<const char*> {};

TEST_P(VtkFormats, GridRoundTripKeepsPointsHexesAndGroups) {
  const GroupedSoup m = test::threeGroupGrid();
  const test::ScratchDir dir;
  const auto file = dir / (std::string("grid.") + GetParam());
  test::formatNamed(GetParam()).write(file, m);
  const GroupedSoup back = test::formatNamed(GetParam()).read(file);
  expectSameMesh(m, back);
  EXPECT_TRUE(back.notes.empty()) << back.notes.front();
}

TEST_P(VtkFormats, ModelRoundTrip) {
  HEXFORGE_REQUIRE_MODELS();
  GroupedSoup m = test::formatNamed("medit").read(test::modelsDir() / "Cogwheel1.mesh");
  const auto n = static_cast<std::uint32_t>(m.soup.hexes.size());
  FileGroup some{.name = "every third", .kind = FileGroupKind::Hexes}, faces{.name = "faces 1 and 4", .kind = FileGroupKind::Faces};
  for (std::uint32_t h = 0; h < n; h += 3) some.members.push_back(h);
  for (std::uint32_t h = 0; h < n; h += 5) faces.members.insert(faces.members.end(), {h * 6 + 1, h * 6 + 4});
  m.groups = {some, faces, {.name = "origin-ish", .kind = FileGroupKind::Vertices, .members = {1, 2, 3}}};
  const test::ScratchDir dir;
  const auto file = dir / (std::string("cog.") + GetParam());
  test::formatNamed(GetParam()).write(file, m);
  expectSameMesh(m, test::formatNamed(GetParam()).read(file));
}

TEST_P(VtkFormats, GroupNamesThatCollideAreRefused) {
  GroupedSoup m = test::threeGroupGrid();
  m.groups[1].name = "left";  // a face group named like the hex group: both cell arrays
  const test::ScratchDir dir;
  EXPECT_THROW(test::formatNamed(GetParam()).write(dir / (std::string("x.") + GetParam()), m), FileError);
}

INSTANTIATE_TEST_SUITE_P(LegacyAndXml, VtkFormats, ::testing::Values("vtk", "vtu"));

TEST(VtkMeshioGroups, MeshioReadsTheGroupArrays) {
  const GroupedSoup m = test::threeGroupGrid();
  const test::ScratchDir dir;
  const auto file = dir / "grid.vtu";
  test::formatNamed("vtu").write(file, m);
  const auto d = test::readWithMeshioSets(file, dir);
  ASSERT_EQ(d.cells.size(), 1u);
  EXPECT_EQ(d.cells[0].first, "hexahedron");
  EXPECT_EQ(d.cells[0].second, m.soup.hexes);
  ASSERT_EQ(d.points.size(), m.soup.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(d.points[i][k]), std::bit_cast<std::uint64_t>(m.soup.points[i][k]));
  std::vector<double> left(12, 0.0), bottom(12, 0.0), right(m.soup.points.size(), 0.0);
  for (auto h : m.groups[0].members) left[h] = 1;
  for (auto f : m.groups[1].members) bottom[f / 6] += 1 << (f % 6);
  for (auto v : m.groups[2].members) right[v] = 1;
  EXPECT_EQ(d.cellData.at("left"), left);
  EXPECT_EQ(d.cellData.at("bottom"), bottom);
  EXPECT_EQ(d.pointData.at("right end"), right);
  EXPECT_EQ(d.cellData.count("scaled_jacobian"), 1u);
}

class MeshioWrites : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(MeshioWrites, HexforgeReadsItBack) {
  const auto [mode, extension] = GetParam();
  const GroupedSoup m = test::threeGroupGrid();
  const test::ScratchDir dir;
  const auto ours = dir / "ours.vtu";
  test::formatNamed("vtu").write(ours, m);
  const auto theirs = dir / (std::string("theirs.") + extension);
  const std::string command = std::string("/usr/bin/python3 '") + HEXFORGE_MESHIO_REWRITE_SCRIPT + "' '" + ours.string() +
                              "' '" + theirs.string() + "' " + mode + " 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const GroupedSoup back = test::formatNamed(extension).read(theirs);
  GroupedSoup want = m;
  if (std::string(mode).starts_with("legacy"))
    for (auto& g : want.groups) std::replace(g.name.begin(), g.name.end(), ' ', '_');
  if (std::string(mode) == "ascii") {
    // meshio writes ASCII floats with 12 significant digits: close, not bit for bit.
    ASSERT_EQ(back.soup.points.size(), m.soup.points.size());
    for (std::size_t i = 0; i < m.soup.points.size(); ++i)
      EXPECT_LT((back.soup.points[i] - m.soup.points[i]).norm(), 1e-11) << i;
    want.soup.points = back.soup.points;
  }
  expectSameMesh(want, back);
}

INSTANTIATE_TEST_SUITE_P(Modes, MeshioWrites,
                         ::testing::Values(std::pair{"zlib", "vtu"}, std::pair{"binary", "vtu"}, std::pair{"ascii", "vtu"},
                                           std::pair{"legacy42", "vtk"}, std::pair{"legacy51", "vtk"}));

// --- bad input ---

const std::string kLegacy =
    "# vtk DataFile Version 4.2\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n"
    "POINTS 8 double\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";

std::pair<std::size_t, std::string> legacyProblem(const std::string& text) {
  try {
    parseVtkLegacy(text, "bad.vtk");
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), "bad.vtk");
    return {e.line(), e.problem()};
  }
  ADD_FAILURE() << "parsed:\n" << text;
  return {};
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(VtkLegacyBroken, ReadsTheFixture) {
  const GroupedSoup m = parseVtkLegacy(kLegacy, "ok.vtk");
  EXPECT_EQ(m.soup.hexes.size(), 1u);
  EXPECT_TRUE(m.groups.empty());
}

TEST(VtkLegacyBroken, Errors) {
  using P = std::pair<std::size_t, std::string>;
  // Blanks pad the cut text so that the declared sizes still fit in what is left.
  EXPECT_EQ(legacyProblem(kLegacy.substr(0, kLegacy.find("5 6 7")) + std::string(20, ' ')).second,
            "file ends before a point index");
  // Cut in the points: the count is more than the rest of the text can hold.
  EXPECT_EQ(legacyProblem(kLegacy.substr(0, kLegacy.find("1 1 1"))),
            (P{5, "POINTS count 8 is more than the rest of the file can hold"}));
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "0 1 1\n", "0 1 nan\n")), (P{13, "POINTS coordinate 'nan' is not finite"}));
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "0 1 1\n", "0 1 inf\n")), (P{13, "POINTS coordinate 'inf' is not finite"}));
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "8 0 1 2 3 4 5 6 7", "8 0 1 2 3 4 5 6 8")),
            (P{14, "CELLS: cell 0: point index 8 out of range 0..7"}));
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "CELL_TYPES 1\n12", "CELL_TYPES 1\n10")).second,
            "CELLS: 1 of the 1 cells are not hexahedra (the first is VTK type 10, tetra): Hexforge reads hexahedra (type "
            "12) only");
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "POINTS 8", "POINTS 99999999999")).second,
            "POINTS count 99999999999 is too large (at most 4294967295)");
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "POINTS 8", "POINTS 4000000000")).second,
            "POINTS count 4000000000 is more than the rest of the file can hold");
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "CELLS 1 9", "CELLS 1 10")).second,
            "CELLS: declared size 10 but the cells hold 9");
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "ASCII", "BINARY")),
            (P{3, "binary legacy VTK is not supported; write ASCII legacy files or .vtu"}));
  EXPECT_EQ(legacyProblem("hello\n").first, 1u);
  EXPECT_EQ(legacyProblem(replaced(kLegacy, "UNSTRUCTURED_GRID", "POLYDATA")).second,
            "DATASET POLYDATA is not supported: Hexforge reads UNSTRUCTURED_GRID hexahedra");
  EXPECT_EQ(legacyProblem(kLegacy + "CELL_DATA 2\n"), (P{18, "CELL_DATA 2 does not match the 1 cells"}));
  EXPECT_EQ(legacyProblem(kLegacy + "CELL_DATA 1\nSCALARS a int 1\nLOOKUP_TABLE default\n").second,
            "array 'a' is longer than the rest of the file");
  EXPECT_EQ(legacyProblem(kLegacy + "CELL_DATA 1\nSCALARS a int 2\nLOOKUP_TABLE default\n1" + std::string(20, ' ')).second,
            "file ends before a value of 'a'");
  EXPECT_EQ(legacyProblem(kLegacy + "WHATEVER 3\n"), (P{18, "unknown or unsupported keyword 'WHATEVER'"}));
  // Two cell kinds, one of them a hexahedron.
  const std::string mixed =
      replaced(replaced(kLegacy, "CELLS 1 9\n", "CELLS 2 14\n4 0 1 2 4\n"), "CELL_TYPES 1\n12", "CELL_TYPES 2\n10 12");
  EXPECT_NE(legacyProblem(mixed).second.find("1 of the 2 cells are not hexahedra"), std::string::npos);
}

TEST(VtkLegacyBroken, OtherArraysAreIgnoredWithANote) {
  const GroupedSoup m =
      parseVtkLegacy(kLegacy + "CELL_DATA 1\nSCALARS material int 1\nLOOKUP_TABLE default\n3\n"
                               "POINT_DATA 8\nVECTORS v double\n1 2 3 1 2 3 1 2 3 1 2 3 1 2 3 1 2 3 1 2 3 1 2 3\n",
                     "notes.vtk");
  EXPECT_TRUE(m.groups.empty());
  ASSERT_EQ(m.notes.size(), 2u);
  EXPECT_EQ(m.notes[0], "ignored cell data 'material' (Int32): not a Hexforge group array");
  EXPECT_EQ(m.notes[1], "ignored point data 'v' (Float64, 3 components): not a Hexforge group array");
}

TEST(VtkLegacyBroken, DatasetFieldDataIsSkippedWithANote) {
  const GroupedSoup m = parseVtkLegacy(replaced(kLegacy, "UNSTRUCTURED_GRID\n", "UNSTRUCTURED_GRID\nFIELD FieldData 1\nTIME 1 1 double\n0.5\n"),
                                       "field.vtk");
  EXPECT_EQ(m.soup.hexes.size(), 1u);
  EXPECT_EQ(m.notes, (std::vector<std::string>{"ignored dataset field data 'TIME'"}));
}

const std::string kVtu =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "<UnstructuredGrid>\n<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n"
    "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
    "0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n</DataArray>\n</Points>\n"
    "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>\n"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray>\n</Cells>\n"
    "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";

std::pair<std::size_t, std::string> vtuProblem(const std::string& text) {
  try {
    parseVtu(text, "bad.vtu");
  } catch (const FileError& e) {
    return {e.line(), e.problem()};
  }
  ADD_FAILURE() << "parsed:\n" << text;
  return {};
}

TEST(VtuBroken, ReadsTheFixture) { EXPECT_EQ(parseVtu(kVtu, "ok.vtu").soup.hexes.size(), 1u); }

TEST(VtuBroken, Errors) {
  using P = std::pair<std::size_t, std::string>;
  EXPECT_FALSE(vtuProblem(kVtu.substr(0, kVtu.size() / 2)).second.empty());
  EXPECT_EQ(vtuProblem(replaced(kVtu, "0 1 1\n</DataArray>", "0 1 nan\n</DataArray>")).second,
            "point 7 has a coordinate that is not finite");
  EXPECT_EQ(vtuProblem(replaced(kVtu, "4 5 6 7", "4 5 6 8")), (P{11, "<Cells>: cell 0: point index 8 out of range 0..7"}));
  EXPECT_EQ(vtuProblem(replaced(kVtu, "\"types\" format=\"ascii\">12", "\"types\" format=\"ascii\">10")).second,
            "<Cells>: 1 of the 1 cells are not hexahedra (the first is VTK type 10, tetra): Hexforge reads hexahedra "
            "(type 12) only");
  EXPECT_EQ(vtuProblem(replaced(kVtu, "NumberOfPoints=\"8\"", "NumberOfPoints=\"9\"")).second,
            "<Points> has 8 points, NumberOfPoints says 9");
  EXPECT_EQ(vtuProblem(replaced(kVtu, "NumberOfPoints=\"8\"", "NumberOfPoints=\"99999999999\"")).second,
            "NumberOfPoints '99999999999' is not a count (0 to 2^32-1)");
  EXPECT_EQ(vtuProblem(replaced(kVtu, "\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7",
                                "\"connectivity\" format=\"appended\" offset=\"0\">")),
            (P{12, "DataArray 'connectivity' uses appended data, which Hexforge does not read: write the .vtu with ascii "
                   "or inline binary (base64) arrays"}));
  EXPECT_EQ(vtuProblem(replaced(kVtu, "\"Int64\" Name=\"offsets\" format=\"ascii\">8",
                                "\"Int64\" Name=\"offsets\" format=\"binary\">AAAA")).second,
            "binary DataArray: truncated header");
  // A base64 header claiming 2^32-1 bytes allocates nothing: it is checked against the text.
  EXPECT_EQ(vtuProblem(replaced(kVtu, "\"Int64\" Name=\"offsets\" format=\"ascii\">8",
                                "\"Int64\" Name=\"offsets\" format=\"binary\">/////wgAAAAAAAAA")).second,
            "binary DataArray 'offsets' declares 4294967295 bytes but holds 8");
  EXPECT_EQ(vtuProblem(replaced(kVtu, "UnstructuredGrid\" version", "PolyData\" version")).second,
            "VTKFile type 'PolyData' is not supported: Hexforge reads UnstructuredGrid (.vtu) files");
  EXPECT_EQ(vtuProblem("not xml at all").second, "not a VTK XML file (no <VTKFile> element)");
}

}  // namespace
}  // namespace hexforge::storage
