#pragma once
// Running the hexforge executable from tests: exit code, stdout and stderr apart.

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

struct CommandResult {
  int exitCode;
  std::string out;
  std::string err;
};

inline CommandResult hexforge(const std::string& args) {
  static int counter = 0;
  const fs::path errFile = fs::temp_directory_path() / ("hexforge_cli_err_" + std::to_string(::getpid()) + "_" +
                                                        std::to_string(counter++));
  const std::string cmd = std::string("'") + HEXFORGE_EXE + "' " + args + " 2>'" + errFile.string() + "'";
  CommandResult run{0, "", ""};
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) run.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(errFile);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  fs::remove(errFile);
  return run;
}

inline std::string model(const std::string& name) { return std::string(HEXFORGE_MODELS_DIR) + "/" + name; }

inline int lineCount(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("hexforge_cli_" + std::to_string(::getpid()) + "_" + std::to_string(next()))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static int next() {
    static int n = 0;
    return n++;
  }
  fs::path path_;
};

