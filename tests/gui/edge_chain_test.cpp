// Sharp edge chains on the hex surface (gui_core, no GL): a click on a box's top face at
// its rim extends to the whole rim square (4 × n edges) and takes nothing else; the same
// edge clicked from the front face gives the front face's border; a flat edge stays alone.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "hexforge/gui/edge_chain.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/grid.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::gui {
namespace {

using namespace hexforge::kernel;

// Every vertex of the chain satisfies `on`; consecutive edges share a vertex; no repeats.
template <class On>
void expectChainOn(const Mesh& m, const EdgeChain& chain, On on) {
  for (const auto& [a, b] : chain.edges)
    for (VertexId v : {a, b}) EXPECT_TRUE(on(m.position(v))) << "vertex " << v << " off the expected rim";
  for (std::size_t i = 1; i < chain.edges.size(); ++i) {
    const auto& [a, b] = chain.edges[i - 1];
    const auto& [c, d] = chain.edges[i];
    EXPECT_TRUE(a == c || a == d || b == c || b == d) << "edges " << i - 1 << " and " << i;
  }
  const std::set<std::pair<VertexId, VertexId>> distinct(chain.edges.begin(), chain.edges.end());
  EXPECT_EQ(distinct.size(), chain.edges.size());
}

// The boundary face facing `normal` that holds the edge between the vertices at p and q.
struct Pick {
  FaceRef face;
  VertexId a = kNone, b = kNone;
};
Pick pickAt(const Mesh& m, const Vec3& p, const Vec3& q, const Vec3& normal) {
  Pick pick;
  for (HexId h = 0; h < m.hexCount(); ++h) {
    if (!m.isLive(h)) continue;
    for (int k = 0; k < 6; ++k) {
      const FaceRef f{h, std::uint8_t(k)};
      if (!m.isBoundaryFace(f) || faceNormal(m, f).dot(normal) < 0.99) continue;
      const auto c = m.faceVertices(f);
      for (int i = 0; i < 4; ++i) {
        const Vec3 u = m.position(c[i]), w = m.position(c[(i + 1) % 4]);
        if (((u - p).norm() < 1e-12 && (w - q).norm() < 1e-12) || ((u - q).norm() < 1e-12 && (w - p).norm() < 1e-12))
          return {f, c[i], c[(i + 1) % 4]};
      }
    }
  }
  return pick;
}

TEST(EdgeChain, ATopRimEdgeOfAGridExtendsToTheWholeSquare) {
  constexpr int n = 3;
  const Document d(makeGrid(n, n, n));
  const Mesh& m = d.mesh();
  // The top front edge of the first column, (0,0,n)-(1,0,n), clicked on the top face.
  const Pick top = pickAt(m, Vec3(0, 0, n), Vec3(1, 0, n), Vec3(0, 0, 1));
  ASSERT_NE(top.a, kNone);
  ASSERT_TRUE(isSharpSurfaceEdge(m, top.a, top.b));
  const EdgeChain chain = sharpEdgeChain(m, top.face, top.a, top.b);
  EXPECT_TRUE(chain.closed);
  EXPECT_EQ(chain.edges.size(), std::size_t(4 * n));
  expectChainOn(m, chain, [](const Vec3& p) {
    return p.z() == n && (p.x() == 0 || p.x() == n || p.y() == 0 || p.y() == n);
  });
  // The same edge clicked on the front face: the front face's border instead.
  const Pick front = pickAt(m, Vec3(0, 0, n), Vec3(1, 0, n), Vec3(0, -1, 0));
  ASSERT_NE(front.a, kNone);
  const EdgeChain border = sharpEdgeChain(m, front.face, front.a, front.b);
  EXPECT_TRUE(border.closed);
  EXPECT_EQ(border.edges.size(), std::size_t(4 * n));
  expectChainOn(m, border, [](const Vec3& p) {
    return p.y() == 0 && (p.x() == 0 || p.x() == n || p.z() == 0 || p.z() == n);
  });
}

TEST(EdgeChain, APaddedBoxKeepsItsRimAsTheChain) {
  constexpr int n = 2;
  Document d(makeGrid(n, n, n));
  const operators::Pad pad;
  d.apply(pad, {}, {});
  const Mesh& m = d.mesh();
  ASSERT_GT(m.liveHexCount(), std::size_t(n * n * n));
  // The pad's layer lies inside the box: the outer surface keeps the box's rim, with as
  // many edges along it as the grid had, and no pad edge is taken into the chain.
  const Pick top = pickAt(m, Vec3(0, 0, n), Vec3(1, 0, n), Vec3(0, 0, 1));
  ASSERT_NE(top.a, kNone) << "the rim edge is a boundary edge of the padded mesh";
  const EdgeChain chain = sharpEdgeChain(m, top.face, top.a, top.b);
  EXPECT_TRUE(chain.closed);
  EXPECT_EQ(chain.edges.size(), std::size_t(4 * n));
  expectChainOn(m, chain, [](const Vec3& p) {
    return std::abs(p.z() - n) < 1e-12 &&
           (std::abs(p.x()) < 1e-12 || std::abs(p.x() - n) < 1e-12 || std::abs(p.y()) < 1e-12 || std::abs(p.y() - n) < 1e-12);
  });
}

TEST(EdgeChain, AFlatEdgeStaysAloneAndAnInteriorOneIsNothing) {
  constexpr int n = 3;
  const Document d(makeGrid(n, n, n));
  const Mesh& m = d.mesh();
  const Pick flat = pickAt(m, Vec3(1, 1, n), Vec3(2, 1, n), Vec3(0, 0, 1));
  ASSERT_NE(flat.a, kNone);
  EXPECT_FALSE(isSharpSurfaceEdge(m, flat.a, flat.b));
  const EdgeChain alone = sharpEdgeChain(m, flat.face, flat.a, flat.b);
  ASSERT_EQ(alone.edges.size(), 1u);
  EXPECT_EQ(alone.edges[0], std::make_pair(std::min(flat.a, flat.b), std::max(flat.a, flat.b)));
  EXPECT_FALSE(alone.closed);
  // An interior edge is on no surface face: nothing.
  EXPECT_TRUE(sharpEdgeChain(m, FaceRef{kNone, 0}, gridVertexId(n, n, 1, 1, 1), gridVertexId(n, n, 2, 1, 1)).edges.empty());
  // A wider angle: the rim's 90° is not sharp any more.
  const Pick top = pickAt(m, Vec3(0, 0, n), Vec3(1, 0, n), Vec3(0, 0, 1));
  EXPECT_EQ(sharpEdgeChain(m, top.face, top.a, top.b, 95).edges.size(), 1u);
}

}  // namespace
}  // namespace hexforge::gui
