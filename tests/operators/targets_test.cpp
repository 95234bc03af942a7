// Targets as document state: added, moved and removed by events of the core-targets
// operators, held once however often they are added, exactly as they were after undo,
// redo and checkout, and refused with a reason when the request cannot be met.

#include <gtest/gtest.h>

#include "hexforge/storage/blobs.hpp"
#include "operator_test_support.hpp"
#include "target_shapes.hpp"
#include "targets/target_operators.hpp"

namespace hexforge::operators::test {
namespace {

const TargetAdd kTargetAdd;
const TargetTransform kTargetTransform;
const TargetRemove kTargetRemove;

Document::ApplyResult add(Document& doc, const BlobPtr& blob, Parameters p) {
  ApplyOptions options = kChecked;
  options.files = {{"file", blob}};
  return doc.apply(kTargetAdd, p, {}, options);
}

TEST(Targets, AddMoveRemoveAreEventsAndUndoIsExact) {
  Document doc(makeGrid(1, 1, 1), "cube", 0);
  const TriangleSurface sphere = hexforge::test::icosphere(1, 2);
  const BlobPtr blob = storage::triangleSurfaceBlob(sphere);
  const DocumentState empty = doc.state();

  const auto added = add(doc, blob, {{"file", std::string("models/Ball 1.obj")}, {"scale", 0.5}});
  EXPECT_EQ(added.label, "Add target Ball_1 (320 triangles)");
  ASSERT_EQ(doc.state().targets().size(), 1u);
  const Target& t = doc.state().targets().front();
  EXPECT_EQ(t.name, "Ball_1");
  EXPECT_EQ(*t.surface, sphere);
  EXPECT_EQ(t.placedPoints()[0], 0.5 * sphere.points[0]);
  const DocumentState withTarget = doc.state();

  doc.apply(kTargetTransform, {{"translate", Vec3(1, 2, 3)}}, {}, kChecked);
  EXPECT_EQ(doc.state().targets().front().placedPoints()[0], 0.5 * sphere.points[0] + Vec3(1, 2, 3));
  doc.apply(kTargetTransform, {{"scale", 2.0}, {"absolute", true}}, {}, kChecked);
  EXPECT_EQ(doc.state().targets().front().placedPoints()[0], 2.0 * sphere.points[0]);
  doc.apply(kTargetRemove, {}, {}, kChecked);
  EXPECT_TRUE(doc.state().targets().empty());
  EXPECT_EQ(doc.state().blobCount(), 1u);  // the add event's delta still holds it on this path

  doc.undo();
  doc.undo();
  doc.undo();
  EXPECT_TRUE(doc.state() == withTarget);
  doc.undo();
  EXPECT_TRUE(doc.state() == empty);
  EXPECT_EQ(doc.state().blobCount(), 0u);
  doc.checkout(4);
  EXPECT_TRUE(doc.state() == doc.stateAt(4));
  EXPECT_TRUE(doc.state().targets().empty());
  doc.checkout(1);
  EXPECT_TRUE(doc.state() == withTarget);
}

TEST(Targets, TheSameSurfaceTwiceIsHeldOnce) {
  Document doc(makeGrid(1, 1, 1), "cube", 0);
  const TriangleSurface sphere = hexforge::test::icosphere(1, 1);
  add(doc, storage::triangleSurfaceBlob(sphere), {{"file", std::string("a.stl")}});
  add(doc, storage::triangleSurfaceBlob(sphere), {{"file", std::string("b.stl")}});
  ASSERT_EQ(doc.state().targets().size(), 2u);
  EXPECT_EQ(doc.state().blobCount(), 1u);
  EXPECT_EQ(doc.state().targets()[0].surface.get(), doc.state().targets()[1].surface.get());
}

TEST(Targets, RefusalsSayWhyAndChangeNothing) {
  Document doc(makeGrid(1, 1, 1), "cube", 0);
  const BlobPtr blob = storage::triangleSurfaceBlob(hexforge::test::icosphere(1, 1));
  expectRefusal(doc, [&] { doc.apply(kTargetAdd, {}, {}, kChecked); }, {"file=FILE"});
  expectRefusal(doc, [&] { doc.apply(kTargetAdd, {{"file", std::string("x.obj")}}, {}, kChecked); }, {"was not read"});
  add(doc, blob, {{"file", std::string("x.obj")}});
  expectRefusal(doc, [&] { add(doc, blob, {{"file", std::string("y.obj")}, {"name", std::string("x")}}); },
                {"a target named 'x' exists already"});
  expectRefusal(doc, [&] { add(doc, blob, {{"file", std::string("y.obj")}, {"name", std::string("9lives")}}); },
                {"target name '9lives'"});
  expectRefusal(doc, [&] { doc.apply(kTargetRemove, {{"target", std::string("nope")}}, {}, kChecked); },
                {"no target named 'nope'", "there is x"});
  // A blob that is not a triangle surface, or one whose bytes do not decode.
  expectRefusal(doc, [&] { add(doc, storage::makeBlob("triangle-surface", "junk"), {{"file", std::string("j.obj")}}); },
                {"triangle surface blob"});
  expectRefusal(doc, [&] { add(doc, storage::makeBlob("image", "junk"), {{"file", std::string("j.obj")}}); },
                {"needs a triangle surface"});
}

TEST(Targets, ARecordWithoutItsBlobIsADeltaMismatch) {
  DocumentState state;
  Delta d;
  d.records.push_back({.key = targetRecordKey(1), .before = "", .after = targetRecordValue("x", BlobDigest{}, {})});
  EXPECT_THROW(state.apply(d), DeltaMismatch);
  EXPECT_TRUE(state == DocumentState{});
}

TEST(Targets, PlacementsComposeAndRecordsAreExact) {
  const Placement a = placementOf(Vec3(1, 0, 0), Vec3(0, 0, 90), 2);
  const Placement b = placementOf(Vec3(0, 1, 0), Vec3(10, 20, 30), 0.5);
  const Vec3 p(0.3, -0.7, 1.1);
  EXPECT_LT((a.then(b).apply(p) - b.apply(a.apply(p))).norm(), 1e-14);
  EXPECT_NEAR(a.determinant(), 8, 1e-12);
  DocumentState state;
  Delta d;
  d.blobs.push_back({.blob = storage::triangleSurfaceBlob(hexforge::test::icosphere(1, 0))});
  d.records.push_back({.key = targetRecordKey(7), .before = "", .after = targetRecordValue("t", d.blobs[0].digest(), b)});
  state.apply(d);
  ASSERT_NE(state.target(7), nullptr);
  EXPECT_EQ(state.target(7)->placement, b);  // every bit of every number
  state.revert(d);
  EXPECT_TRUE(state == DocumentState{});
}

}  // namespace
}  // namespace hexforge::operators::test
