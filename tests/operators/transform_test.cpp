// core.transform: translate, rotate, scale about the centroid or a point; refusals that
// name the hex a move would invert and the face a move would crack; inverted hexes only
// when asked, and then recorded; undo restores the bits; the event survives a project file.

#include <gtest/gtest.h>

#include <limits>

#include <unistd.h>

#include <filesystem>

#include "geometry/geometry_operators.hpp"
#include "hexforge/kernel/interfaces.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/storage/project.hpp"
#include "operator_test_support.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Transform kTransform;

std::vector<VertexId> verticesWhere(const Mesh& m, auto&& pred) {
  std::vector<VertexId> out;
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    if (pred(m.position(v))) out.push_back(v);
  return out;
}

std::string refusal(Document& doc, const Parameters& params, const Selection& s) {
  const Mesh before = doc.mesh();
  const std::size_t events = doc.history().size();
  try {
    doc.apply(kTransform, params, s, kChecked);
  } catch (const KernelError& e) {
    EXPECT_TRUE(doc.mesh() == before) << "a refusal changed the mesh";
    EXPECT_EQ(doc.history().size(), events);
    return e.what();
  }
  ADD_FAILURE() << "not refused";
  return {};
}

TEST(Transform, TranslatesTheTopFaceAndUndoRedoCheckoutRestoreTheBits) {
  Document doc = Document::withUnitCube();
  const Mesh before = doc.mesh();
  const auto top = verticesWhere(doc.mesh(), [](const Vec3& p) { return p.z() == 1.0; });
  ASSERT_EQ(top.size(), 4u);
  const auto r = applyChecked(doc, kTransform, {{"by", Vec3(0, 0, 0.5)}}, vertices(top));
  EXPECT_EQ(r.label, "Translate 4 vertices by (0, 0, 0.5)");
  EXPECT_EQ(doc.mesh().liveHexCount(), 1u);
  EXPECT_DOUBLE_EQ(meshVolume(doc.mesh()), 1.5);
  for (VertexId v : top) EXPECT_EQ(doc.mesh().position(v).z(), 1.5);
  EXPECT_FALSE(doc.history().event(doc.head()).invertsElements);
  const Mesh moved = doc.mesh();
  const EventId up = doc.head();
  doc.undo();
  EXPECT_TRUE(doc.mesh() == before);
  doc.redo();
  EXPECT_TRUE(doc.mesh() == moved);
  // A sibling branch (a rotation of the same face), then checkout between the two leaves.
  doc.undo();
  applyChecked(doc, kTransform, {{"mode", std::string("rotate")}, {"angle", 30.0}}, vertices(top));
  const Mesh rotated = doc.mesh();
  const EventId turn = doc.head();
  doc.checkout(up);
  EXPECT_TRUE(doc.mesh() == moved);
  doc.checkout(turn);
  EXPECT_TRUE(doc.mesh() == rotated);
  doc.checkout(0);
  EXPECT_TRUE(doc.mesh() == before);
}

TEST(Transform, RotatesAboutTheCentroidAndScalesAboutAPoint) {
  Document doc(makeGrid(2, 1, 1), "grid", 0);
  // A quarter turn of hex 0 alone would shear hex 1: rotate the whole bar instead.
  std::vector<HexId> all{0, 1};
  applyChecked(doc, kTransform, {{"mode", std::string("rotate")}, {"angle", 90.0}, {"axis", Vec3(0, 0, 2)}}, hexes(all));
  // The bar spanned x in [0,2], y in [0,1]; about its centroid (1, 0.5) it now spans
  // x in [0.5,1.5], y in [-0.5,1.5].
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (VertexId v = 0; v < doc.mesh().vertexCount(); ++v)
    lo = lo.cwiseMin(doc.mesh().position(v)), hi = hi.cwiseMax(doc.mesh().position(v));
  EXPECT_NEAR(lo.x(), 0.5, 1e-12);
  EXPECT_NEAR(hi.x(), 1.5, 1e-12);
  EXPECT_NEAR(lo.y(), -0.5, 1e-12);
  EXPECT_NEAR(hi.y(), 1.5, 1e-12);
  EXPECT_NEAR(meshVolume(doc.mesh()), 2.0, 1e-12);
  EXPECT_NEAR(computeStatistics(doc.mesh()).sjMin, 1.0, 1e-12);

  applyChecked(doc, kTransform,
               {{"mode", std::string("scale")}, {"factor", Vec3(2, 1, 3)}, {"pivot", std::string("point")},
                {"point", Vec3(0, 0, 0)}},
               hexes(all));
  EXPECT_NEAR(meshVolume(doc.mesh()), 12.0, 1e-12);
  EXPECT_NEAR(doc.mesh().position(0).z(), 0.0, 1e-12);  // z = 0 stays on the pivot's plane
}

TEST(Transform, RefusesToInvertAHexUnlessAskedAndThenRecordsIt) {
  Document doc = Document::withUnitCube();
  const auto top = verticesWhere(doc.mesh(), [](const Vec3& p) { return p.z() == 1.0; });
  const std::string why = refusal(doc, {{"by", Vec3(0, 0, -2)}}, vertices(top));
  EXPECT_NE(why.find("would invert hex 0"), std::string::npos) << why;
  EXPECT_NE(why.find("allow-inverted=true"), std::string::npos) << why;

  doc.apply(kTransform, {{"by", Vec3(0, 0, -2)}, {"allow-inverted", true}}, vertices(top));
  EXPECT_TRUE(doc.history().event(doc.head()).invertsElements);
  EXPECT_LT(scaledJacobian(doc.mesh(), 0), 0);
  EXPECT_EQ(computeStatistics(doc.mesh()).invertedHexes, 1u);
}

TEST(Transform, AMoveOfNothingIsRefusedSayingWhat) {
  Document doc = Document::withUnitCube();
  std::string why = refusal(doc, {}, hexes({0}));
  EXPECT_NE(why.find("moves none of the 8 vertices"), std::string::npos) << why;
  why = refusal(doc, {{"mode", std::string("rotate")}, {"angle", 45.0}, {"axis", Vec3(0, 0, 0)}}, hexes({0}));
  EXPECT_NE(why.find("axis=0,0,0 has no direction"), std::string::npos) << why;
  EXPECT_THROW(doc.apply(kTransform, {{"by", Vec3(1, 0, 0)}}, {}), KernelError);  // a selection is required
}

TEST(Transform, BadValuesAreRefusedSayingWhyAndMakeNoEvent) {
  Document doc = Document::withUnitCube();
  const Mesh before = doc.mesh();
  auto refused = [&](const Parameters& p, const Selection& s, const char* says) {
    const std::string why = refusal(doc, p, s);
    EXPECT_NE(why.find(says), std::string::npos) << why;
    EXPECT_TRUE(doc.mesh() == before);
    EXPECT_EQ(doc.history().size(), 1u);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  refused({{"by", Vec3(nan, 0, 0)}}, hexes({0}), "by");
  refused({{"by", Vec3(0, inf, 0)}}, hexes({0}), "by");
  refused({{"by", Vec3(0, 0, 1e300)}}, hexes({0}), "maximum");
  // Scaling a whole hex by zero flattens it: refused as an inversion, naming the hex.
  refused({{"mode", std::string("scale")}, {"factor", Vec3(0, 0, 0)}}, hexes({0}), "would invert hex 0");
  // A pivot 1e8 away from a unit cube: refused, saying how far.
  refused({{"mode", std::string("rotate")}, {"angle", 45.0}, {"pivot", std::string("point")}, {"point", Vec3(1e8, 0, 0)}},
          hexes({0}), "times its size");
  refused({{"mode", std::string("scale")}, {"factor", Vec3(2, 2, 2)}, {"pivot", std::string("point")},
           {"point", Vec3(0, 3e6, 0)}},
          vertices({0}), "times its size");
  // Near enough is fine: 1000 sizes away.
  EXPECT_NE(doc.apply(kTransform, {{"mode", std::string("rotate")}, {"angle", 1.0}, {"pivot", std::string("point")},
                                   {"point", Vec3(1000, 0, 0)}},
                      hexes({0})).event,
            kNone);
}

TEST(Transform, RefusesToCrackANonConformingInterfaceButMovesAllOfIt) {
  Document doc = Document::withUnitCube();
  applyChecked(doc, Subdivide2(), {}, {});
  applyChecked(doc, Refine3(), {}, hexes({1}));
  const auto hanging = findHangingVertexFaces(doc.mesh());
  ASSERT_FALSE(hanging.empty());
  const VertexId corner = doc.mesh().faceVertices(hanging.front().face)[0];
  const std::string why = refusal(doc, {{"by", Vec3(0.01, 0.02, 0.03)}}, vertices({corner}));
  EXPECT_NE(why.find("hanging on it"), std::string::npos) << why;
  EXPECT_NE(why.find("make-conforming"), std::string::npos) << why;
  // Everything moved by one map keeps every hanging point on its face.
  std::vector<HexId> live;
  for (HexId h = 0; h < doc.mesh().hexCount(); ++h)
    if (doc.mesh().isLive(h)) live.push_back(h);
  const std::size_t hangingBefore = findHangingVertices(doc.mesh()).size();
  applyChecked(doc, kTransform, {{"mode", std::string("rotate")}, {"angle", 30.0}, {"axis", Vec3(1, 1, 0)}}, hexes(live));
  EXPECT_EQ(findHangingVertices(doc.mesh()).size(), hangingBefore);
  EXPECT_TRUE(findCoincidentVertices(doc.mesh()).empty());
}

TEST(Transform, TheEventAndItsVectorsSurviveTheProjectFile) {
  const auto path = std::filesystem::temp_directory_path() / ("hexforge-transform-" + std::to_string(::getpid()) + ".hexf");
  std::filesystem::remove(path);
  Mesh expected;
  {
    Document doc = Document::withUnitCube();
    auto project = storage::Project::create(path, doc);
    doc.apply(kTransform, {{"by", Vec3(0.1, -0.25, 1.0 / 3.0)}}, hexes({0}), {.plugin = "core-geometry@0.1.0"});
    doc.apply(kTransform, {{"mode", std::string("rotate")}, {"angle", 17.0}, {"axis", Vec3(1, 2, 3)}}, hexes({0}),
              {.plugin = "core-geometry@0.1.0"});
    expected = doc.mesh();
    project->finish();
  }
  auto opened = storage::Project::openForReading(path);
  EXPECT_TRUE(opened.document->mesh() == expected);
  const Event& e = opened.document->history().event(1);
  EXPECT_EQ(std::get<Vec3>(e.parameters.at("by")), Vec3(0.1, -0.25, 1.0 / 3.0));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hexforge::operators::test
