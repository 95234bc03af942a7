// core.project onto targets generated here (a sphere, a torus): fidelity measured as the
// symmetric Hausdorff distance over the bounding-box diagonal, quality as the scaled
// Jacobian of every hex, exactness as undo, redo and re-application bit for bit.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "hexforge/kernel/quality.hpp"
#include "hexforge/spatial/sharp_features.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "hexforge/storage/blobs.hpp"
#include "operator_test_support.hpp"
#include "project/project_operators.hpp"
#include "refine/refine_operators.hpp"
#include "projection_fidelity.hpp"
#include "target_shapes.hpp"
#include "targets/target_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

using hexforge::test::hausdorff;

const TargetAdd kTargetAdd;
const Project kProject;
const Refine3 kRefine3;
const Subdivide2 kSubdivide2;
const Pad kPad;

void addTarget(Document& doc, const TriangleSurface& surface, const std::string& name) {
  ApplyOptions options = kChecked;
  options.files = {{"file", storage::triangleSurfaceBlob(surface)}};
  doc.apply(kTargetAdd, {{"file", name + ".obj"}}, {}, options);
}

double minScaledJacobian(const Mesh& m) {
  double least = 1;
  for (HexId h = 0; h < m.hexCount(); ++h)
    if (m.isLive(h)) least = std::min(least, scaledJacobian(m, h));
  return least;
}

// A cube [0,1]³ in n³ hexes (n = 6 or 9) with a padded layer: no hex has two faces on the
// surface, so every corner can bend onto a curved target.
Document paddedCube(int n = 6) {
  Document doc(makeGrid(1, 1, 1), "cube", 0);
  applyChecked(doc, kRefine3, {}, hexes({0}));
  if (n == 9) {
    std::vector<HexId> all;
    for (HexId h = 0; h < doc.mesh().hexCount(); ++h)
      if (doc.mesh().isLive(h)) all.push_back(h);
    applyChecked(doc, kRefine3, {}, hexes(all));
  } else {
    applyChecked(doc, kSubdivide2, {}, {});
  }
  applyChecked(doc, kPad, {}, {});
  return doc;
}

TEST(Projection, CubeOntoSphereWithinHalfAPercent) {
  Document doc = paddedCube(9);
  const TriangleSurface sphere = hexforge::test::icosphere(0.7, 4, Vec3(0.5, 0.5, 0.5));
  addTarget(doc, sphere, "sphere");
  const double before = hausdorff(doc.mesh(), sphere) / hexforge::test::boundingDiagonal(sphere);
  applyChecked(doc, kProject, {}, {});
  const double after = hausdorff(doc.mesh(), sphere) / hexforge::test::boundingDiagonal(sphere);
  EXPECT_GT(before, 0.05);
  EXPECT_LE(after, 0.005) << "before " << before;
  EXPECT_GT(minScaledJacobian(doc.mesh()), 0.05);
  EXPECT_FALSE(doc.history().event(doc.head()).invertsElements);
}

TEST(Projection, RingOntoTorusWithinHalfAPercent) {
  // A square ring around the torus tube (R = 2, r = 0.5): the tube fits inside it.
  Document doc(hexforge::test::hexRing(1.45, 2.55, -0.55, 0.55, 48, 4), "ring", 0);
  applyChecked(doc, kPad, {}, {});
  const TriangleSurface torus = hexforge::test::torus(2, 0.5, 96, 32);
  addTarget(doc, torus, "torus");
  applyChecked(doc, kProject, {{"iterations", std::int64_t(20)}}, {});
  const double after = hausdorff(doc.mesh(), torus) / hexforge::test::boundingDiagonal(torus);
  EXPECT_LE(after, 0.005);
  EXPECT_GT(minScaledJacobian(doc.mesh()), 0.05);
}

// The HexBox paper's Torus (Table 1: 192 hexes, scaled Jacobian min 0.0824, average 0.6618):
// its boundary is the target, a 16-sector ring of 2 × 2 hexes across is padded around it
// and projected. At least as good as the paper's on both figures, and close to the target.
TEST(Projection, ThePapersTorusAtLeastAsGoodAsHexBox) {
  auto loaded = storage::loadMesh(std::filesystem::path(HEXFORGE_MODELS_DIR) / "Torus.mesh");
  // All the mesh's points, the interior ones too: a target's unused points are kept (as
  // OBJ files may have them) and the projection must not be pulled by them.
  TriangleSurface target;
  target.points = loaded.mesh.positions();
  for (const FaceRef f : loaded.mesh.boundaryFaces()) {
    const auto q = loaded.mesh.faceVertices(f);
    target.triangles.push_back({q[0], q[1], q[2]});
    target.triangles.push_back({q[0], q[2], q[3]});
  }
  TriangleSurface used = target;  // for the measure: only the surface's own points
  {
    std::vector<std::uint32_t> id(used.points.size(), kNone);
    std::vector<Vec3> points;
    for (auto& t : used.triangles)
      for (auto& c : t) {
        if (id[c] == kNone) id[c] = std::uint32_t(points.size()), points.push_back(used.points[c]);
        c = id[c];
      }
    used.points = std::move(points);
  }
  // The paper's torus turns about x, the ring about z: the target is turned to the ring.
  Document doc(hexforge::test::hexRing(1.62 - 0.85, 1.62 + 0.85, -0.85, 0.85, 16, 2), "ring", 0);
  applyChecked(doc, kPad, {}, {});
  ApplyOptions options = kChecked;
  options.files = {{"file", storage::triangleSurfaceBlob(target)}};
  doc.apply(kTargetAdd, {{"file", std::string("Torus.obj")}, {"rotate", Vec3(0, -90, 0)}}, {}, options);
  applyChecked(doc, kProject, {{"iterations", std::int64_t(20)}}, {});
  const Target& placed = doc.state().targets().front();
  TriangleSurface turned = used;
  for (Vec3& p : turned.points) p = placed.placement.apply(p);
  const double distance = hausdorff(doc.mesh(), turned) / hexforge::test::boundingDiagonal(turned);
  const MeshStatistics stats = computeStatistics(doc.mesh());
  EXPECT_EQ(doc.mesh().liveHexCount(), 192u);
  EXPECT_GE(stats.sjMin, 0.0824);
  EXPECT_GE(stats.sjAvg, 0.6618);
  // Two surfaces of the same coarseness (16 × 8 quads), their vertices not at the same
  // places: every hex surface vertex is on the target (the label says "within 0"), but the
  // quads between them are chords of another polyhedron. Measured 1.65 %.
  EXPECT_LE(distance, 0.02);
  std::printf("paper's torus: Hausdorff %.4f %% of the diagonal, SJ min %.4f avg %.4f (HexBox: 0.0824, 0.6618)\n",
              100 * distance, stats.sjMin, stats.sjAvg);
}

// A block with sharp rims: the box's top and bottom edge loops are paired with the
// cylinder's rim circles, so they end on them (to rounding) instead of being rounded off.
TEST(Projection, BlockOntoCylinderKeepsTheRimsSharp) {
  HexSoup soup = makeGrid(6, 6, 6);
  for (Vec3& p : soup.points) p = Vec3(-0.8 + 1.6 * p.x() / 6, -0.8 + 1.6 * p.y() / 6, 0.2 + 1.6 * p.z() / 6);
  Document doc(soup, "block", 0);
  applyChecked(doc, kPad, {}, {});
  const TriangleSurface cylinder = hexforge::test::cylinder(1, 2, 256, 16, 8);
  addTarget(doc, cylinder, "cylinder");
  // The rim loops: surface vertices on the top (bottom) face's border.
  auto rim = [&](double z) {
    std::vector<VertexId> out;
    for (VertexId v = 0; v < doc.mesh().vertexCount(); ++v) {
      const Vec3& p = doc.mesh().position(v);
      if (doc.mesh().isVertexLive(v) && std::abs(p.z() - z) < 1e-12 &&
          (std::abs(std::abs(p.x()) - 0.8) < 1e-12 || std::abs(std::abs(p.y()) - 0.8) < 1e-12))
        out.push_back(v);
    }
    return out;
  };
  const std::vector<VertexId> top = rim(1.8), bottom = rim(0.2);
  ASSERT_EQ(top.size(), 24u);
  const PairFeature pair;
  const auto paired = applyChecked(doc, pair, {}, vertices(top));
  EXPECT_NE(paired.label.find("closed"), std::string::npos) << paired.label;
  applyChecked(doc, pair, {}, vertices(bottom));
  ASSERT_EQ(doc.state().featurePairs().size(), 2u);
  const auto projected = applyChecked(doc, kProject, {{"iterations", std::int64_t(10)}}, {});
  EXPECT_EQ(projected.label.find("unpaired"), std::string::npos) << projected.label;
  const spatial::SharpFeatures features = spatial::sharpFeatures(cylinder, 30);
  ASSERT_EQ(features.curves.size(), 2u);
  for (const auto* loop : {&top, &bottom})
    for (VertexId v : *loop) {
      double d = INFINITY;
      for (const auto& c : features.curves)
        d = std::min(d, spatial::closestPointOnCurve(cylinder.points, c, doc.mesh().position(v)).distance);
      EXPECT_LT(d, 1e-9) << "rim vertex " << v;
    }
  EXPECT_GT(minScaledJacobian(doc.mesh()), 0.05);
  EXPECT_LE(hausdorff(doc.mesh(), cylinder) / hexforge::test::boundingDiagonal(cylinder), 0.005);
  // Without the pairings the rims are rounded off: farther from the target.
  Document plain(soup, "block", 0);
  applyChecked(plain, kPad, {}, {});
  addTarget(plain, cylinder, "cylinder");
  const auto unpaired = applyChecked(plain, kProject, {{"iterations", std::int64_t(10)}}, {});
  EXPECT_NE(unpaired.label.find("2 sharp curves of cylinder unpaired"), std::string::npos) << unpaired.label;
  const double withPairs = hausdorff(doc.mesh(), cylinder), without = hausdorff(plain.mesh(), cylinder);
  EXPECT_GT(without, 2 * withPairs);
  std::printf("cylinder: Hausdorff %.3f %% of the diagonal with the rims paired, %.3f %% without; min SJ %.3f\n",
              100 * withPairs / hexforge::test::boundingDiagonal(cylinder),
              100 * without / hexforge::test::boundingDiagonal(cylinder), minScaledJacobian(doc.mesh()));
  // Undo of a pairing is exact; removing the target ends its pairings.
  doc.undo();
  doc.undo();
  EXPECT_EQ(doc.state().featurePairs().size(), 1u);
  const TargetRemove remove;
  applyChecked(doc, remove, {}, {});
  EXPECT_TRUE(doc.state().featurePairs().empty());
  EXPECT_FALSE(doc.state().anySets());
}

TEST(Projection, UndoRedoAndReapplyAreExact) {
  Document doc = paddedCube();
  addTarget(doc, hexforge::test::icosphere(0.7, 3, Vec3(0.5, 0.5, 0.5)), "sphere");
  const Parameters p{{"iterations", std::int64_t(3)}, {"weights", std::string("bilinear-length")}};
  expectUndoAndReplayExact(doc, [&] { applyChecked(doc, kProject, p, {}); });
  const Mesh projected = doc.mesh();
  doc.undo();
  doc.redo();
  EXPECT_TRUE(doc.mesh() == projected);
}

TEST(Projection, FreeProjectionMayInvertAndSaysSo) {
  // A sphere well inside the cube's interior vertices (at 1/3 and 2/3): the surface cannot
  // shrink onto it without passing them.
  Document doc(makeGrid(1, 1, 1), "cube", 0);
  applyChecked(doc, kRefine3, {}, hexes({0}));
  addTarget(doc, hexforge::test::icosphere(0.1, 3, Vec3(0.5, 0.5, 0.5)), "sphere");
  applyChecked(doc, kProject, {{"iterations", std::int64_t(3)}}, {});
  EXPECT_GE(minScaledJacobian(doc.mesh()), 0.05);
  EXPECT_FALSE(doc.history().event(doc.head()).invertsElements);
  doc.undo();
  const auto free = doc.apply(kProject, {{"free", true}, {"iterations", std::int64_t(3)}}, {}, kChecked);
  ASSERT_NE(free.event, kNone);
  EXPECT_TRUE(doc.history().event(free.event).invertsElements);
  EXPECT_LT(minScaledJacobian(doc.mesh()), 0);
}

TEST(Projection, RefusesWithoutATargetAndNamesTheChoices) {
  Document doc = paddedCube();
  expectRefusal(doc, [&] { doc.apply(kProject, {}, {}, kChecked); }, {"no target surface", "target-add"});
  addTarget(doc, hexforge::test::icosphere(0.7, 2), "a");
  addTarget(doc, hexforge::test::icosphere(0.5, 2), "b");
  expectRefusal(doc, [&] { doc.apply(kProject, {}, {}, kChecked); }, {"2 targets", "a, b", "target=NAME"});
  expectRefusal(doc, [&] { doc.apply(kProject, {{"target", std::string("c")}}, {}, kChecked); }, {"no target named 'c'"});
}

}  // namespace
}  // namespace hexforge::operators::test
