#pragma once
// The subcommands, each a plain function so main.cpp is the only CLI11 user.
// They throw on error (the message becomes the one-line error) and return an exit code.

#include <filesystem>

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
};
int runConvert(const ConvertArgs& args);

}  // namespace hexforge::cli
