// Target surface figures on a 1M-triangle closed surface (a torus, 1000 × 500 quads): loading
// it from a binary STL (storage/), building the Embree BVH over it and 100K closest-point
// queries against it (spatial/). `size` is the number of triangles.

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "harness.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/spatial/boundary_surface.hpp"
#include "hexforge/spatial/surface_bvh.hpp"
#include "hexforge/spatial/triangle_bvh.hpp"
#include "hexforge/storage/blobs.hpp"
#include "project/project_operators.hpp"
#include "target_shapes.hpp"
#include "targets/target_operators.hpp"
#include "hexforge/storage/target_surface.hpp"

namespace hexforge::bench {
namespace {

using kernel::Vec3;

constexpr double kRingRadius = 2, kTubeRadius = 0.5;

storage::TargetSurface torus(const Context& ctx) {
  const int nu = ctx.quick ? 100 : 1000, nv = ctx.quick ? 50 : 500;
  storage::TargetSurface s;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      s.points.emplace_back((kRingRadius + kTubeRadius * std::cos(v)) * std::cos(u),
                            (kRingRadius + kTubeRadius * std::cos(v)) * std::sin(u), kTubeRadius * std::sin(v));
    }
  auto id = [&](int i, int j) { return std::uint32_t((j % nv) * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

void writeBinaryStl(const storage::TargetSurface& s, const std::filesystem::path& path) {
  std::string bytes(80, ' ');
  auto put = [&](const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); };
  const auto n = std::uint32_t(s.triangles.size());
  put(&n, 4);
  bytes.reserve(84 + 50 * std::size_t(n));
  for (const auto& t : s.triangles) {
    const float normal[3] = {0, 0, 0};
    put(normal, sizeof normal);
    for (auto v : t)
      for (int c = 0; c < 3; ++c) {
        const auto x = float(s.points[v][c]);
        put(&x, 4);
      }
    bytes.append(2, '\0');
  }
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

Register loadStlBinary("targets.load_stl_binary", [](const Context& ctx) {
  const storage::TargetSurface s = torus(ctx);
  const auto path = scratchPath("torus.stl");
  writeBinaryStl(s, path);
  Result r{"targets.load_stl_binary", s.triangles.size(), "ms", {}};
  // Read, merge corners into points, and the report (holes, non-manifold edges, …).
  r.samples = timeRuns(ctx.quick ? 3 : 7, nullptr, [&] { (void)storage::readTargetSurface(path); });
  std::vector<Result> out{r};
  // OpenMesh's own binary STL reader into its TriMesh, on the same file: why storage/
  // reads binary STL by hand (docs/targets.md).
  Result om{"targets.load_stl_binary.openmesh_trimesh", s.triangles.size(), "ms", {}};
  om.samples = timeRuns(ctx.quick ? 1 : 3, nullptr, [&] {
    OpenMesh::TriMesh_ArrayKernelT<> mesh;
    if (!OpenMesh::IO::read_mesh(mesh, path.string())) throw std::runtime_error("OpenMesh cannot read " + path.string());
  });
  out.push_back(om);
  std::filesystem::remove(path);
  return out;
});

Register triangleBvhBuild("spatial.triangle_bvh.build", [](const Context& ctx) {
  const storage::TargetSurface s = torus(ctx);
  Result r{"spatial.triangle_bvh.build", s.triangles.size(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 3 : 9, nullptr, [&] { spatial::TriangleBvh bvh(s.points, s.triangles); });
  return std::vector<Result>{r};
});

Register closestPoint("spatial.closest_point", [](const Context& ctx) {
  const storage::TargetSurface s = torus(ctx);
  const spatial::TriangleBvh bvh(s.points, s.triangles);
  // Points around the tube, up to half its radius inside or outside: what projecting a
  // hex mesh's boundary onto its target asks.
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), offset(-0.25, 0.25);
  std::vector<Vec3> queries;
  constexpr std::size_t kQueries = 100000;
  for (std::size_t i = 0; i < kQueries; ++i) {
    const double u = angle(rng), v = angle(rng), r = kTubeRadius * (1 + offset(rng));
    queries.emplace_back((kRingRadius + r * std::cos(v)) * std::cos(u), (kRingRadius + r * std::cos(v)) * std::sin(u),
                         r * std::sin(v));
  }
  Result batch{"spatial.closest_point", s.triangles.size(), "ms", {}};
  batch.samples = timeRuns(ctx.quick ? 3 : 9, nullptr, [&] { (void)bvh.closestPoints(queries); });
  Result each{"spatial.closest_point.per_query", s.triangles.size(), "us", {}};
  for (double ms : batch.samples) each.samples.push_back(ms * 1000.0 / double(kQueries));
  return std::vector<Result>{batch, each};
});

}  // namespace
}  // namespace hexforge::bench

namespace hexforge::bench {
namespace {

// One core.project step of a ~100K-hex ring (400 sectors × 16 × 16) around the 1M-triangle
// torus, and its parts measured alone: the BVH over the target (for the forward step),
// the hex surface's BVH with the target vertices' closest points on it (the inverse step).
Register projectionStep("project.step", [](const Context& ctx) {
  const storage::TargetSurface target = torus(ctx);
  const int sectors = ctx.quick ? 100 : 400, across = ctx.quick ? 6 : 16;
  auto document = [&] {
    auto doc = std::make_unique<kernel::Document>(
        hexforge::test::hexRing(kRingRadius - 0.6, kRingRadius + 0.6, -0.6, 0.6, sectors, across), "ring", 0);
    static const operators::TargetAdd add;
    doc->apply(add, {{"file", std::string("torus.stl")}}, {},
               {.plugin = "bench@0", .timeMs = 0, .files = {{"file", storage::triangleSurfaceBlob(target)}}});
    return doc;
  };
  std::unique_ptr<kernel::Document> doc;
  const std::size_t hexes = document()->mesh().liveHexCount();
  static const operators::Project project;
  // One iteration alone (the inverse step, the interior's share, a smoothing pass), and
  // one run as a user starts it (an iteration, then the forward rounds that finish it).
  Result step{"project.step", hexes, "ms", {}};
  step.samples = timeRuns(ctx.quick ? 2 : 5, [&] { doc = document(); }, [&] {
    doc->apply(project, {{"iterations", std::int64_t(1)}, {"finish-forward", false}}, {}, {.plugin = "bench@0"});
  });
  Result run{"project.step.with_finish", hexes, "ms", {}};
  run.samples = timeRuns(ctx.quick ? 2 : 5, [&] { doc = document(); },
                         [&] { doc->apply(project, {{"iterations", std::int64_t(1)}}, {}, {.plugin = "bench@0"}); });
  Result bvh{"project.step.target_bvh_build", hexes, "ms", {}};
  bvh.samples = timeRuns(ctx.quick ? 2 : 5, nullptr, [&] { spatial::TriangleBvh t(target.points, target.triangles); });
  doc = document();
  Result inverse{"project.step.inverse_queries", hexes, "ms", {}};
  inverse.samples = timeRuns(ctx.quick ? 2 : 5, nullptr, [&] {
    spatial::BoundarySurface surface(doc->mesh());
    spatial::SurfaceBvh hexBvh(surface);
    hexBvh.reset();
    (void)hexBvh.closestPoints(target.points);
  });
  return std::vector<Result>{step, run, bvh, inverse};
});

}  // namespace
}  // namespace hexforge::bench
