// hexforge: the command line. Subcommands grow issue by issue (DESIGN.md, "Command line").
// Every error ends as one line on stderr naming the problem, and a non-zero exit.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands/commands.hpp"

namespace {

constexpr const char* kDescription =
    "Hexforge: all-hexahedral box modeling (HexBox method) on an event-sourced kernel.";

}  // namespace

int main(int argc, char** argv) {
  using namespace hexforge::cli;
  CLI::App app{kDescription, "hexforge"};
  app.set_version_flag("--version", std::string("hexforge ") + HEXFORGE_VERSION);
  app.require_subcommand(0, 1);
  // One line, like every other error; usage errors exit with 2.
  app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
    return "hexforge: error: " + std::string(e.what()) + " (see " + failed->get_name() + " --help)\n";
  });

  StatsArgs stats;
  auto* statsCmd = app.add_subcommand(
      "stats", "Print the statistics of a hex mesh: the columns of the HexBox paper's Table 1 "
               "(#V, #H, genus, blocks, singularities, edge valences, scaled Jacobian) and validity "
               "diagnostics (hanging vertices, inverted hexes, non-manifold faces).");
  statsCmd->add_option("FILE", stats.file, "Mesh file (.mesh)")->required();
  statsCmd->add_flag("--json", stats.json, "One JSON object instead of a table");

  ConvertArgs convert;
  auto* convertCmd = app.add_subcommand(
      "convert", "Convert a hex mesh between formats, chosen by extension: reads .mesh; writes .mesh, "
                 ".vtk (legacy) and .vtu (XML), the VTK ones with the scaled Jacobian as cell data. "
                 "Never overwrites the input; an existing output needs --force.");
  convertCmd->add_option("IN", convert.input, "Input mesh")->required();
  convertCmd->add_option("OUT", convert.output, "Output mesh")->required();
  convertCmd->add_flag("--force", convert.force, "Replace OUT if it exists");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // --help and --version are "errors" that succeed
  }
  try {
    if (*statsCmd) return runStats(stats);
    if (*convertCmd) return runConvert(convert);
    std::cout << app.help();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hexforge: error: " << e.what() << "\n";
    return 1;
  }
}
