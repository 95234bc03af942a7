// File figures: loading a 1M-hex MEDIT file (parse + adjacency build).

#include <filesystem>
#include <unistd.h>

#include "harness.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/medit.hpp"
#include "hexforge/storage/mesh_files.hpp"

namespace hexforge::bench {
namespace {

Register meditLoad("medit.load", [](const Context& ctx) {
  const int n = ctx.quick ? 10 : 100;
  const auto path = std::filesystem::temp_directory_path() / ("hexforge-bench-" + std::to_string(::getpid()) + ".mesh");
  {
    kernel::Mesh grid = kernel::Mesh::fromSoup(kernel::makeGrid(n, n, n, 0.1));
    storage::saveMesh(path, grid, {.overwrite = true});
  }
  Result r{"medit.load", std::size_t(n) * n * n, "ms", {}};
  r.samples = timeRuns(ctx.quick ? 3 : 5, nullptr, [&] { (void)storage::loadMesh(path); });
  std::filesystem::remove(path);
  return std::vector<Result>{r};
});

}  // namespace
}  // namespace hexforge::bench
