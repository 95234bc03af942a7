// Feature curves for drawing (gui_core, no GL): the line data holds a target's placed
// curve points as segments, one range per curve; the curves are computed once per blob
// whatever the placement; colours follow the curves and a pairing takes its curve's;
// the edges among a pairing's vertices are the surface edges between them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "hexforge/gui/feature_geometry.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "target_shapes.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

Target cylinderTarget(std::uint32_t id, const Placement& placement) {
  Target t;
  t.id = id;
  t.name = "cyl" + std::to_string(id);
  t.surfaceDigest[0] = 7;  // the same blob for every id
  t.placement = placement;
  t.surface = std::make_shared<TriangleSurface>(test::cylinder(1, 2, 16, 2, 2));
  return t;
}

Placement scaledAndMoved() {
  Placement p;
  p.rows = {0.8, 0, 0, 0.5, 0, 0.8, 0, 0.5, 0, 0, 0.8, -0.5};
  return p;
}

TEST(FeatureGeometry, LineDataHoldsThePlacedCurvePoints) {
  FeatureCurveCache cache;
  const Target t = cylinderTarget(1, scaledAndMoved());
  const auto features = cache.features(t);
  ASSERT_EQ(features->curves.size(), 2u) << "the two rims of the cylinder";
  const FeatureLineData data = featureLineData(t, *features);
  ASSERT_EQ(data.ranges.size(), 2u);
  const std::vector<Vec3> placed = t.placedPoints();
  std::size_t vertex = 0;
  for (std::size_t c = 0; c < 2; ++c) {
    const spatial::FeatureCurve& curve = features->curves[c];
    EXPECT_TRUE(curve.closed);
    EXPECT_EQ(data.ranges[c].first, vertex);
    ASSERT_EQ(data.ranges[c].second, 2 * curve.points.size()) << "a closed curve: as many segments as points";
    for (std::size_t s = 0; s < curve.points.size(); ++s)
      for (int end = 0; end < 2; ++end) {
        const Vec3& p = placed[curve.points[(s + end) % curve.points.size()]];
        for (int k = 0; k < 3; ++k) EXPECT_EQ(data.positions[3 * (vertex + 2 * s + end) + k], float(p[k]));
      }
    // A rim: all at z = -0.5 or 1.1 after the placement.
    const float z = data.positions[3 * vertex + 2];
    EXPECT_TRUE(std::abs(z + 0.5f) < 1e-6f || std::abs(z - 1.1f) < 1e-6f) << z;
    vertex += data.ranges[c].second;
  }
  EXPECT_EQ(data.positions.size(), 3 * vertex);
}

TEST(FeatureGeometry, CurvesAreComputedOncePerBlob) {
  FeatureCurveCache cache;
  const Target a = cylinderTarget(1, {});
  const Target moved = cylinderTarget(1, scaledAndMoved());
  const Target other = cylinderTarget(2, {});  // another target of the same file
  const auto first = cache.features(a);
  EXPECT_EQ(cache.features(moved), first);
  EXPECT_EQ(cache.features(other), first);
  EXPECT_EQ(cache.computations(), 1u);
  cache.retain({});  // no target shows the blob any more
  cache.features(a);
  EXPECT_EQ(cache.computations(), 2u);
}

TEST(FeatureGeometry, ColoursNumberTheCurvesAndAPairingTakesItsCurves) {
  FeatureCurveCache cache;
  const std::vector<Target> targets = {cylinderTarget(4, {}), cylinderTarget(9, scaledAndMoved())};
  const FeatureColours colours(targets, cache);
  EXPECT_EQ(colours.curve(4, 0), 0u);
  EXPECT_EQ(colours.curve(4, 1), 1u);
  EXPECT_EQ(colours.curve(9, 0), 2u);
  EXPECT_NE(featurePaletteColour(0), featurePaletteColour(1));
  const std::vector<FeaturePair> pairs = {{.id = 1, .target = "cyl9", .curve = 1, .angle = 30},
                                          {.id = 2, .target = "cyl4", .curve = 0, .angle = 60}};
  EXPECT_EQ(colours.pairing(targets, pairs, 0), colours.curve(9, 1));
  EXPECT_EQ(colours.pairing(targets, pairs, 1), 4u + 1u) << "not a drawn curve: after the curves";
}

TEST(FeatureGeometry, EdgesAmongAPairingsVerticesAreSurfaceEdges) {
  const Document d(makeGrid(2, 2, 2));
  const Mesh& m = d.mesh();
  // The top rim's front row (y = 0, z = 2) and the top centre vertex.
  std::vector<VertexId> vs = {gridVertexId(2, 2, 0, 0, 2), gridVertexId(2, 2, 1, 0, 2), gridVertexId(2, 2, 2, 0, 2),
                              gridVertexId(2, 2, 1, 1, 2)};
  std::sort(vs.begin(), vs.end());
  const auto edges = edgesAmong(m, vs);
  // (0,0)-(1,0), (1,0)-(2,0) and (1,0)-(1,1): three; (0,0)-(1,1) is a diagonal, no edge.
  EXPECT_EQ(edges.size(), 3u);
  // An interior vertex with a surface one: the edge is inside the mesh, not drawn.
  std::vector<VertexId> inner = {gridVertexId(2, 2, 1, 1, 1), gridVertexId(2, 2, 1, 1, 2)};
  std::sort(inner.begin(), inner.end());
  EXPECT_TRUE(edgesAmong(m, inner).empty());
}

}  // namespace
}  // namespace hexforge::gui
