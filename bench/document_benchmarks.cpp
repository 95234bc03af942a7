// Event-sourced document and project file figures: appending a small event to a big
// project, opening a long history, checkout between distant leaves, bytes per event.

#include <filesystem>

#include "harness.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/storage/project.hpp"
#include "refine/refine_operators.hpp"
#include "test_operators.hpp"

namespace hexforge::bench {
namespace {

namespace fs = std::filesystem;
using namespace hexforge::kernel;

const test::ExtrudeFacesOperator kExtrude;
const test::MoveVerticesOperator kMove;
const operators::Subdivide2 kSubdivide;

// A local edit: one hex extruded on a boundary face of the grid's top layer.
Selection topFace(const Mesh& m, std::size_t n, std::size_t i) {
  Selection s;
  const HexId h = HexId((n * n * (n - 1)) + (i % (n * n)));
  s.faces = {{h, 1}};
  if (!m.isBoundaryFace(s.faces[0])) s.faces = {m.boundaryFaces().back()};
  return s;
}

Register appendEvent("project.append_event", [](const Context& ctx) {
  const std::size_t n = ctx.quick ? 10 : 100;
  const auto path = scratchPath("append.hexf");
  removeProjectFiles(path);
  Document doc(makeGrid(int(n), int(n), int(n)), "grid", 0);
  auto project = storage::Project::create(path, doc);
  std::size_t i = 0;
  // Enough events that a count-based checkpoint would fall among them: none may (they are
  // written off the commit, by writeCheckpointIfDue), so max stays near the median.
  Result r{"project.append_event", n * n * n, "ms", {}};
  r.samples = timeRuns(ctx.quick ? 5 : 600, nullptr, [&] { doc.apply(kExtrude, {}, topFace(doc.mesh(), n, i++)); });
  Result undo{"project.undo_event", n * n * n, "ms", {}};
  undo.samples = timeRuns(ctx.quick ? 3 : 21, nullptr, [&] { doc.undo(); });
  // What the checkpoint costs when the host writes it (idle time in the GUI, after the
  // reply in the CLI): the whole state.
  Result checkpoint{"project.checkpoint_write", n * n * n, "ms", {}};
  storage::ProjectOptions everyEvent{.checkpointMaxEvents = 1};
  {
    project.reset();
    auto opened = storage::Project::open(path, everyEvent);
    checkpoint.samples = timeRuns(ctx.quick ? 2 : 3, nullptr, [&] {
      opened.document->apply(kExtrude, {}, topFace(opened.document->mesh(), n, i++));
      opened.project->writeCheckpointIfDue();
    });
  }
  removeProjectFiles(path);
  return std::vector<Result>{r, undo, checkpoint};
});

Register openLong("project.open", [](const Context& ctx) {
  // 10,000 events on a ~100K-hex state (46×46×47 grid), mostly small moves and extrusions.
  const int n = ctx.quick ? 10 : 46;
  const std::size_t events = ctx.quick ? 200 : 10000;
  const auto path = scratchPath("open.hexf");
  removeProjectFiles(path);
  std::size_t sizeAfterRoot = 0;
  {
    Document doc(makeGrid(n, n, n + 1), "grid", 0);
    auto project = storage::Project::create(path, doc);
    project.reset();
    sizeAfterRoot = fs::file_size(path);
    auto opened = storage::Project::open(path);
    for (std::size_t i = 0; i < events; ++i) {
      if (i % 50 == 0) opened.project->writeCheckpointIfDue();  // as the GUI when idle, the CLI per command
      if (i % 5 == 0) {
        opened.document->apply(kExtrude, {{"distance", 0.25}}, topFace(opened.document->mesh(), std::size_t(n), i));
      } else {
        Selection s;
        s.vertices = {VertexId(opened.document->mesh().vertexCount() - 1)};
        opened.document->apply(kMove, {{"dz", 0.0001}}, s);
      }
    }
  }
  const std::size_t hexes = storage::Project::open(path).document->mesh().liveHexCount();
  Result r{"project.open", hexes, "ms", {}};
  r.samples = timeRuns(ctx.quick ? 3 : 5, nullptr, [&] { (void)storage::Project::open(path); });
  Result bytes{"project.bytes_per_event", hexes, "bytes/event",
               {double(fs::file_size(path) - sizeAfterRoot) / double(events)}};
  removeProjectFiles(path);
  return std::vector<Result>{r, bytes};
});

Register openSubdivided("project.open_subdivided", [](const Context& ctx) {
  // The review's big project: a cube subdivided 7 times (2,097,152 hexes), every event a
  // global refinement. Opening must cost about a load of the head state; reading the
  // history (log) must not build the mesh at all.
  const int times = ctx.quick ? 3 : 7;
  const auto path = scratchPath("subdivided.hexf");
  removeProjectFiles(path);
  {
    Document doc = Document::withUnitCube();
    auto project = storage::Project::create(path, doc);
    for (int k = 0; k < times; ++k) {
      doc.apply(kSubdivide, {}, {});
      project->writeCheckpointIfDue();
    }
  }
  const std::size_t hexes = std::size_t(1) << (3 * times);
  Result open{"project.open_subdivided", hexes, "ms", {}}, history{"project.read_history", hexes, "ms", {}};
  open.samples = timeRuns(ctx.quick ? 2 : 3, nullptr, [&] { (void)storage::Project::openForReading(path); });
  history.samples = timeRuns(ctx.quick ? 3 : 11, nullptr, [&] { (void)storage::Project::readHistory(path); });
  removeProjectFiles(path);
  return std::vector<Result>{open, history};
});

Register checkoutLeaves("project.checkout_leaves", [](const Context& ctx) {
  // Two branches of 500 events each from the root: the leaves are 1,000 events apart.
  const std::size_t branch = ctx.quick ? 50 : 500;
  const auto path = scratchPath("checkout.hexf");
  removeProjectFiles(path);
  Document doc(makeGrid(20, 20, 20), "grid", 0);
  auto project = storage::Project::create(path, doc);
  for (int b = 0; b < 2; ++b) {
    doc.checkout(0);
    for (std::size_t i = 0; i < branch; ++i) doc.apply(kExtrude, {{"distance", 0.1 + 0.1 * b}}, topFace(doc.mesh(), 20, i));
  }
  const auto leaves = doc.history().leaves();
  std::size_t k = 0;
  Result r{"project.checkout_leaves", doc.mesh().liveHexCount(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 3 : 11, nullptr, [&] { doc.checkout(leaves[k++ % 2]); });
  project.reset();
  removeProjectFiles(path);
  return std::vector<Result>{r};
});

Register meshAt("document.mesh_at", [](const Context& ctx) {
  // Document::meshAt on a 1M-hex history (the history panel's "Export this state"):
  //  - mesh_at.other_branch: two branches of 100 local edits from a 100³ grid, head at
  //    one leaf, the other leaf asked for: a copy of head's mesh moved along the route;
  //  - mesh_at.before_subdivision: a 50³ grid subdivided once (1M hexes), the state
  //    before it asked for: rebuilt from the root's path, not reached by reverting the
  //    subdivision (mesh_at.by_revert: what that costs — the copy-and-replay the history
  //    panel did before).
  const std::size_t n = ctx.quick ? 20 : 100, edits = ctx.quick ? 10 : 100;
  Document doc(makeGrid(int(n), int(n), int(n)), "grid", 0);
  for (int b = 0; b < 2; ++b) {
    doc.checkout(0);
    for (std::size_t i = 0; i < edits; ++i) doc.apply(kExtrude, {{"distance", 0.1 + 0.1 * b}}, topFace(doc.mesh(), n, i));
  }
  const auto leaves = doc.history().leaves();
  const EventId other = leaves[0] == doc.head() ? leaves[1] : leaves[0];
  Result branch{"document.mesh_at.other_branch", doc.mesh().liveHexCount(), "ms", {}};
  branch.samples = timeRuns(ctx.quick ? 3 : 7, nullptr, [&] { (void)doc.meshAt(other); });
  Result copyOnly{"document.mesh_at.copy_only", doc.mesh().liveHexCount(), "ms", {}};
  copyOnly.samples = timeRuns(ctx.quick ? 3 : 7, nullptr, [&] { Mesh c = doc.mesh(); (void)c; });

  const int m = ctx.quick ? 10 : 50;  // 50³ = 125K hexes, subdivided: 1M
  Document sub(makeGrid(m, m, m), "grid", 0);
  sub.apply(kSubdivide, {}, {});
  Result root{"document.mesh_at.before_subdivision", sub.mesh().liveHexCount(), "ms", {}};
  root.samples = timeRuns(ctx.quick ? 3 : 7, nullptr, [&] { (void)sub.meshAt(0); });
  Result revert{"document.mesh_at.by_revert", sub.mesh().liveHexCount(), "ms", {}};
  revert.samples = timeRuns(ctx.quick ? 3 : 5, nullptr, [&] {
    Mesh copy = sub.mesh();
    copy.revert(sub.history().event(1).delta);
  });
  return std::vector<Result>{branch, copyOnly, root, revert};
});

}  // namespace
}  // namespace hexforge::bench
