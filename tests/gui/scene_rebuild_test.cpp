// gui/ Scene: a change touching more than 1/32 of the mesh is shown by a wholesale rebuild
// (surface, vertex data, BVH), a local one by patching the slots it changed; both end
// equal to a scene built from scratch (issue 11: global refinement patched took 13.5 s).

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "hexforge/gui/scene.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

std::vector<std::uint32_t> shownFaces(const spatial::BoundarySurface& s) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t slot = 0; slot < s.slotCount(); ++slot)
    if (const FaceRef f = s.face(slot); f.valid()) out.push_back(packFace(f.hex, f.face));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const Delta*> headDelta(const Document& doc) { return {&doc.history().event(doc.head()).delta}; }

TEST(SceneRebuild, GlobalChangesRebuildLocalOnesPatch) {
  const operators::Refine3 refine3;
  const operators::Subdivide2 subdivide2;
  Document doc(makeGrid(12, 12, 12), "grid", 0);
  Scene scene(doc.mesh());
  doc.apply(refine3, {}, Selection{{HexId(0)}, {}, {}, {}});  // one hex of 1728
  EXPECT_FALSE(Scene::wantsRebuild(doc.mesh(), headDelta(doc)));
  scene.update(headDelta(doc));
  EXPECT_EQ(scene.rebuilds(), 0u);
  EXPECT_EQ(shownFaces(scene.surface()), shownFaces(spatial::BoundarySurface(doc.mesh())));

  doc.apply(subdivide2, {}, Selection{});  // every hex
  EXPECT_TRUE(Scene::wantsRebuild(doc.mesh(), headDelta(doc)));
  scene.update(headDelta(doc));
  EXPECT_EQ(scene.rebuilds(), 1u);
  EXPECT_EQ(shownFaces(scene.surface()), shownFaces(spatial::BoundarySurface(doc.mesh())));
  EXPECT_EQ(scene.geometry().slotCount(), scene.surface().slotCount());
  // The rebuilt BVH hits the new surface.
  const auto hit = scene.bvh().intersect(Vec3(0.25, 0.25, 10), Vec3(0, 0, -1));
  ASSERT_TRUE(hit);
  EXPECT_TRUE(doc.mesh().isLive(hit->face.hex));

  // Its undo touches as much: rebuilt again, equal to the state before.
  const auto undone = headDelta(doc);
  doc.undo();
  scene.update(undone);
  EXPECT_EQ(scene.rebuilds(), 2u);
  EXPECT_EQ(shownFaces(scene.surface()), shownFaces(spatial::BoundarySurface(doc.mesh())));
}

}  // namespace
}  // namespace hexforge::gui
