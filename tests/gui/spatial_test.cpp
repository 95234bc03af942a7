// spatial/: the incrementally updated surface must equal one built from scratch after
// every kind of change (apply, undo, redo, checkout; with and without a clip), and the
// BVH must hit exactly the faces a ray meets.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/spatial/boundary_surface.hpp"
#include "hexforge/spatial/surface_bvh.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::spatial {
namespace {

using namespace hexforge::kernel;

std::vector<std::uint32_t> sortedFaces(const BoundarySurface& s) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t slot = 0; slot < s.slotCount(); ++slot) {
    const FaceRef f = s.face(slot);
    if (!f.valid()) continue;
    EXPECT_EQ(s.slotOf(f), slot);
    out.push_back(packFace(f.hex, f.face));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Follows a document like the GUI does: one update per change with its deltas.
struct Follower : DocumentObserver {
  BoundarySurface& surface;
  SurfaceBvh& bvh;
  std::size_t changedSlots = 0;
  Follower(BoundarySurface& s, SurfaceBvh& b) : surface(s), bvh(b) {}
  void didChange(const Change& change) override {
    std::vector<const Delta*> deltas;
    for (const auto& step : change.steps) deltas.push_back(&step.event->delta);
    const auto slots = surface.update(deltas);
    changedSlots += slots.size();
    bvh.update(slots);
  }
};

void expectMatchesRebuild(const BoundarySurface& incremental, const Mesh& mesh) {
  const BoundarySurface fresh(mesh, incremental.clip());
  EXPECT_EQ(sortedFaces(incremental), sortedFaces(fresh));
  EXPECT_EQ(incremental.quadCount(), fresh.quadCount());
}

class SpatialTest : public ::testing::TestWithParam<int> {};

TEST_P(SpatialTest, IncrementalSurfaceEqualsRebuildThroughEditsAndHeadMoves) {
  const int clipAxis = GetParam();
  Document doc(makeGrid(4, 4, 4), "grid", 0);
  BoundarySurface surface(doc.mesh(), clipAxis < 0 ? Clip{} : Clip{clipAxis, 2.2});
  SurfaceBvh bvh(surface);
  Follower follower(surface, bvh);
  doc.subscribe(&follower);
  const operators::Refine3 refine3;
  const operators::Extrude extrude;
  const operators::Remove remove;
  const operators::FaceRefine faceRefine;

  doc.apply(refine3, {}, {.hexes = {HexId(0)}});  // a corner hex: hanging vertices, boundary change
  expectMatchesRebuild(surface, doc.mesh());
  doc.apply(remove, {}, {.hexes = {HexId(21)}});  // an interior hex: a cavity appears
  expectMatchesRebuild(surface, doc.mesh());
  doc.apply(extrude, {}, {.faces = {FaceRef{HexId(63), 1}}});  // top corner
  expectMatchesRebuild(surface, doc.mesh());
  doc.apply(faceRefine, {}, {.faces = {FaceRef{HexId(60), 1}}});
  expectMatchesRebuild(surface, doc.mesh());
  const EventId tip = doc.head();
  for (int i = 0; i < 4; ++i) {
    doc.undo();
    expectMatchesRebuild(surface, doc.mesh());
  }
  doc.redo();
  expectMatchesRebuild(surface, doc.mesh());
  doc.checkout(tip);
  expectMatchesRebuild(surface, doc.mesh());
  EXPECT_GT(follower.changedSlots, 0u);
  doc.unsubscribe(&follower);
}

INSTANTIATE_TEST_SUITE_P(Clip, SpatialTest, ::testing::Values(-1, 0, 2));

TEST(SpatialBvh, RayHitsTheFrontFaceOfTheUnitCubeWithClosestEdgeAndVertex) {
  const Document doc = Document::withUnitCube();
  BoundarySurface surface(doc.mesh());
  EXPECT_EQ(surface.quadCount(), 6u);
  SurfaceBvh bvh(surface);
  // From the front (y < 0) towards +y, near the corner x=0.9, z=0.2.
  const auto hit = bvh.intersect({0.9, -2.0, 0.2}, {0, 1, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->face, (FaceRef{0, 2}));  // f2: y = 0
  EXPECT_NEAR(hit->distance, 2.0, 1e-6);
  EXPECT_EQ(hit->vertex, 1u);  // corner (1,0,0)
  EXPECT_EQ(std::minmax(hit->edge.first, hit->edge.second), std::minmax(VertexId(1), VertexId(5)));  // x = 1 edge
  EXPECT_FALSE(bvh.intersect({2.0, -2.0, 0.2}, {0, 1, 0}));  // misses beside the cube
  EXPECT_TRUE(bvh.occluded({0.5, 0.5, -1.0}, {0.5, 0.5, 2.0}));
  EXPECT_FALSE(bvh.occluded({2.0, 0.5, -1.0}, {2.0, 0.5, 2.0}));
}

TEST(SpatialBvh, RemovedFacesAreNeverHitAndNewOnesAre) {
  Document doc = Document::withUnitCube();
  BoundarySurface surface(doc.mesh());
  SurfaceBvh bvh(surface);
  Follower follower(surface, bvh);
  doc.subscribe(&follower);
  const operators::Extrude extrude;
  doc.apply(extrude, {}, {.faces = {FaceRef{0, 2}}});  // a hex in front, y in [-1, 0]
  const auto hit = bvh.intersect({0.5, -3.0, 0.5}, {0, 1, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->face.hex, 1u);
  EXPECT_NEAR(hit->distance, 2.0, 1e-6);
  doc.undo();
  const auto back = bvh.intersect({0.5, -3.0, 0.5}, {0, 1, 0});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->face, (FaceRef{0, 2}));
  EXPECT_NEAR(back->distance, 3.0, 1e-6);
  doc.unsubscribe(&follower);
}

TEST(SpatialBvh, HitsNameTheRightFaceAcrossManyChunks) {
  // 30³ grid: 5,400 boundary quads, several BVH chunks.
  const int n = 30;
  Document doc(makeGrid(n, n, n), "grid", 0);
  BoundarySurface surface(doc.mesh());
  ASSERT_EQ(surface.quadCount(), 6u * n * n);
  SurfaceBvh bvh(surface);
  Follower follower(surface, bvh);
  doc.subscribe(&follower);
  for (int i : {0, 10, 29})
    for (int j : {0, 17, 29}) {
      const auto hit = bvh.intersect({i + 0.5, j + 0.5, 100.0}, {0, 0, -1});
      ASSERT_TRUE(hit);
      EXPECT_EQ(hit->face, (FaceRef{HexId(i + n * (j + n * (n - 1))), 1})) << i << "," << j;
      EXPECT_NEAR(hit->distance, 100.0 - n, 1e-4);
    }
  // An edit in the last chunk: the new hex on top is hit, one unit higher.
  const operators::Extrude extrude;
  const HexId top = HexId(29 + n * (29 + n * (n - 1)));
  doc.apply(extrude, {}, {.faces = {FaceRef{top, 1}}});
  const auto hit = bvh.intersect({29.5, 29.5, 100.0}, {0, 0, -1});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->face.hex, HexId(n * n * n));
  EXPECT_NEAR(hit->distance, 100.0 - n - 1, 1e-4);
  doc.unsubscribe(&follower);
}

}  // namespace
}  // namespace hexforge::spatial
