#pragma once
// The GUI entry point used by `hexforge` with no arguments (and `hexforge gui FILE`).

#include <string>

namespace hexforge::gui {

// True when a window can be shown (an X11 or Wayland display is set).
bool displayAvailable();
// Runs the application until the window closes; `file` (.hexf or mesh) may be empty.
int runGui(int argc, char** argv, const std::string& file);

}  // namespace hexforge::gui
