// The untangling figure of the remeshing issue: core.untangle on a ~10K-hex grid (22³ =
// 10,648 hexes) with 5 % of its hexes inverted by a deterministic random perturbation of
// interior vertices (target ≤ 2 s on the 2-core machine). Boundary fixed, sj-floor 0.
// And a few tangles in the 1M grid: the cost of mending them.

#include <random>

#include "hexforge/kernel/errors.hpp"

#include "geometry/geometry_operators.hpp"
#include "harness.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/quality.hpp"
#include "untangle/untangle_operators.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::kernel;

const operators::Untangle kUntangle;
const operators::Transform kTransform;

std::size_t invertedCount(const HexSoup& soup) {
  std::size_t n = 0;
  for (const auto& h : soup.hexes) {
    std::array<Vec3, 8> c;
    for (int k = 0; k < 8; ++k) c[k] = soup.points[h[k]];
    n += !(scaledJacobian(c) > 0);
  }
  return n;
}

// Interior vertices of an n³ grid, picked with a fixed seed, each pushed by up to 0.9
// spacings per axis (often past a neighbour), until `fraction` of the hexes are inverted;
// then the document, its pushes made as free moves (core.transform, allow-inverted=true:
// the kernel refuses an inverted initial mesh), one event each.
Document tangledGrid(int n, double fraction) {
  HexSoup soup = makeGrid(n, n, n);
  std::mt19937 rng(2021);
  std::uniform_int_distribution<int> index(1, n - 1);
  std::uniform_real_distribution<double> push(-0.9, 0.9);
  const std::size_t goal = std::size_t(fraction * double(soup.hexes.size()));
  std::vector<std::pair<VertexId, Vec3>> pushes;
  HexSoup moved = soup;
  while (invertedCount(moved) < goal)
    for (int k = 0; k < 10; ++k) {
      const VertexId v = gridVertexId(n, n, index(rng), index(rng), index(rng));
      const Vec3 by(push(rng), push(rng), push(rng));
      moved.points[v] += by;
      pushes.emplace_back(v, by);
    }
  Document doc(std::move(soup), "grid", 0);
  for (const auto& [v, by] : pushes)
    doc.apply(kTransform, {{"by", by}, {"allow-inverted", true}}, Selection{.vertices = {v}});
  return doc;
}

Register untangleGrid("untangle.grid_10k_5pct", [](const Context& ctx) {
  const int n = ctx.quick ? 8 : 22;
  Document doc = tangledGrid(n, 0.05);
  const EventId tangled = doc.head();
  Result r{"untangle.grid_10k_5pct", doc.mesh().liveHexCount(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 1 : 11, [&] {
    if (doc.head() != tangled) doc.undo();
  }, [&] { doc.apply(kUntangle, {}, {}); });
  // Untimed: the figure is only worth something if the mesh is untangled.
  std::size_t left = 0;
  for (HexId h = 0; h < doc.mesh().hexCount(); ++h) left += !(scaledJacobian(doc.mesh(), h) > 0);
  if (left != 0 || doc.head() == tangled) throw KernelError("untangle.grid_10k_5pct: the mesh is still tangled");
  return std::vector<Result>{r};
});

// The cost follows the tangle, not the mesh: ten vertices of the 1M grid (100³) pushed past
// a neighbour, far apart; the first attempt (2 rings) mends each. What is left of the mesh
// size: the region's scans (boundary, scaled Jacobians before) and the moves' commit checks.
Register untangleLocal("untangle.grid_1m_local", [](const Context& ctx) {
  const int n = ctx.quick ? 20 : 100;
  Document doc(makeGrid(n, n, n), "grid", 0);
  for (int t = 0; t < 10; ++t) {
    const int i = 2 + (t * 37) % (n - 4), j = 2 + (t * 53) % (n - 4), k = 2 + (t * 71) % (n - 4);
    doc.apply(kTransform, {{"by", Vec3(1.3, 0.2, -0.1)}, {"allow-inverted", true}},
              Selection{.vertices = {gridVertexId(n, n, i, j, k)}});
  }
  const EventId tangled = doc.head();
  Result r{"untangle.grid_1m_local", doc.mesh().liveHexCount(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 1 : 5, [&] {
    if (doc.head() != tangled) doc.undo();
  }, [&] { doc.apply(kUntangle, {}, {}); });
  if (doc.head() == tangled) throw KernelError("untangle.grid_1m_local: nothing was untangled");
  return std::vector<Result>{r};
});

}  // namespace
}  // namespace hexforge::bench
