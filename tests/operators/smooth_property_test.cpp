// core.smooth's promises on random edit histories (subdivided, locally refined, extruded,
// jittered): no hex ever inverts, no hex ends below min(floor, what it had), the sharp
// edges stay where they were (a crease vertex slides along its own edge, a corner stays)
// and the surface vertices on the surface as it was, to 1e-12; the vertices of
// non-conforming interfaces do not move, and undo is exact.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "geometry/geometry_operators.hpp"
#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "operator_test_support.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Smooth kSmooth;
const Transform kTransform;

std::vector<HexId> liveHexes(const Mesh& m) {
  std::vector<HexId> out;
  for (HexId h = 0; h < m.hexCount(); ++h)
    if (m.isLive(h)) out.push_back(h);
  return out;
}

// A random history from the cube: subdivide, refine some hexes 3×3×3, extrude some
// boundary faces, then nudge interior and surface vertices (moves that invert are refused
// by transform and skipped).
Document randomMesh(unsigned seed) {
  std::mt19937 rng(seed);
  Document doc = Document::withUnitCube();
  applyChecked(doc, Subdivide2(), {}, {});
  if (rng() % 2) applyChecked(doc, Subdivide2(), {}, {});
  for (int i = 0, n = int(rng() % 3); i < n; ++i) {
    const auto live = liveHexes(doc.mesh());
    applyChecked(doc, Refine3(), {}, hexes({live[rng() % live.size()]}));
  }
  for (int i = 0, n = int(rng() % 4); i < n; ++i) {
    const auto boundary = doc.mesh().boundaryFaces();
    try {
      doc.apply(Extrude(), {}, faces({boundary[rng() % boundary.size()]}), kChecked);
    } catch (const KernelError&) {
    }  // an interface face or a clash: another history
  }
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  for (int i = 0; i < 40; ++i) {
    const VertexId v = VertexId(rng() % doc.mesh().vertexCount());
    if (!doc.mesh().isVertexLive(v)) continue;
    const double scale = std::pow(0.5, double(rng() % 3));  // the finer levels get less
    try {
      doc.apply(kTransform, {{"by", Vec3(jitter(rng), jitter(rng), jitter(rng)) * scale}}, vertices({v}), kChecked);
    } catch (const KernelError&) {
    }
  }
  return doc;
}

// Boundary edges whose faces meet at more than `degrees` (or are not two): each as its two
// end positions.
std::vector<std::pair<Vec3, Vec3>> sharpEdges(const Mesh& m, double degrees) {
  std::map<std::pair<VertexId, VertexId>, std::vector<Vec3>> normals;
  for (FaceRef f : m.boundaryFaces()) {
    const auto q = m.faceVertices(f);
    const Vec3 n = faceNormal(m, f);
    for (int k = 0; k < 4; ++k) normals[std::minmax(q[k], q[(k + 1) % 4])].push_back(n);
  }
  std::vector<std::pair<Vec3, Vec3>> out;
  const double cosSharp = std::cos(degrees * 3.14159265358979323846 / 180);
  for (const auto& [e, ns] : normals)
    if (ns.size() != 2 || ns[0].dot(ns[1]) < cosSharp) out.push_back({m.position(e.first), m.position(e.second)});
  return out;
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

class SmoothRandom : public ::testing::TestWithParam<unsigned> {};

TEST_P(SmoothRandom, NeverInvertsKeepsTheFloorAndTheSharpEdges) {
  Document doc = randomMesh(GetParam());
  const Mesh before = doc.mesh();
  constexpr double kFloor = 0.2;
  std::vector<double> sjBefore(before.hexCount());
  for (HexId h : liveHexes(before)) sjBefore[h] = scaledJacobian(before, h);
  const auto sharp = sharpEdges(before, 30);
  std::vector<std::uint8_t> onSharp(before.vertexCount(), 0);
  for (FaceRef f : before.boundaryFaces())
    for (VertexId v : before.faceVertices(f))
      for (const auto& [a, b] : sharp)
        if (distanceToSegment(before.position(v), a, b) == 0) onSharp[v] = 1;
  const auto pinned = findHangingVertexFaces(before);

  try {
    doc.apply(kSmooth, {{"iterations", std::int64_t(4)}, {"min-quality", kFloor}}, {}, kChecked);
  } catch (const KernelError& e) {
    // Nothing could move: allowed, and then nothing did.
    EXPECT_TRUE(doc.mesh() == before) << e.what();
    return;
  }
  const Mesh& after = doc.mesh();
  std::size_t moved = 0;
  for (HexId h : liveHexes(after)) {
    EXPECT_TRUE(cornersPositive(after.cornerPositions(h))) << "hex " << h << " inverted";
    EXPECT_GE(scaledJacobian(after, h), std::min(kFloor, sjBefore[h]) - 1e-12) << "hex " << h;
  }
  for (VertexId v = 0; v < after.vertexCount(); ++v) {
    if (!after.isVertexLive(v)) continue;
    moved += after.position(v) != before.position(v);
    if (!onSharp[v]) continue;
    // Still on a sharp edge of the mesh before (its own, or the corner where they meet).
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : sharp) nearest = std::min(nearest, distanceToSegment(after.position(v), a, b));
    EXPECT_LE(nearest, 1e-12) << "sharp vertex " << v << " left its edge";
  }
  // Surface vertices stay on the surface as it was: on a boundary quad of their star.
  std::vector<std::vector<FaceRef>> star(before.vertexCount());
  for (FaceRef f : before.boundaryFaces())
    for (VertexId v : before.faceVertices(f)) star[v].push_back(f);
  for (VertexId v = 0; v < after.vertexCount(); ++v) {
    if (star[v].empty() || !after.isVertexLive(v) || after.position(v) == before.position(v)) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (FaceRef f : star[v]) {
      std::array<Vec3, 4> q;
      const auto ids = before.faceVertices(f);
      for (int k = 0; k < 4; ++k) q[k] = before.position(ids[k]);
      if (const auto uv = closestBilinearParameters(q, after.position(v)))
        nearest = std::min(nearest, (bilinearPoint(q, std::clamp((*uv)[0], 0.0, 1.0), std::clamp((*uv)[1], 0.0, 1.0)) -
                                     after.position(v)).norm());
    }
    EXPECT_LE(nearest, 1e-12) << "surface vertex " << v << " left the surface";
  }
  for (const HangingVertex& hv : pinned) {
    EXPECT_EQ(after.position(hv.vertex), before.position(hv.vertex)) << "hanging vertex " << hv.vertex << " moved";
    for (VertexId c : after.faceVertices(hv.face)) EXPECT_EQ(after.position(c), before.position(c));
  }
  EXPECT_GT(moved, 0u);
  doc.undo();
  EXPECT_TRUE(doc.mesh() == before);
}

INSTANTIATE_TEST_SUITE_P(Histories, SmoothRandom, ::testing::Range(1u, 13u));

}  // namespace
}  // namespace hexforge::operators::test
