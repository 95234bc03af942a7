#pragma once
// Grouped meshes for the format tests (Gmsh, Abaqus): a small grid with a hex block, an
// overlapping second block, a side set and a node set; a HexBox model with groups made up
// from its geometry; and a bitwise comparison of two GroupedSoups.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <map>

#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/storage/grouped_soup.hpp"
#include "hexforge/storage/medit.hpp"
#include "test_support.hpp"

namespace hexforge::storage::test {

// nx*ny*nz unit hexes, VTK corner order, points x fastest. Coordinates carry digits that
// only shortest round-trip text keeps (1/3, 0.1, -0.0, a subnormal).
inline kernel::HexSoup gridSoup(int nx, int ny, int nz) {
  kernel::HexSoup s;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) s.points.emplace_back(i / 3.0, i == 0 && j == 0 ? -0.0 : j * 0.1, k + 1e-310 * i);
  auto id = [&](int i, int j, int k) { return kernel::VertexId((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        s.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                           id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return s;
}

// A 3x2x2 grid: "block" (the first layer), "corner" (hexes 0 and 7, overlapping "block"),
// "top" (every f1 of the top layer), "fixed" (the nodes of z = 0). Hex 11 is in no group.
inline GroupedSoup groupedGrid() {
  GroupedSoup m;
  m.soup = gridSoup(3, 2, 2);
  FileGroup block{.name = "block", .kind = FileGroupKind::Hexes, .members = {0, 1, 2, 3, 4, 5}, .fileId = 1};
  FileGroup corner{.name = "corner", .kind = FileGroupKind::Hexes, .members = {0, 7}, .fileId = 2};
  FileGroup top{.name = "top", .kind = FileGroupKind::Faces, .members = {}, .fileId = 3};
  for (std::uint32_t h = 6; h < 12; ++h) top.members.push_back(h * 6 + 1);
  top.members.push_back(0 * 6 + 2);  // and one side face of the bottom layer
  std::sort(top.members.begin(), top.members.end());
  FileGroup fixed{.name = "fixed", .kind = FileGroupKind::Vertices, .members = {}, .fileId = 4};
  for (std::uint32_t v = 0; v < 12; ++v) fixed.members.push_back(v);
  m.groups = {block, corner, top, fixed};
  return m;
}

// A HexBox model with groups from its geometry: hexes whose first corner lies below the
// middle height, the boundary faces facing up (+z) and the nodes of the lower half.
inline GroupedSoup groupedModel(const std::string& file) {
  const MeditMesh medit = readMedit(modelsDir() / file);
  GroupedSoup m;
  for (const auto& p : medit.vertices) m.soup.points.emplace_back(p[0], p[1], p[2]);
  m.soup.hexes = medit.hexes;
  double lo = 1e300, hi = -1e300;
  for (const auto& p : m.soup.points) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
  }
  const double mid = (lo + hi) / 2;
  FileGroup lower{.name = "lower half", .kind = FileGroupKind::Hexes, .members = {}, .fileId = 7};
  FileGroup up{.name = "facing up", .kind = FileGroupKind::Faces, .members = {}, .fileId = 7};
  FileGroup nodes{.name = "lower nodes", .kind = FileGroupKind::Vertices, .members = {}, .fileId = 0};
  std::map<std::array<kernel::VertexId, 4>, int> faceUse;
  auto key = [&](std::uint32_t h, int f) {
    std::array<kernel::VertexId, 4> k;
    for (int i = 0; i < 4; ++i) k[i] = m.soup.hexes[h][kernel::hex::kFaceCorners[f][i]];
    std::sort(k.begin(), k.end());
    return k;
  };
  for (std::uint32_t h = 0; h < m.soup.hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) ++faceUse[key(h, f)];
  for (std::uint32_t h = 0; h < m.soup.hexes.size(); ++h) {
    if (m.soup.points[m.soup.hexes[h][0]].z() < mid) lower.members.push_back(h);
    for (int f = 0; f < 6; ++f) {
      if (faceUse[key(h, f)] != 1) continue;
      const auto& c = kernel::hex::kFaceCorners[f];
      const kernel::Vec3 n = (m.soup.points[m.soup.hexes[h][c[1]]] - m.soup.points[m.soup.hexes[h][c[0]]])
                                 .cross(m.soup.points[m.soup.hexes[h][c[3]]] - m.soup.points[m.soup.hexes[h][c[0]]]);
      if (n.z() > 0.5 * n.norm()) up.members.push_back(h * 6 + std::uint32_t(f));
    }
  }
  for (std::uint32_t v = 0; v < m.soup.points.size(); ++v)
    if (m.soup.points[v].z() < mid) nodes.members.push_back(v);
  m.groups = {lower, up, nodes};
  return m;
}

// Same points bit for bit, same hexes, same groups (names, kinds, members; file ids too
// where `a` has one, unless `fileIds` is false).
inline void expectSameMesh(const GroupedSoup& a, const GroupedSoup& b, bool fileIds = true) {
  ASSERT_EQ(a.soup.points.size(), b.soup.points.size());
  for (std::size_t i = 0; i < a.soup.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a.soup.points[i][k]), std::bit_cast<std::uint64_t>(b.soup.points[i][k]))
          << "point " << i << " coordinate " << k;
  EXPECT_EQ(a.soup.hexes, b.soup.hexes);
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (std::size_t g = 0; g < a.groups.size(); ++g) {
    SCOPED_TRACE(a.groups[g].name);
    EXPECT_EQ(a.groups[g].name, b.groups[g].name);
    EXPECT_EQ(a.groups[g].kind, b.groups[g].kind);
    EXPECT_EQ(a.groups[g].members, b.groups[g].members);
    if (fileIds && a.groups[g].fileId != 0) {
      EXPECT_EQ(a.groups[g].fileId, b.groups[g].fileId);
    }
  }
}

}  // namespace hexforge::storage::test
