// core.pad: pillowing a cube, one face of it, and a notched block; the surface stays, the
// boundary edges get valence 2, the volume is kept; refusals.

#include <gtest/gtest.h>

#include "operator_test_support.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Pad kPad;

TEST(Pad, ACubeGetsACoreAndSixPillowsAndNoValenceOneEdge) {
  Document doc = Document::withUnitCube();
  const Mesh before = doc.mesh();
  EXPECT_EQ(computeStatistics(before).singularBoundaryEdges, 12u);
  const auto r = applyChecked(doc, kPad, {}, {});
  EXPECT_EQ(r.label, "Pad 6 faces");
  const Mesh& m = doc.mesh();
  EXPECT_EQ(m.liveHexCount(), 7u);
  EXPECT_EQ(m.vertexCount(), 16u);
  for (VertexId v = 0; v < 8; ++v) EXPECT_EQ(m.position(v), before.position(v));  // the surface stays
  for (VertexId v = 8; v < 16; ++v)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(std::abs(m.position(v)[k] - 0.5), 0.25, 1e-12) << v;  // every face plane moved in by 0.25
  const auto s = computeStatistics(m);
  EXPECT_EQ(s.singularBoundaryEdges, 0u);
  EXPECT_EQ(s.genus, 0);
  EXPECT_EQ(s.hangingVertices, 0u);
  EXPECT_GT(s.sjMin, 0.0);
  EXPECT_NEAR(meshVolume(m), 1.0, 1e-12);
  doc.undo();
  EXPECT_TRUE(doc.mesh() == before);
}

TEST(Pad, SmoothingRelaxesTheLayerAndTheCoreButNotTheSurface) {
  // A sheared, jittered block: its padded layer is far from ideal.
  HexSoup soup = shearedGrid(4, 3, 3);
  for (std::size_t i = 0; i < soup.points.size(); ++i) soup.points[i].z() += 0.07 * double((i * 7919) % 5) / 5.0;
  Document plain(soup, "block", 0), smoothed(soup, "block", 0);
  applyChecked(plain, kPad, {{"thickness", 0.3}}, {});
  const auto r = applyChecked(smoothed, kPad, {{"thickness", 0.3}, {"smoothing", std::int64_t(8)}}, {});
  EXPECT_NE(r.label.find("Pad 66 faces, Smooth "), std::string::npos) << r.label;
  const Mesh &a = plain.mesh(), &b = smoothed.mesh();
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  ASSERT_EQ(a.hexCount(), b.hexCount());
  // The surface stays (every vertex of a boundary face); the layer's inner side and the
  // core relax.
  std::vector<std::uint8_t> onSurface(a.vertexCount(), 0);
  for (FaceRef f : a.boundaryFaces())
    for (VertexId v : a.faceVertices(f)) onSurface[v] = 1;
  std::size_t movedCopies = 0;
  for (VertexId v = 0; v < a.vertexCount(); ++v) {
    if (onSurface[v]) EXPECT_EQ(a.position(v), b.position(v)) << "surface vertex " << v << " moved";
    else if (v >= soup.points.size()) movedCopies += a.position(v) != b.position(v);
  }
  EXPECT_GT(movedCopies, 0u);
  const auto sa = computeStatistics(a), sb = computeStatistics(b);
  EXPECT_EQ(sb.singularBoundaryEdges, sa.singularBoundaryEdges);
  EXPECT_GE(sb.sjMin, std::min(0.2, sa.sjMin));
  EXPECT_GT(sb.sjAvg, sa.sjAvg);
  smoothed.undo();
  EXPECT_TRUE(smoothed.mesh() == Document(soup, "block", 0).mesh());
}

TEST(Pad, OneFaceGetsALayerFlushWithTheSidesAround) {
  Document doc(makeGrid(2, 2, 1), "grid", 0);
  std::vector<FaceRef> top;
  for (FaceRef f : doc.mesh().boundaryFaces())
    if (faceNormal(doc.mesh(), f).z() > 0.5) top.push_back(f);
  ASSERT_EQ(top.size(), 4u);
  applyChecked(doc, kPad, {{"thickness", 0.2}}, faces(top));
  const Mesh& m = doc.mesh();
  EXPECT_EQ(m.liveHexCount(), 8u);
  EXPECT_EQ(m.vertexCount(), 18u + 9);
  for (VertexId v = 18; v < m.vertexCount(); ++v) EXPECT_NEAR(m.position(v).z(), 0.8, 1e-12) << v;
  const auto s = computeStatistics(m);
  EXPECT_NEAR(s.sjMin, 1.0, 1e-12);  // every hex still a box: the layer's sides lie in the block's sides
  EXPECT_EQ(s.hangingVertices, 0u);
  EXPECT_NEAR(meshVolume(m), 4.0, 1e-12);
}

TEST(Pad, ANotchedBlockLosesItsValenceThreeEdge) {
  Document doc(makeGrid(2, 2, 1), "grid", 0);
  doc.apply(Remove(), {}, hexes({3}), kChecked);
  EXPECT_GT(computeStatistics(doc.mesh()).singularBoundaryEdges, 0u);
  applyChecked(doc, kPad, {}, {});
  const auto s = computeStatistics(doc.mesh());
  EXPECT_EQ(s.singularBoundaryEdges, 0u);
  EXPECT_GT(s.sjMin, 0.0);
  EXPECT_NEAR(meshVolume(doc.mesh()), 3.0, 1e-12);
}

TEST(Pad, RefusalsSayWhyAndChangeNothing) {
  Document doc = Document::withUnitCube();
  applyChecked(doc, Subdivide2(), {}, {});
  applyChecked(doc, Refine3(), {}, hexes({1}));
  const Mesh before = doc.mesh();
  try {
    doc.apply(kPad, {}, {}, kChecked);
    ADD_FAILURE() << "padded a non-conforming mesh";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("run make-conforming first"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(doc.mesh() == before);
  Document cube = Document::withUnitCube();
  try {
    cube.apply(kPad, {{"thickness", 0.6}}, {}, kChecked);  // past the middle: the core turns inside out
    ADD_FAILURE() << "accepted a layer thicker than half the cube";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("use a smaller thickness"), std::string::npos) << e.what();
  }
  EXPECT_EQ(cube.history().size(), 1u);
  // Half of a flat side: the layer would have to end inside the plane.
  Document bar(makeGrid(2, 1, 1), "bar", 0);
  std::vector<FaceRef> half;
  for (FaceRef f : bar.mesh().boundaryFaces())
    if (f.hex == 1 && faceNormal(bar.mesh(), f).y() < -0.5) half.push_back(f);
  ASSERT_EQ(half.size(), 1u);
  try {
    bar.apply(kPad, {}, faces(half), kChecked);
    ADD_FAILURE() << "padded half a flat side";
  } catch (const KernelError& e) {
    EXPECT_NE(std::string(e.what()).find("end in the middle of a flat surface"), std::string::npos) << e.what();
  }
  EXPECT_EQ(bar.history().size(), 1u);
}

}  // namespace
}  // namespace hexforge::operators::test
