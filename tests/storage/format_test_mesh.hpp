#pragma once
// A small grouped mesh shared by the Exodus, VTK, OpenVolumeMesh and MEDIT group tests: a
// 3×2×2 grid with awkward coordinates and one group of each kind (disjoint hex groups, which
// Exodus and MEDIT need), plus helpers to write and read it through the format table and
// compare what comes back bit for bit. (grouped_test_mesh.hpp is the Gmsh/Abaqus tests'.)

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "hexforge/kernel/grid.hpp"
#include "hexforge/storage/grouped_soup.hpp"
#include "mesh_formats.hpp"

namespace hexforge::storage::test {

inline const MeshFormat& formatNamed(const std::string& name) {
  for (const auto& f : meshFormats())
    if (f.name == name) return f;
  throw std::invalid_argument("no format " + name);
}

// 3×2×2 hexes; hexes with i = 0 form block "left" (id 7), the z = 0 bottom faces the side
// set "bottom", the vertices with i = 3 the node set "right end".
inline GroupedSoup threeGroupGrid() {
  GroupedSoup m;
  m.soup = kernel::makeGrid(3, 2, 2, 0.1);
  // Coordinates that need all 17 digits, a -0.0 and a denormal, so "bit for bit" means it.
  m.soup.points[1].y() = -0.0;
  m.soup.points[2].x() = 0.1 + 0.2 + 0.2;
  m.soup.points[5].z() = std::numeric_limits<double>::denorm_min();
  FileGroup left{.name = "left", .kind = FileGroupKind::Hexes, .fileId = 7};
  FileGroup bottom{.name = "bottom", .kind = FileGroupKind::Faces};
  FileGroup right{.name = "right end", .kind = FileGroupKind::Vertices};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t h = static_cast<std::uint32_t>(i + 3 * (j + 2 * k));
        if (i == 0) left.members.push_back(h);
        if (k == 0) bottom.members.push_back(h * 6 + 0);
      }
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j) right.members.push_back(kernel::gridVertexId(3, 2, 3, j, k));
  std::sort(left.members.begin(), left.members.end());
  std::sort(bottom.members.begin(), bottom.members.end());
  std::sort(right.members.begin(), right.members.end());
  m.groups = {left, bottom, right};
  return m;
}

inline void expectSamePoints(const kernel::HexSoup& a, const kernel::HexSoup& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.points[i][k]), std::bit_cast<std::uint64_t>(b.points[i][k]))
          << "point " << i << " coordinate " << k;
}

// Groups compared by kind and members; names and ids as the caller says the format keeps
// them.
struct GroupComparison {
  bool names = true;
  bool ids = false;
};

inline void expectSameGroups(const std::vector<FileGroup>& want, const std::vector<FileGroup>& got,
                             GroupComparison how = {}) {
  ASSERT_EQ(want.size(), got.size());
  for (std::size_t g = 0; g < want.size(); ++g) {
    SCOPED_TRACE("group " + want[g].name);
    EXPECT_EQ(want[g].kind, got[g].kind);
    EXPECT_EQ(want[g].members, got[g].members);
    if (how.names) {
      EXPECT_EQ(want[g].name, got[g].name);
    }
    if (how.ids) {
      EXPECT_EQ(want[g].fileId, got[g].fileId);
    }
  }
}

}  // namespace hexforge::storage::test
