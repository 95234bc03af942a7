// Exodus II: round trips through Hexforge's reader, an independent reader (meshio and
// netCDF4 in python3), ncdump's view of the header, and damaged or foreign files.

#include <exodusII.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>

#include "format_test_mesh.hpp"
#include "hexforge/storage/exodus.hpp"
#include "meshio_dump.hpp"
#include "test_support.hpp"

namespace hexforge::storage {
namespace {

// The order Exodus writes hexes in: block by block (group order, then "unassigned").
std::vector<std::uint32_t> exodusOrder(const GroupedSoup& m) {
  std::vector<std::uint32_t> order;
  std::vector<bool> placed(m.soup.hexes.size(), false);
  for (const auto& g : m.groups)
    if (g.kind == FileGroupKind::Hexes)
      for (std::uint32_t h : g.members) {
        order.push_back(h);
        placed[h] = true;
      }
  for (std::uint32_t h = 0; h < placed.size(); ++h)
    if (!placed[h]) order.push_back(h);
  return order;
}

// `m` with its hexes in `order` and the groups renumbered to match.
GroupedSoup permuted(const GroupedSoup& m, const std::vector<std::uint32_t>& order) {
  GroupedSoup p = m;
  std::vector<std::uint32_t> newIndex(order.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    p.soup.hexes[k] = m.soup.hexes[order[k]];
    newIndex[order[k]] = k;
  }
  for (auto& g : p.groups) {
    if (g.kind == FileGroupKind::Vertices) continue;
    for (auto& member : g.members)
      member = g.kind == FileGroupKind::Hexes ? newIndex[member] : newIndex[member / 6] * 6 + member % 6;
    std::sort(g.members.begin(), g.members.end());
  }
  return p;
}

GroupedSoup writeAndRead(const GroupedSoup& m, const std::filesystem::path& file) {
  writeExodus(file, m);
  return readExodus(file);
}

TEST(Exodus, GridRoundTripKeepsPointsHexesAndGroups) {
  const GroupedSoup m = test::threeGroupGrid();
  const test::ScratchDir dir;
  const GroupedSoup back = writeAndRead(m, dir / "grid.exo");
  const GroupedSoup want = permuted(m, exodusOrder(m));
  test::expectSamePoints(want.soup, back.soup);
  EXPECT_EQ(want.soup.hexes, back.soup.hexes);
  test::expectSameGroups(want.groups, back.groups);
  EXPECT_EQ(back.groups[0].fileId, 7);  // the block keeps its id
  ASSERT_EQ(back.notes.size(), 1u);
  EXPECT_EQ(back.notes[0], "element block 'unassigned' (8 hexes): hexes in no group");
  // Written again, it reads back the same: the order is now the blocks' order.
  const GroupedSoup again = writeAndRead(back, dir / "again.exo");
  EXPECT_EQ(again.soup.hexes, back.soup.hexes);
  test::expectSameGroups(back.groups, again.groups, {.names = true, .ids = true});
}

TEST(Exodus, ModelRoundTripWithBlocksCoveringEveryHex) {
  HEXFORGE_REQUIRE_MODELS();
  GroupedSoup m = test::formatNamed("medit").read(test::modelsDir() / "CAD2.mesh");
  const auto n = static_cast<std::uint32_t>(m.soup.hexes.size());
  FileGroup first{.name = "first half", .kind = FileGroupKind::Hexes}, second{.name = "second half", .kind = FileGroupKind::Hexes};
  for (std::uint32_t h = 0; h < n; ++h) (h < n / 2 ? first : second).members.push_back(h);
  FileGroup tops{.name = "tops", .kind = FileGroupKind::Faces};
  for (std::uint32_t h = 0; h < n; h += 7) tops.members.push_back(h * 6 + 1);
  FileGroup nodes{.name = "some nodes", .kind = FileGroupKind::Vertices, .members = {0, 5, 9}};
  m.groups = {first, second, tops, nodes};
  const test::ScratchDir dir;
  const GroupedSoup back = writeAndRead(m, dir / "cad2.e");
  test::expectSamePoints(m.soup, back.soup);
  EXPECT_EQ(m.soup.hexes, back.soup.hexes);  // blocks in hex order: no permutation
  test::expectSameGroups(m.groups, back.groups);
  EXPECT_TRUE(back.notes.empty());
}

TEST(Exodus, EmptyGroupsAndNoGroups) {
  GroupedSoup m = test::threeGroupGrid();
  m.groups = {{.name = "empty block", .kind = FileGroupKind::Hexes},
              {.name = "empty sides", .kind = FileGroupKind::Faces},
              {.name = "empty nodes", .kind = FileGroupKind::Vertices}};
  const test::ScratchDir dir;
  const GroupedSoup back = writeAndRead(m, dir / "empty.exo");
  EXPECT_EQ(m.soup.hexes, back.soup.hexes);
  test::expectSameGroups(m.groups, back.groups);
  m.groups.clear();
  const GroupedSoup bare = writeAndRead(m, dir / "bare.ex2");
  EXPECT_EQ(m.soup.hexes, bare.soup.hexes);
  EXPECT_TRUE(bare.groups.empty());
}

TEST(Exodus, MeshioAndNetcdfReadTheSameNodesHexesAndSets) {
  const GroupedSoup m = test::threeGroupGrid();
  const test::ScratchDir dir;
  const auto file = dir / "grid.exo";
  writeExodus(file, m);
  const auto d = test::readWithMeshioSets(file, dir);
  const GroupedSoup want = permuted(m, exodusOrder(m));
  ASSERT_EQ(d.points.size(), m.soup.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(d.points[i][k]), std::bit_cast<std::uint64_t>(m.soup.points[i][k]));
  ASSERT_EQ(d.cells.size(), 2u);
  EXPECT_EQ(d.cells[0].first, "hexahedron");
  EXPECT_EQ(d.cells[1].first, "hexahedron");
  std::vector<kernel::HexVertices> all = d.cells[0].second;
  all.insert(all.end(), d.cells[1].second.begin(), d.cells[1].second.end());
  EXPECT_EQ(all, want.soup.hexes);
  EXPECT_EQ(d.cells[0].second.size(), m.groups[0].members.size());
  EXPECT_EQ(d.blockNames, (std::vector<std::string>{"left", "unassigned"}));
  EXPECT_EQ(d.pointSets.at("right end"), m.groups[2].members);
  // Side 5 of an Exodus HEX is (1,4,3,2): Hexforge's f0, the bottom.
  std::vector<std::pair<std::uint32_t, int>> sides;
  for (std::uint32_t member : want.groups[1].members) sides.emplace_back(member / 6 + 1, 5);
  EXPECT_EQ(d.sideSets.at("bottom"), sides);
}

TEST(Exodus, ReadsWhatMeshioWrites) {
  // meshio's own Exodus writer (one block, id 0, int64 connectivity, a combined coord
  // variable), from Hexforge's .vtu.
  const GroupedSoup m = test::threeGroupGrid();
  const test::ScratchDir dir;
  const auto ours = dir / "ours.vtu";
  test::formatNamed("vtu").write(ours, m);
  const auto theirs = dir / "theirs.exo";
  const std::string command = std::string("/usr/bin/python3 '") + HEXFORGE_MESHIO_REWRITE_SCRIPT + "' '" + ours.string() +
                              "' '" + theirs.string() + "' zlib 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const GroupedSoup back = readExodus(theirs);
  test::expectSamePoints(m.soup, back.soup);
  EXPECT_EQ(m.soup.hexes, back.soup.hexes);
  ASSERT_EQ(back.groups.size(), 1u);
  EXPECT_EQ(back.groups[0].kind, FileGroupKind::Hexes);
  EXPECT_EQ(back.groups[0].members.size(), 12u);
}

TEST(Exodus, NcdumpShowsTheHeader) {
  const test::ScratchDir dir;
  const auto file = dir / "grid.exo";
  writeExodus(file, test::threeGroupGrid());
  const auto header = dir / "header.txt";
  ASSERT_EQ(std::system(("ncdump -h '" + file.string() + "' > '" + header.string() + "'").c_str()), 0);
  const std::string text = test::readText(header);
  for (const char* line : {"num_nodes = 36 ;", "num_elem = 12 ;", "num_el_blk = 2 ;", "num_side_sets = 1 ;",
                           "num_node_sets = 1 ;", "num_dim = 3 ;", "connect1(num_el_in_blk1, num_nod_per_el1)",
                           "connect1:elem_type = \"HEX8\" ;", "title = \"Hexforge hexahedral mesh\" ;"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
}

TEST(Exodus, OverlappingHexGroupsAreRefused) {
  GroupedSoup m = test::threeGroupGrid();
  m.groups.push_back({.name = "front", .kind = FileGroupKind::Hexes, .members = {3, 4}});
  const test::ScratchDir dir;
  try {
    writeExodus(dir / "x.exo", m);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.problem(),
              "hex 4 is in two element groups, 'left' and 'front': Exodus gives each element one block; make the "
              "groups disjoint");
  }
  // Nothing was left behind, not even the temporary.
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(Exodus, WriteIsAtomicOverAnOldFile) {
  const test::ScratchDir dir;
  const auto file = dir / "m.exo";
  test::writeText(file, "old content");
  GroupedSoup m = test::threeGroupGrid();
  m.groups.push_back({.name = "front", .kind = FileGroupKind::Hexes, .members = {3}});
  EXPECT_THROW(writeExodus(file, m), FileError);
  EXPECT_EQ(test::readText(file), "old content");
  m.groups.pop_back();
  writeExodus(file, m);
  EXPECT_EQ(readExodus(file).soup.hexes.size(), 12u);
}

// --- damaged and foreign files, made with the library itself ---

struct RawExodus {
  std::vector<double> x, y, z;
  std::vector<std::pair<std::string, std::vector<int>>> blocks;  // type, connectivity (nodes per element from type)
  std::vector<std::pair<int, int>> sides;                        // one side set
};

void writeRaw(const std::filesystem::path& file, const RawExodus& r) {
  int cws = 8, iws = 8;
  const int exo = ex_create(file.c_str(), EX_CLOBBER, &cws, &iws);
  ASSERT_GE(exo, 0);
  std::int64_t elems = 0;
  auto nodesPer = [](const std::string& type) { return type == "TETRA" ? 4 : 8; };
  for (const auto& [type, conn] : r.blocks) elems += static_cast<std::int64_t>(conn.size()) / nodesPer(type);
  ASSERT_GE(ex_put_init(exo, "raw", 3, static_cast<std::int64_t>(r.x.size()), elems,
                        static_cast<std::int64_t>(r.blocks.size()), 0, r.sides.empty() ? 0 : 1),
            0);
  ASSERT_GE(ex_put_coord(exo, r.x.data(), r.y.data(), r.z.data()), 0);
  for (std::size_t b = 0; b < r.blocks.size(); ++b) {
    const auto& [type, conn] = r.blocks[b];
    const int id = static_cast<int>(b) + 10;
    ASSERT_GE(ex_put_block(exo, EX_ELEM_BLOCK, id, type.c_str(), static_cast<std::int64_t>(conn.size()) / nodesPer(type),
                           nodesPer(type), 0, 0, 0),
              0);
    ASSERT_GE(ex_put_conn(exo, EX_ELEM_BLOCK, id, conn.data(), nullptr, nullptr), 0);
  }
  if (!r.sides.empty()) {
    std::vector<int> e, s;
    for (auto [ee, ss] : r.sides) {
      e.push_back(ee);
      s.push_back(ss);
    }
    ASSERT_GE(ex_put_set_param(exo, EX_SIDE_SET, 3, static_cast<std::int64_t>(e.size()), 0), 0);
    ASSERT_GE(ex_put_set(exo, EX_SIDE_SET, 3, e.data(), s.data()), 0);
  }
  ASSERT_GE(ex_close(exo), 0);
}

RawExodus oneHex() {
  return {.x = {0, 1, 1, 0, 0, 1, 1, 0, 2},
          .y = {0, 0, 1, 1, 0, 0, 1, 1, 0},
          .z = {0, 0, 0, 0, 1, 1, 1, 1, 0},
          .blocks = {{"HEX8", {1, 2, 3, 4, 5, 6, 7, 8}}},
          .sides = {}};
}

std::string problemReading(const std::filesystem::path& file) {
  try {
    readExodus(file);
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), file.string());
    return e.problem();
  }
  ADD_FAILURE() << "read " << file;
  return {};
}

TEST(ExodusBroken, ReadsTheRawFixture) {
  const test::ScratchDir dir;
  writeRaw(dir / "ok.exo", oneHex());
  const GroupedSoup m = readExodus(dir / "ok.exo");
  EXPECT_EQ(m.soup.hexes.size(), 1u);
  ASSERT_EQ(m.groups.size(), 1u);
  EXPECT_EQ(m.groups[0].name, "block 10");  // no name in the file: invented from the id
}

TEST(ExodusBroken, OtherElementTypesAreRefusedWithCountAndType) {
  const test::ScratchDir dir;
  RawExodus r = oneHex();
  r.blocks.push_back({"TETRA", {1, 2, 3, 9, 2, 3, 4, 9}});
  writeRaw(dir / "mixed.exo", r);
  EXPECT_EQ(problemReading(dir / "mixed.exo"),
            "element block 11 ('block 11') has 2 TETRA elements with 4 nodes; Hexforge reads hexahedra (HEX8) only");
}

TEST(ExodusBroken, IndicesOutOfRange) {
  const test::ScratchDir dir;
  RawExodus r = oneHex();
  r.blocks[0].second[3] = 10;
  writeRaw(dir / "node.exo", r);
  EXPECT_EQ(problemReading(dir / "node.exo"), "element block 10 ('block 10') element 1: node 10 out of range 1..9");
  r = oneHex();
  r.blocks[0].second[3] = 3;
  writeRaw(dir / "twice.exo", r);
  EXPECT_EQ(problemReading(dir / "twice.exo"),
            "element block 10 ('block 10') element 1: node 3 appears twice (corners 3 and 4)");
  r = oneHex();
  r.sides = {{1, 7}};
  writeRaw(dir / "side.exo", r);
  EXPECT_EQ(problemReading(dir / "side.exo"), "side set 3 ('side set 3') entry 1: side 7 out of range 1..6 (HEX8)");
  r.sides = {{2, 1}};
  writeRaw(dir / "elem.exo", r);
  EXPECT_EQ(problemReading(dir / "elem.exo"), "side set 3 ('side set 3') entry 1: element 2 out of range 1..1");
}

TEST(ExodusBroken, NonFiniteCoordinates) {
  const test::ScratchDir dir;
  RawExodus r = oneHex();
  r.y[4] = std::numeric_limits<double>::quiet_NaN();
  writeRaw(dir / "nan.exo", r);
  EXPECT_EQ(problemReading(dir / "nan.exo"), "node 5 has a coordinate that is not finite");
  r.y[4] = -std::numeric_limits<double>::infinity();
  writeRaw(dir / "inf.exo", r);
  EXPECT_EQ(problemReading(dir / "inf.exo"), "node 5 has a coordinate that is not finite");
}

TEST(ExodusBroken, NotExodusTruncatedMissing) {
  const test::ScratchDir dir;
  test::writeText(dir / "text.exo", "MeshVersionFormatted 2\n");
  EXPECT_NE(problemReading(dir / "text.exo").find("cannot open as Exodus II (NetCDF): "), std::string::npos);
  writeExodus(dir / "whole.exo", test::threeGroupGrid());
  const std::string whole = test::readText(dir / "whole.exo");
  for (std::size_t keep : {std::size_t{0}, std::size_t{100}, whole.size() / 2, whole.size() - 8}) {
    SCOPED_TRACE(keep);
    test::writeText(dir / "cut.exo", whole.substr(0, keep));
    EXPECT_FALSE(problemReading(dir / "cut.exo").empty());
  }
  EXPECT_NE(problemReading(dir / "missing.exo").find("cannot open"), std::string::npos);
  EXPECT_EQ(problemReading(dir.path()), "is a directory, not an Exodus file");
}

TEST(ExodusBroken, HugeDeclaredCountsAllocateNothing) {
  // num_nodes patched to 2^31-1 in a classic NetCDF header (a 4-byte big-endian length after
  // the padded name): either NetCDF or the size bound refuses it before any allocation.
  const test::ScratchDir dir;
  writeExodus(dir / "whole.exo", test::threeGroupGrid());
  std::string bytes = test::readText(dir / "whole.exo");
  const std::string name = std::string("num_nodes") + std::string(3, '\0');
  const auto at = bytes.find(name);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at + name.size(), 4, "\x7f\xff\xff\xff");
  test::writeText(dir / "huge.exo", bytes);
  EXPECT_FALSE(problemReading(dir / "huge.exo").empty());
}

}  // namespace
}  // namespace hexforge::storage
