// The GUI commands: thin wrappers so that only this file of cli/ sees gui/.

#include "commands/commands.hpp"
#include "hexforge/gui/offscreen_render.hpp"
#include "hexforge/gui/run_gui.hpp"

namespace hexforge::cli {

int runRender(const RenderArgs& args) {
  gui::RenderRequest request;
  request.input = args.input;
  request.output = args.output;
  request.view = args.view;
  gui::parseSize(args.size, request.width, request.height);
  request.colorBySj = args.color == "sj";
  request.benchmarkFrames = args.benchmarkFrames;
  return gui::renderFile(request);
}

bool guiDisplayAvailable() { return gui::displayAvailable(); }

int runGui(int argc, char** argv, const std::string& file) { return gui::runGui(argc, argv, file); }

}  // namespace hexforge::cli
