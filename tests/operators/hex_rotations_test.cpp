// The 24-rotation table: generated from the corner lattice, it must be exactly the
// rotation group of the cube, acting consistently on corners, edges and faces.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "common/hex_rotations.hpp"
#include "hexforge/kernel/quality.hpp"

namespace hexforge::operators {
namespace {

namespace hex = kernel::hex;

TEST(HexRotations, TwentyFourDistinctWithIdentityFirst) {
  std::set<std::array<int, 8>> seen;
  for (const auto& r : kHexRotations) seen.insert(r.corner);
  EXPECT_EQ(seen.size(), 24u);
  for (int c = 0; c < 8; ++c) EXPECT_EQ(kHexRotations[0].corner[c], c);
}

TEST(HexRotations, CarryEdgesToEdgesAndFacesToFacesKeepingTheirWinding) {
  for (const auto& r : kHexRotations) {
    for (const auto& e : hex::kEdgeCorners) EXPECT_GE(hex::kEdgeIndex[r.corner[e[0]]][r.corner[e[1]]], 0);
    for (int f = 0; f < 6; ++f) {
      // The image of the face's corner cycle is the target face's cycle, rotated, never reversed.
      const auto& target = hex::kFaceCorners[r.face[f]];
      const int start = hex::cornerSlotInFace(r.face[f], r.corner[hex::kFaceCorners[f][0]]);
      ASSERT_GE(start, 0);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(r.corner[hex::kFaceCorners[f][k]], target[(start + k) % 4]);
    }
  }
}

TEST(HexRotations, KeepHexesPositive) {
  for (const auto& r : kHexRotations) {
    // The hex whose corner c sits where the rotation carries corner c.
    std::array<kernel::Vec3, 8> p;
    for (int c = 0; c < 8; ++c) {
      const auto l = r.apply(hex::kCornerLattice[c], 1);
      p[c] = kernel::Vec3(l[0], l[1], l[2]);
    }
    EXPECT_TRUE(kernel::cornersPositive(p));
  }
}

TEST(HexRotations, FormAGroup) {
  auto compose = [](const HexRotation& a, const HexRotation& b) {  // a after b
    std::array<int, 8> c{};
    for (int i = 0; i < 8; ++i) c[i] = a.corner[b.corner[i]];
    return c;
  };
  std::set<std::array<int, 8>> all;
  for (const auto& r : kHexRotations) all.insert(r.corner);
  for (const auto& a : kHexRotations)
    for (const auto& b : kHexRotations) EXPECT_TRUE(all.count(compose(a, b)));
}

TEST(HexRotations, ActOnLatticesOfAnyResolutionLikeOnCorners) {
  for (const auto& r : kHexRotations)
    for (int c = 0; c < 8; ++c) {
      const auto& l = hex::kCornerLattice[c];
      const auto image = r.apply({3 * l[0], 3 * l[1], 3 * l[2]}, 3);
      const auto& expected = hex::kCornerLattice[r.corner[c]];
      EXPECT_EQ(image, (LatticePoint{3 * expected[0], 3 * expected[1], 3 * expected[2]}));
    }
}

TEST(HexRotations, FourRotationsTakeEachFaceToEachFace) {
  for (int from = 0; from < 6; ++from)
    for (int to = 0; to < 6; ++to) {
      EXPECT_EQ(std::count_if(kHexRotations.begin(), kHexRotations.end(),
                              [&](const HexRotation& r) { return r.face[from] == to; }),
                4);
      EXPECT_EQ(rotationTakingFace(from, to).face[from], to);
    }
}

}  // namespace
}  // namespace hexforge::operators
