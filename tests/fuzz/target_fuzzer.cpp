// libFuzzer target for the target surface reader (OBJ, OFF, STL, PLY; OpenMesh behind the
// strict checks). The first byte picks the format, the rest is the file. A FileError is the
// only acceptable way to reject an input; any other exception, crash, hang or sanitizer
// report is a bug. What is accepted must be usable (indices in range, finite points, at
// least one triangle) and read the same a second time, bit for bit.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "hexforge/storage/target_surface.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexforge::storage;
  if (size == 0) return 0;
  static constexpr TargetFormat kFormats[] = {TargetFormat::Obj, TargetFormat::Off, TargetFormat::Stl, TargetFormat::Ply};
  const TargetFormat format = kFormats[data[0] % 4];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  TargetRead read;
  try {
    read = parseTargetSurface(bytes, format, "fuzz");
  } catch (const FileError&) {
    return 0;
  }
  const TargetSurface& s = read.surface;
  if (s.triangles.empty()) {
    std::fprintf(stderr, "accepted a surface without triangles\n");
    std::abort();
  }
  for (const auto& t : s.triangles)
    for (auto v : t)
      if (v >= s.points.size()) {
        std::fprintf(stderr, "triangle corner %u out of %zu points\n", v, s.points.size());
        std::abort();
      }
  for (const auto& p : s.points)
    if (!p.allFinite()) {
      std::fprintf(stderr, "accepted a non-finite point\n");
      std::abort();
    }
  if (!(parseTargetSurface(bytes, format, "again").surface == s)) {
    std::fprintf(stderr, "the same bytes read twice differ\n");
    std::abort();
  }
  return 0;
}
