// SurfaceBvh::closestPoint over the shown quads of a hex mesh: exact agreement with a
// brute-force loop over the slots (ties to the smallest slot), and after an edit.

#include <gtest/gtest.h>

#include <random>

#include "closest_point_on_triangle.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/spatial/boundary_surface.hpp"
#include "hexforge/spatial/surface_bvh.hpp"
#include "test_operators.hpp"

namespace hexforge::spatial {
namespace {

using kernel::Vec3;

SurfaceClosestPoint bruteForce(const BoundarySurface& s, const Vec3& p) {
  SurfaceClosestPoint best;
  for (std::uint32_t slot = 0; slot < s.slotCount(); ++slot) {
    const FaceRef f = s.face(slot);
    if (!f.valid()) continue;
    const auto c = s.mesh().faceVertices(f);
    auto at = [&](int k) -> const Vec3& { return s.mesh().position(c[k]); };
    const auto a = detail::closestPointOnTriangle(p, at(0), at(1), at(3));
    const auto b = detail::closestPointOnTriangle(p, at(2), at(3), at(1));
    const double da = (a.point - p).norm(), db = (b.point - p).norm();
    const double d = std::min(da, db);
    if (d < best.distance) best = {.slot = slot, .face = f, .point = da <= db ? a.point : b.point, .distance = d};
  }
  return best;
}

TEST(SurfaceClosestPoint, UnitCubeTopFace) {
  const kernel::Mesh mesh = kernel::Mesh::fromSoup(kernel::makeGrid(1, 1, 1));
  BoundarySurface surface(mesh);
  SurfaceBvh bvh(surface);
  const auto c = bvh.closestPoint({0.25, 0.5, 3});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->face, (FaceRef{0, 1}));  // f1: z = 1
  EXPECT_NEAR(c->distance, 2, 1e-15);
  EXPECT_LT((c->point - Vec3(0.25, 0.5, 1)).norm(), 1e-15);
  EXPECT_FALSE(bvh.closestPoint({0.5, 0.5, 3}, 1.0));
}

TEST(SurfaceClosestPoint, AgreesWithBruteForceOnAGridIncludingTies) {
  const kernel::Mesh mesh = kernel::Mesh::fromSoup(kernel::makeGrid(6, 5, 4, 0.5));
  BoundarySurface surface(mesh);
  SurfaceBvh bvh(surface);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> coord(-1, 4);
  std::vector<Vec3> queries;
  for (int i = 0; i < 3000; ++i) queries.push_back({coord(rng), coord(rng), coord(rng)});
  // Grid-aligned points: equally close to several faces.
  for (int i = 0; i < 200; ++i) queries.push_back({0.5 * (i % 7), 0.5 * (i % 5), -1.0 + 0.5 * (i % 3)});
  const auto batched = bvh.closestPoints(queries);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const SurfaceClosestPoint expected = bruteForce(surface, queries[i]);
    const auto got = bvh.closestPoint(queries[i]);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->distance, expected.distance) << i;
    EXPECT_EQ(got->slot, expected.slot) << i;
    EXPECT_EQ(got->point, expected.point) << i;
    ASSERT_TRUE(batched[i]);
    EXPECT_EQ(batched[i]->slot, got->slot);
  }
}

// Follows a document like the GUI's Scene does: one update per change with its deltas.
struct Follower : kernel::DocumentObserver {
  BoundarySurface& surface;
  SurfaceBvh& bvh;
  Follower(BoundarySurface& s, SurfaceBvh& b) : surface(s), bvh(b) {}
  void didChange(const kernel::Change& change) override {
    std::vector<const kernel::Delta*> deltas;
    for (const auto& step : change.steps) deltas.push_back(&step.event->delta);
    bvh.update(surface.update(deltas));
  }
};

TEST(SurfaceClosestPoint, FollowsEditsUndoAndRedo) {
  kernel::Document doc(kernel::makeGrid(3, 3, 3), "grid", 0);
  BoundarySurface surface(doc.mesh());
  SurfaceBvh bvh(surface);
  Follower follower(surface, bvh);
  doc.subscribe(&follower);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coord(-1.5, 4.5);
  std::vector<Vec3> queries;
  for (int i = 0; i < 500; ++i) queries.push_back({coord(rng), coord(rng), coord(rng)});
  auto expectBruteForce = [&](const char* when) {
    for (const Vec3& q : queries) {
      const auto got = bvh.closestPoint(q);
      const SurfaceClosestPoint expected = bruteForce(surface, q);
      ASSERT_TRUE(got) << when;
      EXPECT_EQ(got->distance, expected.distance) << when;
      EXPECT_EQ(got->slot, expected.slot) << when;
    }
  };
  const test::MoveVerticesOperator move;
  const test::ExtrudeFacesOperator extrude;
  // The top corner vertex (3, 3, 3) pulled out, then a hex on a top face.
  doc.apply(move, {{"dx", 0.5}, {"dy", 0.4}, {"dz", 0.7}},
            {.vertices = {kernel::gridVertexId(3, 3, 3, 3, 3)}});
  expectBruteForce("after the move");
  doc.apply(extrude, {{"distance", 1.0}}, {.faces = {FaceRef{kernel::HexId(0 + 3 * (0 + 3 * 2)), 1}}});
  expectBruteForce("after the extrusion");
  EXPECT_LT(bvh.closestPoint({0.5, 0.5, 4.2})->distance, 0.21);  // the new hex's top at z = 4
  doc.undo();
  expectBruteForce("after undo");
  EXPECT_NEAR(bvh.closestPoint({0.5, 0.5, 4.2})->distance, 1.2, 1e-12);
  doc.redo();
  expectBruteForce("after redo");
  doc.unsubscribe(&follower);
}

}  // namespace
}  // namespace hexforge::spatial
