#pragma once
// The body of the round-trip fuzzers (VTK legacy, VTU, OpenVolumeMesh). A FileError is the
// only acceptable way to reject an input (the writer may refuse what it cannot express,
// e.g. two groups named alike, also with a FileError); any other exception, crash or
// sanitizer report is a bug. Whatever parses must read back from Hexforge's own output with
// the same points (bit for bit), hexes and groups.

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::fuzz {

template <class Parse, class Format>
int roundTrip(const char* format, const std::uint8_t* data, std::size_t size, Parse parse, Format write) {
  using namespace hexforge::storage;
  const auto bug = [format](const char* what) {
    std::fprintf(stderr, "%s fuzzer: %s\n", format, what);
    std::abort();
  };
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  GroupedSoup mesh;
  try {
    mesh = parse(text, std::string("fuzz.") + format);
  } catch (const FileError&) {
    return 0;
  }
  std::string written;
  try {
    written = write(mesh);
  } catch (const FileError&) {
    return 0;
  }
  GroupedSoup back;
  try {
    back = parse(written, std::string("formatted.") + format);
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

}  // namespace hexforge::fuzz
