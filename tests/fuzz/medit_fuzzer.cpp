// libFuzzer target for the MEDIT reader. A FileError is the only acceptable way to reject an
// input; any other exception, crash or sanitizer report is a bug. Whatever parses must also
// survive a write/read cycle unchanged.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "hexforge/storage/medit.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexforge::storage;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  MeditMesh mesh;
  try {
    mesh = parseMedit(text, "fuzz.mesh");
  } catch (const FileError&) {
    return 0;
  }
  const std::string written = formatMedit(mesh);
  MeditMesh back;
  try {
    back = parseMedit(written, "formatted.mesh");
  } catch (const FileError& e) {
    std::fprintf(stderr, "formatMedit output does not parse: %s\n", e.what());
    std::abort();
  }
  if (!identicalRecords(mesh, back)) {
    std::fprintf(stderr, "parseMedit(formatMedit(m)) != m\n");
    std::abort();
  }
  return 0;
}
