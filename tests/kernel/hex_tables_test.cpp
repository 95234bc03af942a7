#include <gtest/gtest.h>

#include <set>

#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/ids.hpp"

using namespace hexforge::kernel;

namespace {
Vec3 corner(int c) {
  const auto& l = hex::kCornerLattice[c];
  return Vec3(l[0], l[1], l[2]);
}
}  // namespace

TEST(HexTables, FacesAreCounterClockwiseSeenFromOutside) {
  for (int f = 0; f < 6; ++f) {
    const auto& fc = hex::kFaceCorners[f];
    Vec3 area = Vec3::Zero(), centre = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
      area += corner(fc[k]).cross(corner(fc[(k + 1) % 4]));
      centre += corner(fc[k]) / 4;
    }
    EXPECT_GT(area.dot(centre - Vec3(0.5, 0.5, 0.5)), 0) << "face " << f;
  }
}

TEST(HexTables, OppositeFacesShareNoCorner) {
  for (int f = 0; f < 6; ++f) {
    const int g = hex::kOppositeFace[f];
    EXPECT_EQ(hex::kOppositeFace[g], f);
    for (int c : hex::kFaceCorners[f]) EXPECT_EQ(hex::cornerSlotInFace(g, c), -1);
  }
}

TEST(HexTables, EveryEdgeIsInTwoFacesAndEveryCornerInThree) {
  std::multiset<int> edgeUse;
  for (int f = 0; f < 6; ++f)
    for (int e : hex::kFaceEdges[f]) edgeUse.insert(e);
  for (int e = 0; e < 12; ++e) {
    EXPECT_EQ(edgeUse.count(e), 2u);
    const auto& ef = hex::kEdgeFaces[e];
    for (int f : ef) {
      EXPECT_NE(hex::cornerSlotInFace(f, hex::kEdgeCorners[e][0]), -1);
      EXPECT_NE(hex::cornerSlotInFace(f, hex::kEdgeCorners[e][1]), -1);
    }
    EXPECT_DOUBLE_EQ((corner(hex::kEdgeCorners[e][0]) - corner(hex::kEdgeCorners[e][1])).norm(), 1.0);
  }
  for (int c = 0; c < 8; ++c)
    for (int f : hex::kCornerFaces[c]) EXPECT_NE(hex::cornerSlotInFace(f, c), -1);
}

TEST(HexTables, CornerFramesAreRightHandedUnitFrames) {
  for (int c = 0; c < 8; ++c) {
    const auto& n = hex::kCornerFrame[c];
    const Vec3 a = corner(n[0]) - corner(c), b = corner(n[1]) - corner(c), d = corner(n[2]) - corner(c);
    EXPECT_DOUBLE_EQ(a.dot(b.cross(d)), 1.0) << "corner " << c;
    for (int k = 0; k < 3; ++k) EXPECT_NE(hex::kEdgeIndex[c][n[k]], -1);
  }
}
