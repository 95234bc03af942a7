// The hexforge executable as a user runs it: exit codes, one-line errors, JSON output.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct CommandResult {
  int exitCode;
  std::string out;
  std::string err;
};

CommandResult hexforge(const std::string& args) {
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

std::string model(const std::string& name) { return std::string(HEXFORGE_MODELS_DIR) + "/" + name; }

int lineCount(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("hexforge_cli_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

}  // namespace

TEST(Cli, StatsJsonHasTheDocumentedKeysAndValues) {
  if (!fs::exists(model("val5.mesh"))) GTEST_SKIP() << "shared models not present";
  const CommandResult r = hexforge("stats --json '" + model("val5.mesh") + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["V"], 22);
  EXPECT_EQ(j["H"], 5);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["cavities"], 0);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["blocks"], 5);
  EXPECT_EQ(j["singular_vertices"], 12);
  EXPECT_EQ(j["singular_edges"], 26);
  EXPECT_EQ(j["edge_valences"], (nlohmann::json{1, 2, 5}));
  EXPECT_NEAR(j["sj"]["min"].get<double>(), 0.8802, 5e-4);
  EXPECT_NEAR(j["sj"]["max"].get<double>(), 0.9701, 5e-4);
  EXPECT_NEAR(j["sj"]["avg"].get<double>(), 0.9401, 5e-4);
  EXPECT_EQ(j["hanging_vertices"], 0);
  EXPECT_EQ(j["inverted_hexes"], 0);
  EXPECT_EQ(j["nonmanifold_faces"], 0);
}

TEST(Cli, StatsTableIsReadable) {
  const CommandResult r = hexforge("stats '" + std::string(HEXFORGE_EXAMPLE_MODELS_DIR) + "/Cogwheel1.mesh'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("hexes (#H)"), std::string::npos);
  EXPECT_NE(r.out.find("688"), std::string::npos);
  EXPECT_NE(r.out.find("1/2/3/4"), std::string::npos);
}

TEST(Cli, MissingFileIsOneLineNamingIt) {
  const CommandResult r = hexforge("stats /nonexistent/model.mesh");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/model.mesh"), std::string::npos) << r.err;
}

TEST(Cli, BrokenFileIsOneLineWithFileAndLine) {
  TempDir dir;
  std::ofstream(dir / "bad.mesh") << "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n1 1 nan 0\nEnd\n";
  const CommandResult r = hexforge("stats '" + (dir / "bad.mesh").string() + "'");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.mesh:6:"), std::string::npos) << r.err;
}

TEST(Cli, ConvertWritesEveryFormatAndRoundTripsMedit) {
  TempDir dir;
  const std::string in = std::string(HEXFORGE_EXAMPLE_MODELS_DIR) + "/Cogwheel1.mesh";
  for (const char* ext : {".mesh", ".vtk", ".vtu"}) {
    const fs::path out = dir / (std::string("out") + ext);
    const CommandResult r = hexforge("convert '" + in + "' '" + out.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_GT(fs::file_size(out), 10000u);
  }
  const CommandResult a = hexforge("stats --json '" + in + "'");
  const CommandResult b = hexforge("stats --json '" + (dir / "out.mesh").string() + "'");
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  ja.erase("file"), jb.erase("file");
  EXPECT_EQ(ja, jb);
  std::ifstream vtk(dir / "out.vtk");
  std::string text((std::istreambuf_iterator<char>(vtk)), {});
  EXPECT_NE(text.find("scaled_jacobian"), std::string::npos);
}

TEST(Cli, ConvertNeverOverwritesTheInputOrAnExistingFile) {
  TempDir dir;
  const fs::path in = dir / "in.mesh";
  fs::copy_file(std::string(HEXFORGE_EXAMPLE_MODELS_DIR) + "/Cogwheel1.mesh", in);
  const auto before = fs::file_size(in);
  CommandResult r = hexforge("convert '" + in.string() + "' '" + in.string() + "' --force");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("input"), std::string::npos) << r.err;
  EXPECT_EQ(fs::file_size(in), before);
  std::ofstream(dir / "existing.vtk") << "keep me";
  r = hexforge("convert '" + in.string() + "' '" + (dir / "existing.vtk").string() + "'");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(fs::file_size(dir / "existing.vtk"), 7u);
  r = hexforge("convert '" + in.string() + "' '" + (dir / "existing.vtk").string() + "' --force");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = hexforge("convert '" + in.string() + "' '" + (dir / "out.obj").string() + "'");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("cannot write '.obj'"), std::string::npos) << r.err;
}

TEST(Cli, HelpForEverySubcommand) {
  for (const char* cmd : {"--help", "stats --help", "convert --help"}) {
    const CommandResult r = hexforge(cmd);
    EXPECT_EQ(r.exitCode, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
  EXPECT_NE(hexforge("stats --help").out.find("--json"), std::string::npos);
  EXPECT_NE(hexforge("convert --help").out.find("--force"), std::string::npos);
}

TEST(Cli, UsageErrorsAreOneLineAndNonZero) {
  for (const char* cmd : {"frobnicate", "stats", "stats a.mesh --bogus"}) {
    const CommandResult r = hexforge(cmd);
    EXPECT_NE(r.exitCode, 0) << cmd;
    EXPECT_EQ(lineCount(r.err), 1) << cmd << ": " << r.err;
  }
}
