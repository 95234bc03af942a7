// Groups (element blocks, side sets, node sets) as document state: made and edited by the
// core-groups operators as events, carried along by the edits after them (refined hexes,
// split faces, extrusion caps, pad layers), left by removed elements, and exactly as they
// were after undo, redo, checkout, a reopened project and a replayed journal.

#include <gtest/gtest.h>

#include <random>

#include "conform/conform_operators.hpp"
#include "groups/group_operators.hpp"
#include "hexforge/kernel/groups.hpp"
#include "operator_test_support.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

const GroupAdd kGroupAdd;
const GroupRemove kGroupRemove;
const GroupRename kGroupRename;
const Refine3 kRefine3;
const FaceRefine kFaceRefine;
const Subdivide2 kSubdivide2;
const Extrude kExtrude;
const Remove kRemove;
const Pad kPad;
const MakeConforming kMakeConforming;

Parameters named(const std::string& name) { return {{"name", name}}; }

Vec3 hexCentroid(const Mesh& m, HexId h) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : m.cornerPositions(h)) c += p;
  return c / 8;
}

std::vector<std::uint32_t> live(const Document& doc, const std::string& name) {
  const Group* g = doc.state().findGroup(name);
  if (!g) throw KernelError("test: no group " + name);
  return doc.state().liveMembers(*g, doc.mesh());
}

// The face set of `name` as (centroid, normal) pairs would be; here: every member is a
// boundary face whose centroid lies in the plane `axis` = `value`.
void expectFacesOnPlane(const Document& doc, const std::string& name, int axis, double value) {
  for (std::uint32_t e : live(doc, name)) {
    const FaceRef f = unpackFace(e);
    EXPECT_TRUE(doc.mesh().isBoundaryFace(f));
    EXPECT_NEAR(faceCentroid(doc.mesh(), f)[axis], value, 1e-12) << "face " << f.hex << ":" << int(f.face);
  }
}

TEST(Groups, AddMakesAGroupOfTheSelectionsKindAndExtendsIt) {
  Document doc(makeGrid(2, 2, 2), "grid", 0);
  const DocumentState before = doc.state();
  const auto made = applyChecked(doc, kGroupAdd, named("steel"), hexes({0, 1}));
  EXPECT_EQ(made.label, "New group steel: +2 hexes");
  ASSERT_EQ(doc.state().groups().size(), 1u);
  EXPECT_EQ(doc.state().groups()[0].kind, GroupKind::Hexes);
  EXPECT_EQ(live(doc, "steel"), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(applyChecked(doc, kGroupAdd, named("steel"), hexes({1, 2})).label, "Group steel: +1 hex");
  EXPECT_EQ(live(doc, "steel"), (std::vector<std::uint32_t>{0, 1, 2}));
  // The same again changes nothing: no event.
  EXPECT_EQ(doc.apply(kGroupAdd, named("steel"), hexes({2})).event, kNone);
  // Refusals name the problem and change nothing.
  const DocumentState now = doc.state();
  const std::size_t events = doc.history().size();
  EXPECT_THROW(doc.apply(kGroupAdd, named("steel"), faces({doc.mesh().boundaryFaces()[0]})), KernelError);
  EXPECT_THROW(doc.apply(kGroupAdd, named("two words"), hexes({3})), KernelError);
  EXPECT_THROW(doc.apply(kGroupAdd, named(""), hexes({3})), KernelError);
  EXPECT_THROW(doc.apply(kGroupAdd, named("mixed"), Selection{{3}, {}, {}, {0}}), KernelError);
  EXPECT_EQ(doc.state(), now);
  EXPECT_EQ(doc.history().size(), events);
  doc.undo();
  doc.undo();
  EXPECT_EQ(doc.state(), before);
  doc.redo();
  doc.redo();
  EXPECT_EQ(doc.state(), now);
}

TEST(Groups, RemoveRenameAndDeleteAreEventsUndoRestoresExactly) {
  Document doc(makeGrid(2, 1, 1), "grid", 0);
  applyChecked(doc, kGroupAdd, named("inlet"), faces(doc.mesh().boundaryFaces()));
  const DocumentState full = doc.state();
  const FaceRef one = doc.mesh().boundaryFaces()[0];
  EXPECT_EQ(applyChecked(doc, kGroupRemove, named("inlet"), faces({one})).label, "Group inlet: −1 face");
  EXPECT_EQ(live(doc, "inlet").size(), doc.mesh().boundaryFaces().size() - 1);
  applyChecked(doc, kGroupRename, {{"name", std::string("inlet")}, {"to", std::string("wall")}}, {});
  EXPECT_EQ(doc.state().findGroup("inlet"), nullptr);
  ASSERT_NE(doc.state().findGroup("wall"), nullptr);
  EXPECT_THROW(doc.apply(kGroupRename, {{"name", std::string("nope")}, {"to", std::string("x")}}, {}), KernelError);
  EXPECT_EQ(applyChecked(doc, kGroupRemove, named("wall"), {}).label, "Delete group wall");
  EXPECT_TRUE(doc.state().groups().empty());
  EXPECT_FALSE(doc.state().anySets());
  doc.checkout(1);
  EXPECT_EQ(doc.state(), full);
}

TEST(Groups, RefinedHexesChildrenInheritTheirBlocks) {
  Document doc(makeGrid(2, 1, 1), "grid", 0);
  applyChecked(doc, kGroupAdd, named("core"), hexes({0}));
  applyChecked(doc, kRefine3, {}, hexes({0}));
  EXPECT_EQ(live(doc, "core").size(), 27u);
  for (std::uint32_t h : live(doc, "core")) EXPECT_LT(hexCentroid(doc.mesh(), h).x(), 1.0);
  applyChecked(doc, kSubdivide2, {}, {});
  EXPECT_EQ(live(doc, "core").size(), 27u * 8);
  for (std::uint32_t h : live(doc, "core")) EXPECT_LT(hexCentroid(doc.mesh(), h).x(), 1.0);
  doc.undo();
  doc.undo();
  EXPECT_EQ(live(doc, "core"), (std::vector<std::uint32_t>{0}));
}

TEST(Groups, ASplitFacesSubFacesInheritItsSideSets) {
  Document doc(makeGrid(2, 1, 1), "grid", 0);
  const FaceRef top = boundaryFaceAt(doc.mesh(), Vec3(0.5, 0.5, 1), Vec3(0, 0, 1));
  applyChecked(doc, kGroupAdd, named("lid"), faces({top}));
  applyChecked(doc, kRefine3, {}, hexes({top.hex}));
  EXPECT_EQ(live(doc, "lid").size(), 9u);
  expectFacesOnPlane(doc, "lid", 2, 1.0);
  applyChecked(doc, kMakeConforming, {}, {});
  // Conforming the neighbour does not touch the lid; it stays 9 faces on the top plane.
  EXPECT_EQ(live(doc, "lid").size(), 9u);
  expectFacesOnPlane(doc, "lid", 2, 1.0);
}

TEST(Groups, AnExtrusionCarriesTheSideSetToItsCapUnlessTold) {
  Document doc(makeGrid(1, 1, 1), "cube", 0);
  const FaceRef top = boundaryFaceAt(doc.mesh(), Vec3(0.5, 0.5, 1), Vec3(0, 0, 1));
  applyChecked(doc, kGroupAdd, named("outlet"), faces({top}));
  applyChecked(doc, kExtrude, {{"distance", 0.5}}, faces({top}));
  ASSERT_EQ(live(doc, "outlet").size(), 1u);
  expectFacesOnPlane(doc, "outlet", 2, 1.5);
  doc.undo();
  applyChecked(doc, kExtrude, {{"distance", 0.5}, {"carry-side-sets", false}}, faces({top}));
  EXPECT_TRUE(live(doc, "outlet").empty());
  // The extruded hex joins the block of the hex it grew from.
  doc.undo();
  doc.undo();
  applyChecked(doc, kGroupAdd, named("body"), hexes({0}));
  applyChecked(doc, kExtrude, {}, faces({top}));
  EXPECT_EQ(live(doc, "body").size(), 2u);
}

TEST(Groups, APadLayerKeepsTheSideSetOnTheOutside) {
  Document doc(makeGrid(2, 2, 2), "grid", 0);
  const auto boundary = doc.mesh().boundaryFaces();
  std::vector<FaceRef> bottom;
  for (FaceRef f : boundary)
    if (faceNormal(doc.mesh(), f).z() < -0.5) bottom.push_back(f);
  applyChecked(doc, kGroupAdd, named("floor"), faces(bottom));
  applyChecked(doc, kPad, {}, faces(boundary));
  EXPECT_EQ(live(doc, "floor").size(), 4u);
  expectFacesOnPlane(doc, "floor", 2, 0.0);
}

TEST(Groups, RemovedElementsLeaveTheirGroupsAndComeBackWithUndo) {
  Document doc(makeGrid(3, 1, 1), "grid", 0);
  applyChecked(doc, kGroupAdd, named("bar"), hexes({0, 1, 2}));
  applyChecked(doc, kGroupAdd, named("ends"), vertices({vertexAt(doc.mesh(), Vec3(0, 0, 0)), vertexAt(doc.mesh(), Vec3(0, 1, 1))}));
  applyChecked(doc, kRemove, {}, hexes({0}));
  EXPECT_EQ(live(doc, "bar"), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_TRUE(live(doc, "ends").empty());  // the x = 0 corners were only hex 0's
  doc.undo();
  EXPECT_EQ(live(doc, "bar"), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(live(doc, "ends").size(), 2u);
}

TEST(Groups, InitialGroupsComeWithTheRootAndAreChecked) {
  const std::vector<InitialGroup> groups = {{.name = "left", .kind = GroupKind::Hexes, .members = {0}},
                                            {.name = "skin", .kind = GroupKind::Faces, .members = {packFace(1, 3)}}};
  Document doc(makeGrid(2, 1, 1), "import", 0, groups);
  EXPECT_EQ(live(doc, "left"), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(live(doc, "skin"), (std::vector<std::uint32_t>{packFace(1, 3)}));
  EXPECT_EQ(doc.stateAt(0), doc.state());
  // Hex 0's face 3 is the interior face between the two hexes: not a side-set face.
  EXPECT_THROW(Document(makeGrid(2, 1, 1), "import", 0, {{.name = "bad", .kind = GroupKind::Faces, .members = {packFace(0, 3)}}}),
               KernelError);
  EXPECT_THROW(Document(makeGrid(2, 1, 1), "import", 0, {{.name = "x", .members = {7}}}), KernelError);
  EXPECT_THROW(Document(makeGrid(2, 1, 1), "import", 0, {{.name = "a b", .members = {0}}}), KernelError);
}

// The upkeep rules, checked against their meaning after every step of a random history
// with undo, redo and checkout: blocks hold exactly the live hexes whose centroid lies in
// their region (refinement keeps regions, extrusions from a block stay in it), and every
// side-set face lies on the plane it started on. Then the head state is recomputed from
// scratch by re-applying the path's events to a fresh document: the same groups, bit for bit.
TEST(Groups, ARandomHistoryKeepsGroupsAsARecomputationFromScratch) {
  std::mt19937 rng(20261218);
  Document doc(makeGrid(2, 2, 2), "grid", 0);
  std::vector<FaceRef> top;
  for (FaceRef f : doc.mesh().boundaryFaces())
    if (faceNormal(doc.mesh(), f).z() > 0.5) top.push_back(f);
  applyChecked(doc, kGroupAdd, named("low"), hexes({0, 1, 2, 3}));  // z < 1
  applyChecked(doc, kGroupAdd, named("top"), faces(top));
  int steps = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto liveHexes = [&] {
      std::vector<HexId> out;
      for (HexId h = 0; h < doc.mesh().hexCount(); ++h)
        if (doc.mesh().isLive(h)) out.push_back(h);
      return out;
    }();
    try {
      switch (rng() % 8) {
        case 0:
        case 1:
          if (liveHexes.size() < 400) doc.apply(kRefine3, {}, hexes({liveHexes[rng() % liveHexes.size()]}));
          break;
        case 2: {
          // Extrude sideways only (x or y normals), so "top" faces stay on their planes.
          std::vector<FaceRef> side;
          for (FaceRef f : doc.mesh().boundaryFaces())
            if (std::abs(faceNormal(doc.mesh(), f).z()) < 1e-9) side.push_back(f);
          if (!side.empty()) doc.apply(kExtrude, {}, faces({side[rng() % side.size()]}));
          break;
        }
        case 3:
          if (liveHexes.size() > 2) doc.apply(kRemove, {}, hexes({liveHexes[rng() % liveHexes.size()]}));
          break;
        case 4:
          if (doc.canUndo()) doc.undo();
          break;
        case 5:
          if (doc.canRedo()) doc.redo();
          break;
        case 6: doc.checkout(EventId(rng() % doc.history().size())); break;
        case 7: doc.apply(kMakeConforming, {}, {}); break;
      }
      ++steps;
    } catch (const KernelError&) {
      // a refusal (a clash, an interface face): the state is unchanged, go on
    }
    if (i % 50 == 0 || i == 999) {
      const Mesh& m = doc.mesh();
      for (HexId h = 0; h < m.hexCount(); ++h) {
        if (!m.isLive(h)) continue;
        const bool inLow = doc.state().contains(doc.state().findGroup("low")->id, h);
        const double z = hexCentroid(m, h).z();
        if (z < 1 - 1e-9) {
          EXPECT_TRUE(inLow) << "step " << i << " hex " << h;
        } else if (z > 1 + 1e-9) {
          EXPECT_FALSE(inLow) << "step " << i << " hex " << h;
        }
      }
      for (std::uint32_t e : live(doc, "top")) EXPECT_NEAR(faceCentroid(m, unpackFace(e)).z(), 2.0, 1e-12);
    }
  }
  EXPECT_GT(steps, 500);
  // From scratch: the path's events applied again in order.
  Document fresh(makeGrid(2, 2, 2), "grid", 0);
  const std::vector<const Operator*> ops = {&kGroupAdd, &kRefine3, &kExtrude, &kRemove, &kMakeConforming};
  for (EventId e : doc.history().pathFromRoot(doc.head())) {
    if (e == 0) continue;
    const Event& ev = doc.history().event(e);
    const Operator* op = nullptr;
    for (const Operator* o : ops)
      if (o->declaration().id == ev.operatorId) op = o;
    ASSERT_NE(op, nullptr) << ev.operatorId;
    fresh.apply(*op, ev.parameters, ev.selection);
  }
  EXPECT_TRUE(fresh.mesh() == doc.mesh());
  EXPECT_EQ(fresh.state(), doc.state());
  EXPECT_EQ(doc.stateAt(doc.head()), doc.state());
}

}  // namespace
}  // namespace hexforge::operators::test
