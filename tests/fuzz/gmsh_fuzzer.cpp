// libFuzzer target for the Gmsh reader (text and binary, MSH 2.2 and 4.1). A FileError is
// the only acceptable way to reject an input; any other exception, crash or sanitizer
// report is a bug. Whatever parses must survive a write/read cycle in both encodings with
// the same points (bit for bit), hexes, group kinds and hex and node members. (Face members
// are not compared: a file may hold two hexes on the same vertices, and a face written
// for one reads back as the other's.)

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "hexforge/storage/gmsh.hpp"

namespace {

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "write/read cycle changed the mesh: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexforge::storage;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  GroupedSoup mesh;
  try {
    mesh = parseGmsh(bytes, "fuzz.msh");
  } catch (const FileError&) {
    return 0;
  }
  for (GmshEncoding encoding : {GmshEncoding::Ascii, GmshEncoding::Binary}) {
    GroupedSoup back;
    try {
      back = parseGmsh(formatGmsh(mesh, encoding), "formatted.msh");
    } catch (const FileError& e) {
      std::fprintf(stderr, "formatGmsh output does not parse: %s\n", e.what());
      std::abort();
    }
    require(back.soup.points.size() == mesh.soup.points.size(), "point count");
    for (std::size_t i = 0; i < mesh.soup.points.size(); ++i)
      for (int k = 0; k < 3; ++k)
        require(std::bit_cast<std::uint64_t>(back.soup.points[i][k]) ==
                    std::bit_cast<std::uint64_t>(mesh.soup.points[i][k]),
                "coordinate bits");
    require(back.soup.hexes == mesh.soup.hexes, "hexes");
    require(back.groups.size() == mesh.groups.size(), "group count");
    for (std::size_t g = 0; g < mesh.groups.size(); ++g) {
      require(back.groups[g].kind == mesh.groups[g].kind, "group kind");
      if (mesh.groups[g].kind != FileGroupKind::Faces)
        require(back.groups[g].members == mesh.groups[g].members, "group members");
    }
  }
  return 0;
}
