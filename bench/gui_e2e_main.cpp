// hexforge-gui-bench [--filter REGEX] [--quick]: the end-to-end GUI benchmarks, in a real
// window; needs a display (xvfb-run -a -s "-screen 0 1600x1200x24" …). JSON lines as
// hexforge-bench prints them.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <regex>
#include <string>

#include <QApplication>
#include <QSurfaceFormat>

#include "harness.hpp"

int main(int argc, char** argv) {
  hexforge::bench::Context ctx;
  std::string filter = ".*";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) ctx.quick = true;
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc) filter = argv[++i];
    else if (!std::strcmp(argv[i], "--list")) {
      for (const auto& c : hexforge::bench::registry()) std::printf("%s\n", c.name.c_str());
      return 0;
    } else {
      std::fprintf(stderr, "usage: hexforge-gui-bench [--filter REGEX] [--quick] [--list]   (needs a display)\n");
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  if (!std::getenv("DISPLAY")) {
    std::fprintf(stderr, "hexforge-gui-bench: no DISPLAY: run it under xvfb-run -a -s \"-screen 0 1600x1200x24\"\n");
    return 2;
  }
  // The window's own format (run_gui.cpp): OpenGL 3.3 core, no multisampling.
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);
  std::regex re;
  try {
    re = std::regex(filter);
  } catch (const std::regex_error& e) {
    std::fprintf(stderr, "hexforge-gui-bench: error: bad --filter regex '%s': %s\n", filter.c_str(), e.what());
    return 2;
  }
  int failures = 0;
  for (const auto& c : hexforge::bench::registry()) {
    if (!std::regex_search(c.name, re)) continue;
    try {
      for (const auto& r : c.run(ctx)) {
        std::printf("%s\n", hexforge::bench::toJsonLine(r).c_str());
        std::fflush(stdout);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hexforge-gui-bench: %s: %s\n", c.name.c_str(), e.what());
      ++failures;
    }
  }
  return failures ? 1 : 0;
}
