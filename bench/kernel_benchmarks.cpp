// Kernel figures of the foundation issue: a 1M-hex grid with adjacency, its memory, and
// its statistics.

#include <optional>

#include "harness.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/statistics.hpp"

namespace hexforge::bench {
namespace {

int edgeFor(const Context& ctx) { return ctx.quick ? 10 : 100; }  // 1K or 1M hexes

// Registered first so its RSS delta is not polluted by earlier cases' freed pages.
Register memory("mesh.bytes_per_hex", [](const Context& ctx) {
  const int n = edgeFor(ctx);
  const double before = currentRssMb();
  kernel::Mesh mesh = kernel::Mesh::fromSoup(kernel::makeGrid(n, n, n));
  const double after = currentRssMb();
  const double hexes = double(mesh.liveHexCount());
  Result rss{"mesh.bytes_per_hex", mesh.liveHexCount(), "bytes/hex", {(after - before) * 1024 * 1024 / hexes}};
  Result arrays{"mesh.array_bytes_per_hex", mesh.liveHexCount(), "bytes/hex", {double(mesh.memoryBytes()) / hexes}};
  return std::vector<Result>{rss, arrays};
});

Register gridBuild("mesh.grid_with_adjacency", [](const Context& ctx) {
  const int n = edgeFor(ctx);
  Result r{"mesh.grid_with_adjacency", std::size_t(n) * n * n, "ms", {}};
  r.samples = timeRuns(ctx.quick ? 3 : 5, nullptr, [&] {
    kernel::Mesh mesh = kernel::Mesh::fromSoup(kernel::makeGrid(n, n, n));
  });
  return std::vector<Result>{r};
});

Register stats("stats.compute", [](const Context& ctx) {
  const int n = edgeFor(ctx);
  const kernel::Mesh mesh = kernel::Mesh::fromSoup(kernel::makeGrid(n, n, n));
  Result r{"stats.compute", mesh.liveHexCount(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 3 : 5, nullptr, [&] { (void)kernel::computeStatistics(mesh); });
  return std::vector<Result>{r};
});

}  // namespace
}  // namespace hexforge::bench
