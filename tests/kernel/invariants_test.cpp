// The invariant checker catches each kind of violation, naming the element.

#include <gtest/gtest.h>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/invariants.hpp"
#include "mesh_edits.hpp"

using namespace hexforge::kernel;

namespace {
std::string commitError(Transaction& tx) {
  try {
    tx.commit();
  } catch (const InvariantViolation& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Invariants, ValidGridHasNoViolations) { EXPECT_TRUE(checkInvariants(Mesh::fromSoup(makeGrid(3, 2, 2))).empty()); }

TEST(Invariants, InvertedHexIsReportedWithItsCorner) {
  auto soup = makeGrid(2, 1, 1);
  std::swap(soup.hexes[1][0], soup.hexes[1][4]);  // still 8 distinct vertices, now inside-out
  std::swap(soup.hexes[1][1], soup.hexes[1][5]);
  std::swap(soup.hexes[1][2], soup.hexes[1][6]);
  std::swap(soup.hexes[1][3], soup.hexes[1][7]);
  const Mesh mesh = Mesh::fromSoup(soup);
  const auto problems = checkInvariants(mesh);
  ASSERT_FALSE(problems.empty());
  auto mentions = [&](const std::string& text) {
    for (const auto& p : problems)
      if (p.find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(mentions("hex 1: corner 0 (vertex 7) has non-positive Jacobian"));
  EXPECT_TRUE(mentions("inconsistent orientation"));
  EXPECT_TRUE(checkInvariants(mesh, {.requirePositiveJacobian = false}).size() >= 1);  // winding still wrong
}

TEST(Invariants, RepeatedVertexIsRefusedAtBuild) {
  auto soup = makeGrid(1, 1, 1);
  soup.hexes[0][5] = soup.hexes[0][2];
  EXPECT_THROW(Mesh::fromSoup(soup), InvariantViolation);
}

TEST(Invariants, FaceSharedByThreeHexesIsRefusedOrReported) {
  auto soup = makeGrid(2, 1, 1);
  // A third hex glued on the interior face (1,4,7,10) between hex 0 and hex 1.
  const auto& shared = soup.hexes[0];
  HexVertices third{shared[1], shared[2], shared[6], shared[5], 0, 0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    soup.points.push_back(soup.points[third[k]] + Vec3(0, 0, 3));
    third[k + 4] = VertexId(soup.points.size() - 1);
  }
  soup.hexes.push_back(third);
  EXPECT_THROW(Mesh::fromSoup(soup), InvariantViolation);
  BuildReport report;
  const Mesh lenient = Mesh::fromSoup(soup, BuildPolicy::Lenient, &report);
  EXPECT_EQ(report.overfullQuads, 1u);
  EXPECT_EQ(report.overfullFaces.size(), 3u);
  EXPECT_EQ(lenient.liveHexCount(), 3u);
}

TEST(Invariants, DuplicateHexIsRefusedAtCommit) {
  Mesh mesh = Mesh::fromSoup(makeGrid(1, 1, 1));
  Transaction tx(mesh);
  tx.addHex(mesh.vertices(0));
  EXPECT_NE(commitError(tx).find("same vertices as hex 0"), std::string::npos);
  EXPECT_EQ(mesh.liveHexCount(), 1u);
}

TEST(Invariants, InconsistentWindingIsRefusedEvenWhenInversionIsAllowed) {
  Mesh mesh = Mesh::fromSoup(makeGrid(1, 1, 1));
  Transaction tx(mesh, {.mayInvertElements = true});
  const auto q = mesh.faceVertices({0, 1});
  HexVertices hv;
  for (int k = 0; k < 4; ++k) {
    hv[3 - k] = q[k];  // bottom wound the wrong way round
    hv[7 - k] = tx.addVertex(mesh.position(q[k]) + Vec3(0, 0, 1));
  }
  tx.addHex(hv);
  EXPECT_NE(commitError(tx).find("inconsistent orientation"), std::string::npos);
  EXPECT_EQ(mesh.liveHexCount(), 1u);
}

TEST(Invariants, UnusedAddedVertexIsNamed) {
  Mesh mesh = Mesh::fromSoup(makeGrid(1, 1, 1));
  Transaction tx(mesh);
  tx.addVertex(Vec3(2, 2, 2));
  EXPECT_NE(commitError(tx).find("vertex 8 was added but no live hex uses it"), std::string::npos);
}

TEST(Invariants, MovingAVertexThatInvertsANeighbourIsRefused) {
  Mesh mesh = Mesh::fromSoup(makeGrid(2, 1, 1));
  Transaction tx(mesh);
  tx.moveVertex(1, Vec3(3, 0, 0));  // shared bottom vertex dragged past hex 1
  EXPECT_NE(commitError(tx).find("non-positive Jacobian"), std::string::npos);
  EXPECT_TRUE(mesh == Mesh::fromSoup(makeGrid(2, 1, 1)));
}

TEST(Invariants, NonFiniteCoordinatesAreRefused) {
  Mesh mesh = Mesh::fromSoup(makeGrid(1, 1, 1));
  Transaction tx(mesh);
  EXPECT_THROW(tx.addVertex(Vec3(std::nan(""), 0, 0)), InvariantViolation);
  EXPECT_THROW(tx.moveVertex(0, Vec3(INFINITY, 0, 0)), InvariantViolation);
}
