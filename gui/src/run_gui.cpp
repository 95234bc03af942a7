#include "hexforge/gui/run_gui.hpp"

#include <cstdio>
#include <cstdlib>

#include <QApplication>
#include <QSurfaceFormat>

#include "hexforge/gui/main_window.hpp"
#include "hexforge/gui/session.hpp"
#include "display_support.hpp"

namespace hexforge::gui {

bool displayAvailable() {
  for (const char* var : {"DISPLAY", "WAYLAND_DISPLAY"})
    if (const char* v = std::getenv(var); v && *v) return true;
  return false;
}

int runGui(int argc, char** argv, const std::string& file) {
  ensureRuntimeDir();
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  // No multisampling by default: under Mesa's software renderer it costs 2-5× per frame
  // (docs/gui.md); HEXFORGE_RENDER_SAMPLES=4 turns it on.
  const char* samples = std::getenv("HEXFORGE_RENDER_SAMPLES");
  format.setSamples(samples && *samples ? std::atoi(samples) : 0);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);
  QApplication::setApplicationName("hexforge");
  Session session;
  MainWindow window(session);
  window.show();
  // A file named on the command line opens; otherwise the recent sessions are offered
  // over the fresh unit cube (which is deleted on close if nothing was done with it).
  if (!file.empty()) window.openFile(QString::fromStdString(file));
  else window.showRecentSessions(true);
  const int code = app.exec();
  // The session ends like a command: a due checkpoint, the WAL folded into the file. A
  // failure says what to keep (the events are safe in the WAL).
  if (const std::string error = session.finish(); !error.empty()) {
    std::fprintf(stderr, "hexforge: %s\n", error.c_str());
    return code ? code : 1;
  }
  return code;
}

}  // namespace hexforge::gui
