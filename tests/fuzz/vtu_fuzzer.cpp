// libFuzzer target for the vtu reader. A FileError is the only acceptable way to reject an
// input (the writer may refuse what it cannot express, e.g. two groups named alike, also
// with a FileError); any other exception, crash or sanitizer report is a bug. Whatever
// parses must read back from Hexforge's own output with the same points (bit for bit),
// hexes and groups.

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "hexforge/storage/vtk.hpp"

namespace {

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "vtu fuzzer: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexforge::storage;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  GroupedSoup mesh;
  try {
    mesh = parseVtu(text, "fuzz.vtu");
  } catch (const FileError&) {
    return 0;
  }
  std::string written;
  try {
    written = formatVtu(vtkHexMesh(mesh));
  } catch (const FileError&) {
    return 0;
  }
  GroupedSoup back;
  try {
    back = parseVtu(written, "formatted.vtu");
  } catch (const FileError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    bug("Hexforge's output does not parse");
  }
  if (back.soup.points.size() != mesh.soup.points.size()) bug("point count changed");
  for (std::size_t i = 0; i < mesh.soup.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (std::bit_cast<std::uint64_t>(back.soup.points[i][k]) != std::bit_cast<std::uint64_t>(mesh.soup.points[i][k]))
        bug("a coordinate changed");
  if (back.soup.hexes != mesh.soup.hexes) bug("hexes changed");
  if (back.groups.size() != mesh.groups.size()) bug("group count changed");
  for (std::size_t g = 0; g < mesh.groups.size(); ++g)
    if (back.groups[g].name != mesh.groups[g].name || back.groups[g].kind != mesh.groups[g].kind ||
        back.groups[g].members != mesh.groups[g].members)
      bug("a group changed");
  return 0;
}
