// GUI figures without Qt or a display (the view model is Qt-free): what one local edit
// costs the viewport on the CPU (surface slots + vertex data of the changed slots, and
// the Embree rebuild), and the hover-picking query, on a 100³ = 1M-hex grid.
// The frame time under Mesa needs a GL context: `hexforge render --bench-frames N`.

#include <random>

#include "harness.hpp"
#include "hexforge/gui/camera.hpp"
#include "hexforge/gui/scene.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "geometry/geometry_operators.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::kernel;

const operators::Refine3 kRefine3;

int edge(const Context& ctx) { return ctx.quick ? 12 : 100; }

// A hex on the top layer in the middle: its refinement changes boundary faces.
HexId topMiddleHex(int n) { return HexId(n / 2 + n * (n / 2 + n * (n - 1))); }

Register sceneBuild("gui.scene_build", [](const Context& ctx) {
  const int n = edge(ctx);
  Document doc(makeGrid(n, n, n), "grid", 0);
  Result r{"gui.scene_build", doc.mesh().liveHexCount(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 2 : 5, nullptr, [&] {
    gui::Scene scene(doc.mesh());
    scene.bvh().commit();
  });
  return std::vector<Result>{r};
});

Register bufferUpdate("gui.buffer_update", [](const Context& ctx) {
  const int n = edge(ctx);
  Document doc(makeGrid(n, n, n), "grid", 0);
  gui::Scene scene(doc.mesh());
  const Selection selection{{topMiddleHex(n)}, {}, {}, {}};
  auto headDelta = [&] { return std::vector<const Delta*>{&doc.history().event(doc.head()).delta}; };
  auto drain = [&] {
    bool resized = false;
    return scene.geometry().takeDirtyRuns(&resized).size();
  };
  // Warm-up: the first edit grows the arrays.
  doc.apply(kRefine3, {}, selection);
  scene.update(headDelta());
  drain();
  const int runs = ctx.quick ? 3 : 21;
  Result update{"gui.buffer_update", doc.mesh().liveHexCount(), "ms", {}};
  Result bvh{"gui.bvh_update", doc.mesh().liveHexCount(), "ms", {}};
  for (int i = 0; i < runs; ++i) {
    const auto undone = headDelta();
    doc.undo();
    scene.update(undone);
    drain();
    scene.bvh().commit();
    doc.apply(kRefine3, {}, selection);  // the edit itself is the operator benchmarks' figure
    const auto d = headDelta();
    update.samples.push_back(timeRuns(1, nullptr, [&] {
                               scene.update(d);
                               drain();  // the runs of slots the renderer would upload
                             }).front());
    bvh.samples.push_back(timeRuns(1, nullptr, [&] { scene.bvh().commit(); }).front());
  }
  return std::vector<Result>{update, bvh};
});

Register pick("gui.pick", [](const Context& ctx) {
  const int n = edge(ctx);
  Document doc(makeGrid(n, n, n), "grid", 0);
  gui::Scene scene(doc.mesh());
  gui::Camera camera;
  camera.setViewport(1280, 800);
  camera.setStandardView("iso");
  gui::Vec3 lo, hi;
  scene.bounds(lo, hi);
  camera.fit(lo, hi);
  scene.bvh().commit();
  // Pixels of a hovering mouse: random, fixed seed, mostly over the mesh.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(200, 1080), y(100, 700);
  Result r{"gui.pick", doc.mesh().liveHexCount(), "ms", {}};
  std::size_t hits = 0;
  r.samples = timeRuns(ctx.quick ? 50 : 2001, nullptr, [&] {
    const gui::Ray ray = camera.ray(x(rng), y(rng));
    hits += scene.bvh().intersect(ray.origin, ray.direction).has_value();
  });
  // Mostly hits (a miss is cheaper); a broken setup must not report a figure.
  if (hits * 2 < r.samples.size()) r.samples.clear();
  return std::vector<Result>{r};
});


// What a drag of G costs per mouse move with 100K vertices selected (a 47³ corner block of
// the grid, reaching its surface on three sides): the document reverts the last preview
// and runs the transform again, then the Scene follows the change (surface slots, vertex
// data of the changed slots ready for upload). The BVH recommit is separate: picking
// waits for the drag to end.
class ChangeCollector : public DocumentObserver {
 public:
  void didChange(const Change& change) override { changes.push_back(change); }
  std::vector<Change> changes;
};

Register previewTranslate("gui.preview_translate", [](const Context& ctx) {
  const int n = edge(ctx), block = ctx.quick ? 6 : 47;
  Document doc(makeGrid(n, n, n), "grid", 0);
  gui::Scene scene(doc.mesh());
  ChangeCollector collector;
  doc.subscribe(&collector);
  const Selection selection{.vertices = cornerBlockVertices(n, block)};
  const operators::Transform transform;
  auto drain = [&] {
    bool resized = false;
    return scene.geometry().takeDirtyRuns(&resized).size();
  };
  int step = 0;
  Result r{"gui.preview_translate", doc.mesh().liveHexCount(), "ms", {}};
  Result document{"gui.preview_translate.document", doc.mesh().liveHexCount(), "ms", {}};
  Result sceneUpdate{"gui.preview_translate.scene", doc.mesh().liveHexCount(), "ms", {}};
  Result bvh{"gui.preview_translate.bvh", doc.mesh().liveHexCount(), "ms", {}};
  auto move = [&] {
    ++step;
    const Parameters p{{"mode", std::string("translate")}, {"by", Vec3(0.002 * (step % 50 + 1), 0.001, 0)}};
    collector.changes.clear();
    document.samples.push_back(timeRuns(1, nullptr, [&] { doc.preview(transform, p, selection); }).front());
    sceneUpdate.samples.push_back(timeRuns(1, nullptr, [&] {
                                    for (const Change& c : collector.changes) scene.update(c);
                                    drain();
                                  }).front());
    r.samples.push_back(document.samples.back() + sceneUpdate.samples.back());
  };
  move();  // warm-up: the first preview sizes the arrays
  scene.bvh().commit();
  r.samples.clear(), document.samples.clear(), sceneUpdate.samples.clear();
  for (int i = 0; i < (ctx.quick ? 3 : 31); ++i) {
    move();
    bvh.samples.push_back(timeRuns(1, nullptr, [&] { scene.bvh().commit(); }).front());
  }
  Result vertices{"gui.preview_translate.vertices", doc.mesh().liveHexCount(), "vertices",
                  {double(selection.vertices.size())}};
  doc.cancelPreview();
  doc.unsubscribe(&collector);
  return std::vector<Result>{r, document, sceneUpdate, bvh, vertices};
});

}  // namespace
}  // namespace hexforge::bench
