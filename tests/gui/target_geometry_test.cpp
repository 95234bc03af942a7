// The viewport's target buffers (gui_core, no GL): the vertex data holds the placed points
// as floats and the triangles as they are; a buffer is rebuilt only when its target's
// triangles or placement change, so mesh edits never rebuild a big target's.

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "hexforge/gui/target_geometry.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

Target makeTarget(std::uint32_t id, const Placement& placement) {
  auto surface = std::make_shared<TriangleSurface>();
  surface->points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  surface->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  Target t;
  t.id = id;
  t.name = "tet" + std::to_string(id);
  t.surfaceDigest[0] = std::uint8_t(id);
  t.placement = placement;
  t.surface = std::move(surface);
  return t;
}

// Scale 2, then translate by (10, -3, 0.5).
Placement scaledAndMoved() {
  Placement p;
  p.rows = {2, 0, 0, 10, 0, 2, 0, -3, 0, 0, 2, 0.5};
  return p;
}

TEST(TargetGeometry, VertexDataHoldsThePlacedPointsAndTheTriangles) {
  const Target t = makeTarget(1, scaledAndMoved());
  const TargetVertexData data = targetVertexData(t);
  const std::vector<Vec3> placed = t.placedPoints();
  ASSERT_EQ(data.positions.size(), 3 * placed.size());
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(data.positions[3 * i + k], float(placed[i][k])) << "point " << i;
  EXPECT_EQ(data.positions[3], 12.0f);  // (1, 0, 0) scaled by 2, moved by 10 in x
  EXPECT_EQ(data.positions[7], -1.0f);  // (0, 1, 0): y 2 - 3
  const std::vector<std::uint32_t> indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  EXPECT_EQ(data.indices, indices);
}

TEST(TargetGeometry, BuffersAreRebuiltOnlyWhenATargetChanges) {
  TargetBufferBook book;
  std::vector<Target> targets = {makeTarget(1, {}), makeTarget(2, scaledAndMoved())};
  auto first = book.sync(targets);
  ASSERT_EQ(first.rebuild.size(), 2u);
  EXPECT_TRUE(first.drop.empty());
  // The same targets (a mesh edit, an undo of one): nothing to build.
  EXPECT_TRUE(book.sync(targets).empty());
  // One moved: only it.
  targets[0].placement = scaledAndMoved();
  auto moved = book.sync(targets);
  ASSERT_EQ(moved.rebuild.size(), 1u);
  EXPECT_EQ(moved.rebuild[0]->id, 1u);
  // One removed: its buffer goes, nothing is built.
  targets.erase(targets.begin() + 1);
  auto removed = book.sync(targets);
  EXPECT_TRUE(removed.rebuild.empty());
  EXPECT_EQ(removed.drop, std::vector<std::uint32_t>{2});
}

TEST(TargetGeometry, BoundsAreThePlacedPoints) {
  TargetBounds bounds;
  Vec3 lo(0, 0, 0), hi(1, 1, 1);
  bounds.grow({makeTarget(1, scaledAndMoved())}, lo, hi);
  EXPECT_EQ(lo, Vec3(0, -3, 0));
  EXPECT_EQ(hi, Vec3(12, 1, 2.5));
}

}  // namespace
}  // namespace hexforge::gui
