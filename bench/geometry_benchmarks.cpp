// Shaping figures of issue 12 on a 100³ = 1M-hex grid: a one-vertex move event including
// the project's SQLite commit, one smoothing iteration over every vertex (line search on),
// and a loop cut through a 100×100 sheet. The preview of a big translate, which includes
// the viewport's buffer update, is in gui_benchmarks.cpp (gui.preview_translate).

#include "geometry/geometry_operators.hpp"
#include "harness.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/storage/project.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::kernel;

const operators::Transform kTransform;
const operators::Smooth kSmooth;
const operators::LoopCut kLoopCut;

int edge(const Context& ctx) { return ctx.quick ? 12 : 100; }

VertexId gridVertex(int n, int i, int j, int k) { return gridVertexId(n, n, i, j, k); }

Register moveVertexEvent("geometry.move_vertex_event", [](const Context& ctx) {
  const int n = edge(ctx);
  const auto path = scratchPath("move.hexf");
  removeProjectFiles(path);
  Document doc(makeGrid(n, n, n), "grid", 0);
  auto project = storage::Project::create(path, doc);
  // Interior vertices, a new one each time, nudged by a hundredth of the spacing: each
  // event is what a G, X, "0.01", Enter makes.
  Result r{"geometry.move_vertex_event", doc.mesh().liveHexCount(), "ms", {}};
  int i = 0;
  const Parameters by{{"mode", std::string("translate")}, {"by", Vec3(0.01, 0, 0)}};
  r.samples = timeRuns(ctx.quick ? 5 : 501, nullptr, [&] {
    const int a = 1 + i % (n - 1), b = 1 + (i / (n - 1)) % (n - 1);
    ++i;
    doc.apply(kTransform, by, Selection{.vertices = {gridVertex(n, a, b, n / 2)}});
  });
  project.reset();
  removeProjectFiles(path);
  return std::vector<Result>{r};
});

Register smoothIteration("geometry.smooth_iteration", [](const Context& ctx) {
  const int n = edge(ctx);
  Document doc(makeGrid(n, n, n), "grid", 0);
  // A grid is already smooth; jitter the interior so that the iteration has work (every
  // vertex moves and every hex's line search runs).
  {
    Selection all;
    for (int k = 1; k < n; ++k)
      for (int j = 1; j < n; ++j)
        for (int i = 1; i < n; ++i)
          if ((i + j + k) % 2 == 0) all.vertices.push_back(gridVertex(n, i, j, k));
    doc.apply(kTransform, {{"mode", std::string("translate")}, {"by", Vec3(0.2, 0.1, -0.15)}}, all);
  }
  const Parameters once{{"iterations", std::int64_t(1)}};
  Result r{"geometry.smooth_iteration", doc.mesh().liveHexCount(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 2 : 5, [&] {
    if (doc.head() != 1) doc.undo();
  }, [&] { doc.apply(kSmooth, once, {}); });
  return std::vector<Result>{r};
});

Register loopCut("geometry.loop_cut", [](const Context& ctx) {
  const int n = edge(ctx);
  Document doc(makeGrid(n, n, n), "grid", 0);
  // A vertical edge in the middle: its sheet is the n×n slab of hexes between the two
  // z-planes of its ends, which the cut splits into two slabs.
  const Selection edgeSel{.edges = {{gridVertex(n, n / 2, n / 2, n / 2), gridVertex(n, n / 2, n / 2, n / 2 + 1)}}};
  Result r{"geometry.loop_cut", doc.mesh().liveHexCount(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 2 : 11, [&] {
    if (doc.head() != 0) doc.undo();
  }, [&] { doc.apply(kLoopCut, {}, edgeSel); });
  return std::vector<Result>{r};
});

}  // namespace
}  // namespace hexforge::bench
