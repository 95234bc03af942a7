// hexforge: the command line. Subcommands grow issue by issue (DESIGN.md, "Command line").
// Every error ends as one line on stderr naming the problem, and a non-zero exit.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands/commands.hpp"
#include "hexforge/kernel/text.hpp"
#include "hexforge/storage/mesh_files.hpp"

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
  statsCmd->add_option("FILE", stats.file, "Mesh file (any readable format: .mesh, .msh, .inp, .exo, .vtu, …); its groups are listed too")->required();
  statsCmd->add_flag("--json", stats.json, "One JSON object instead of a table");

  ConvertArgs convert;
  auto* convertCmd = app.add_subcommand(
      "convert", "Convert a hex mesh between formats, chosen by extension (or --format / --from-format), with its "
                 "groups (element blocks, side sets, node sets). Never overwrites the input; an existing output "
                 "needs --force. Formats:\n" + hexforge::storage::describeMeshFormats());
  convertCmd->add_option("IN", convert.input, "Input mesh")->required();
  convertCmd->add_option("OUT", convert.output, "Output mesh")->required();
  convertCmd->add_flag("--force", convert.force, "Replace OUT if it exists");
  convertCmd->add_option("--format", convert.format, "Write this format whatever OUT's extension (e.g. msh-binary)");
  convertCmd->add_option("--from-format", convert.fromFormat, "Read IN as this format whatever its extension");

  NewArgs newArgs;
  auto* newCmd = app.add_subcommand("new", "Create a project file (.hexf) whose root is the unit cube, or an imported mesh.");
  newCmd->add_option("FILE", newArgs.project, "New project file (.hexf); an existing file is never replaced")->required();
  newCmd->add_option("--from", newArgs.from, "Mesh file (any readable format) to import as the root instead of the unit cube, with its groups");

  LogArgs logArgs;
  auto* logCmd = app.add_subcommand("log", "Print the event tree of a project, head marked with *.");
  logCmd->add_option("FILE", logArgs.project, "Project file")->required();
  logCmd->add_flag("--json", logArgs.json, "One JSON object: head and every event (id, parent, children, label, ...)");
  logCmd->add_option("--journal", logArgs.journal, "Write the journal of the root→head path to this file (- for "
                                                   "stdout); hexforge run replays it (docs/journal.md)");
  logCmd->add_flag("--all-branches", logArgs.allBranches, "With --journal: every event of the tree, in id order, "
                                                          "so the replay has the same event ids and branches");
  logCmd->add_flag("--force", logArgs.force, "With --journal: replace the file if it exists");

  ListArgs listArgs;
  auto* listCmd = app.add_subcommand("list", "List the live elements at head, as ids scripts can select with "
                                             "(faces as HEX:LOCALFACE).");
  listCmd->add_option("FILE", listArgs.project, "Project file")->required();
  listCmd->add_option("WHAT", listArgs.what,
                      "hexes, faces, vertices, groups (name, kind, live members), targets (name, triangles, sharp "
                      "curves) or features (the targets' sharp curves, as feature-pair curve=N names them, and the "
                      "pairings)")
      ->required()
      ->check(CLI::IsMember({"hexes", "faces", "vertices", "groups", "targets", "features"}));
  listCmd->add_option("--group", listArgs.group, "Only the members of this group (an element block, side set or node set)");
  listCmd->add_flag("--boundary", listArgs.boundary,
                    "Only what is on the surface: boundary faces that extrude accepts (not the two sides of a "
                    "non-conforming interface), the hexes and vertices of those faces");
  listCmd->add_flag("--interface", listArgs.interface,
                    "Only the unpaired faces of non-conforming interfaces (inside the solid; make-conforming "
                    "removes them), their hexes or vertices")
      ->excludes("--boundary");
  listCmd->add_flag("--json", listArgs.json, "A JSON array");

  ApplyArgs applyArgs;
  auto* applyCmd = app.add_subcommand("apply", "Run one operator on the head state of a project: one new event. "
                                               "Arguments are name=value: parameters by name, the selection as "
                                               "hexes=1,2 faces=12:3,13:3 edges=4-5 vertices=8,9.");
  applyCmd->add_option("FILE", applyArgs.project, "Project file")->required();
  applyCmd->add_option("OPERATOR", applyArgs.op, "Operator id (the core. prefix is optional); see hexforge ops")->required();
  applyCmd->add_option("ARGS", applyArgs.arguments, "name=value parameters and selection");
  applyCmd->add_flag("--yes", applyArgs.yes,
                     "Run even when the operator's estimate is above the growth limit (more than 10 million new hexes, "
                     "or more memory than half of what is free)");

  MoveArgs undoArgs, redoArgs, checkoutArgs;
  auto* undoCmd = app.add_subcommand("undo", "Move head to its parent event (nothing is discarded).");
  undoCmd->add_option("FILE", undoArgs.project, "Project file")->required();
  auto* redoCmd = app.add_subcommand("redo", "Move head to a child event: EVENT, or the one last visited.");
  redoCmd->add_option("FILE", redoArgs.project, "Project file")->required();
  redoCmd->add_option("EVENT", redoArgs.event, "Child event id");
  auto* checkoutCmd = app.add_subcommand("checkout", "Move head to any event of the tree, by id or bookmark name "
                                                     "(reverts to the common ancestor and re-applies down to it).");
  checkoutCmd->add_option("FILE", checkoutArgs.project, "Project file")->required();
  checkoutCmd->add_option("EVENT", checkoutArgs.target, "Event id or bookmark name (see hexforge log)")->required();

  ExportArgs exportArgs;
  auto* exportCmd = app.add_subcommand("export", "Write the head state of a project, with its groups, in the format "
                                                  "OUT's extension (or --format) names. Formats:\n" +
                                                      hexforge::storage::describeMeshFormats());
  exportCmd->add_option("FILE", exportArgs.project, "Project file")->required();
  exportCmd->add_option("OUT", exportArgs.output, "Output mesh")->required();
  exportCmd->add_flag("--force", exportArgs.force, "Replace OUT if it exists");
  exportCmd->add_option("--format", exportArgs.format, "Write this format whatever OUT's extension (e.g. msh-binary)");

  VerifyArgs verifyArgs;
  auto* verifyCmd = app.add_subcommand("verify", "Check a project: SQLite integrity, every stored blob, and that "
                                                 "replaying the history from the root equals every checkpoint and "
                                                 "the head state. Exit 1 on any problem. Does not modify the file.");
  verifyCmd->add_option("FILE", verifyArgs.project, "Project file")->required();
  verifyCmd->add_flag("--json", verifyArgs.json, "One JSON object");

  RunArgs runArgs;
  auto* runCmd = app.add_subcommand("run", "Run a journal (.hexj, docs/journal.md) headless, from the unit cube "
                                           "unless it starts with import. A failing line is one error naming "
                                           "FILE:LINE:COLUMN; nothing is written then.");
  runCmd->add_option("JOURNAL", runArgs.journal, "Journal file (- for stdin)")->required();
  runCmd->add_option("-o,--output", runArgs.project, "Write the resulting project (.hexf), every branch included");
  runCmd->add_option("--export", runArgs.exportPath, "Write the final state, with its groups, in the format its extension names");
  runCmd->add_flag("--force", runArgs.force, "Replace existing output files (never an input)");
  runCmd->add_flag("--stats", runArgs.stats, "Print the statistics of the final state (as hexforge stats)");
  runCmd->add_flag("--json", runArgs.json, "One JSON object (with --stats: the statistics under \"statistics\")");

  bool pluginsJson = false, opsJson = false;
  auto* pluginsCmd = app.add_subcommand("plugins", "List loaded plugins with their operators and parameters, the "
                                                   "search path, and skipped modules with the reason.");
  pluginsCmd->add_flag("--json", pluginsJson, "One JSON object");
  auto* opsCmd = app.add_subcommand("ops", "List every available operator.");
  opsCmd->add_flag("--json", opsJson, "A JSON array of declarations");
  std::string helpOp;
  auto* helpCmd = app.add_subcommand("help", "Show an operator's help, generated from its declaration.");
  helpCmd->add_option("OPERATOR", helpOp, "Operator id")->required();

#ifdef HEXFORGE_WITH_GUI
  RenderArgs renderArgs;
  auto* renderCmd = app.add_subcommand("render", "Draw a mesh file or a project's head state (.hexf) to a PNG, "
                                                 "with no display needed.");
  renderCmd->add_option("FILE", renderArgs.input, "Mesh or project file")->required();
  renderCmd->add_option("-o,--output", renderArgs.output, "Output image (.png)")->required();
  renderCmd->add_option("--view", renderArgs.view, "iso, front, back, left, right, top or bottom")->capture_default_str();
  renderCmd->add_option("--size", renderArgs.size, "Image size WIDTHxHEIGHT")->capture_default_str();
  renderCmd->add_option("--color", renderArgs.color, "sj: colour by scaled Jacobian")->check(CLI::IsMember({"sj"}));
  renderCmd->add_option("--bench-frames", renderArgs.benchmarkFrames, "Also time N frames (JSON line on stdout)");
  std::string guiFile;
  auto* guiCmd = app.add_subcommand("gui", "Open the window (what hexforge without arguments does on a display).");
  guiCmd->add_option("FILE", guiFile, "Project (.hexf) to open or mesh file to import");
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // --help and --version are "errors" that succeed
  }
  try {
    if (*statsCmd) return runStats(stats);
    if (*convertCmd) return runConvert(convert);
    if (*newCmd) return runNew(newArgs);
    if (*logCmd) return runLog(logArgs);
    if (*listCmd) return runList(listArgs);
    if (*applyCmd) return runApply(applyArgs);
    if (*undoCmd) return runUndo(undoArgs);
    if (*redoCmd) return runRedo(redoArgs);
    if (*checkoutCmd) return runCheckout(checkoutArgs);
    if (*exportCmd) return runExport(exportArgs);
    if (*verifyCmd) return runVerify(verifyArgs);
    if (*runCmd) return runJournalFile(runArgs);
    if (*pluginsCmd) return runPlugins(pluginsJson);
    if (*opsCmd) return runOps(opsJson);
    if (*helpCmd) return runHelpOperator(helpOp);
#ifdef HEXFORGE_WITH_GUI
    if (*renderCmd) return runRender(renderArgs);
    if (*guiCmd) return runGui(argc, argv, guiFile);
    if (guiDisplayAvailable()) return runGui(argc, argv, "");
#endif
    std::cout << app.help();
    return 0;
  } catch (const std::bad_alloc&) {
    std::cerr << "hexforge: error: out of memory: the operation needs more memory than this machine has free "
                 "(a smaller selection, or fewer refinements at once, needs less); nothing was changed\n";
    return 1;
  } catch (const std::exception& e) {
    // Messages may quote file names and labels: no control character reaches the terminal.
    std::cerr << "hexforge: error: " << hexforge::kernel::printable(e.what()) << "\n";
    return 1;
  } catch (...) {
    std::cerr << "hexforge: error: failed with something that is not an exception (a plugin?); nothing was changed\n";
    return 1;
  }
}
