#pragma once
// The subcommands, each a plain function so main.cpp is the only CLI11 user.
// They throw on error (the message becomes the one-line error) and return an exit code.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hexforge::cli {

struct StatsArgs {
  std::filesystem::path file;
  bool json = false;
};
int runStats(const StatsArgs& args);

struct ConvertArgs {
  std::filesystem::path input;
  std::filesystem::path output;
  bool force = false;
  std::string format;      // of the output; empty: by extension
  std::string fromFormat;  // of the input; empty: by extension
};
int runConvert(const ConvertArgs& args);

// ---- projects (.hexf) ----
struct NewArgs {
  std::filesystem::path project;
  std::filesystem::path from;  // empty: the unit cube
};
int runNew(const NewArgs& args);

struct LogArgs {
  std::filesystem::path project;
  bool json = false;
  std::filesystem::path journal;  // --journal FILE ("-": stdout); empty: the tree
  bool allBranches = false;       // --all-branches: every event, same event ids on replay
  bool force = false;
};
int runLog(const LogArgs& args);

struct ListArgs {
  std::filesystem::path project;
  std::string what;  // hexes | faces | vertices | groups
  std::string group;       // only the members of this group
  bool boundary = false;   // on the surface (what extrude accepts)
  bool interface = false;  // on a non-conforming interface (unpaired, but inside the solid)
  bool json = false;
};
int runList(const ListArgs& args);

struct ApplyArgs {
  std::filesystem::path project;
  std::string op;
  std::vector<std::string> arguments;  // name=value
  bool yes = false;                    // --yes: run even above the growth limit
};
int runApply(const ApplyArgs& args);

struct MoveArgs {
  std::filesystem::path project;
  std::optional<unsigned> event;  // redo: the child
  std::string target;             // checkout: an event id or a bookmark name
};
int runUndo(const MoveArgs& args);
int runRedo(const MoveArgs& args);
int runCheckout(const MoveArgs& args);

struct ExportArgs {
  std::filesystem::path project;
  std::filesystem::path output;
  bool force = false;
  std::string format;  // empty: by extension
};
int runExport(const ExportArgs& args);

struct VerifyArgs {
  std::filesystem::path project;
  bool json = false;
};
int runVerify(const VerifyArgs& args);

// ---- journals (docs/journal.md) ----
struct RunArgs {
  std::filesystem::path journal;     // "-": stdin
  std::filesystem::path project;     // -o
  std::filesystem::path exportPath;  // --export
  bool force = false;
  bool stats = false;
  bool json = false;
};
int runJournalFile(const RunArgs& args);

// ---- plugins and operators ----
int runPlugins(bool json);
int runOps(bool json);
int runHelpOperator(const std::string& op);

// ---- GUI (only with HEXFORGE_WITH_GUI) ----
struct RenderArgs {
  std::filesystem::path input;
  std::filesystem::path output;
  std::string view = "iso";
  std::string size = "800x600";
  std::string color;  // "" or "sj"
  int benchmarkFrames = 0;
};
int runRender(const RenderArgs& args);
bool guiDisplayAvailable();
int runGui(int argc, char** argv, const std::string& file);

}  // namespace hexforge::cli
