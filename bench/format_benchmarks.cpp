// Mesh formats both ways on the 1M-hex grid with 3 groups (a block, a side set, a node
// set): export (format + atomic write) and import (parse + adjacency build, groups
// mapped to kernel ids), for every format of the table that does both. Targets: binary
// .msh and Exodus ≤ 0.5 s each way, ASCII formats ≤ 1.5 s.

#include <filesystem>

#include "harness.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/mesh_files.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::storage;

// The grid's lower half as a block, its top faces as a side set, its x = 0 corner column
// as a node set.
GroupedSoup groupedGrid(int n) {
  GroupedSoup file;
  file.soup = kernel::makeGrid(n, n, n, 1.0 / n);
  FileGroup block{.name = "lower", .kind = FileGroupKind::Hexes}, top{.name = "top", .kind = FileGroupKind::Faces},
      nodes{.name = "edge", .kind = FileGroupKind::Vertices};
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const std::uint32_t h = std::uint32_t(x + n * (y + n * z));
        if (z < n / 2) block.members.push_back(h);
        if (z == n - 1) top.members.push_back(h * 6 + 1);
      }
  for (int z = 0; z <= n; ++z) nodes.members.push_back(std::uint32_t(kernel::gridVertexId(n, n, 0, 0, z)));
  file.groups = {block, top, nodes};
  return file;
}

Register formats("formats", [](const Context& ctx) {
  const int n = ctx.quick ? 10 : 100;
  const GroupedSoup file = groupedGrid(n);
  const std::size_t hexes = std::size_t(n) * n * n;
  std::vector<Result> out;
  for (const std::string& format : meshFormatNames()) {
    const auto path = scratchPath("formats-" + format);
    Result write{"formats.export." + format, hexes, "ms", {}};
    try {
      write.samples = timeRuns(ctx.quick ? 1 : 3, [&] { std::filesystem::remove(path); },
                               [&] { saveMesh(path, file, {.overwrite = true, .format = format}); });
    } catch (const FileError&) {
      continue;  // not writable
    }
    out.push_back(write);
    Result read{"formats.import." + format, hexes, "ms", {}};
    try {
      read.samples = timeRuns(ctx.quick ? 1 : 3, nullptr, [&] { (void)loadMesh(path, kernel::BuildPolicy::Strict, format); });
      out.push_back(read);
    } catch (const FileError&) {
      // write-only format
    }
    std::filesystem::remove(path);
  }
  return out;
});

}  // namespace
}  // namespace hexforge::bench
