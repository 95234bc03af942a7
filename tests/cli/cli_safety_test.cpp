// The ways the review lost work or misled through the command line, each as the user met
// it: an export through a link onto the project, a plugin that throws 42 or prints escape
// codes, growth nobody asked for, arguments merged behind the user's back, journals with
// a byte-order mark or a NUL, checkout by bookmark name.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The fixture plugins (tests/plugins/fixtures) next to the core ones.
std::string withFixtures(const std::string& args) {
  return "env HEXFORGE_PLUGIN_PATH='" HEXFORGE_FIXTURE_PLUGIN_DIR "' '" HEXFORGE_EXE "' " + args;
}

CommandResult sh(const std::string& line) {
  // hexforge() prefixes the executable; here the environment comes first.
  const fs::path err = fs::temp_directory_path() / ("hexforge_cli_sh_" + std::to_string(::getpid()));
  CommandResult run{0, "", ""};
  FILE* pipe = ::popen((line + " 2>" + q(err)).c_str(), "r");
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) run.out.append(buf, n);
  const int status = ::pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = readFile(err);
  fs::remove(err);
  return run;
}

TEST(CliSafety, AnExportThroughALinkNeverReplacesTheProject) {
  TempDir dir;
  const fs::path p = dir / "P.hexf", link = dir / "lnk.mesh", journal = dir / "j.hexj";
  ASSERT_EQ(hexforge("new " + q(p)).exitCode, 0);
  ASSERT_EQ(hexforge("apply " + q(p) + " refine3").exitCode, 0);
  const std::string before = readFile(p);
  fs::create_symlink(p.filename(), link);
  CommandResult r = hexforge("export " + q(p) + " " + q(link) + " --force");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("refusing to replace it"), std::string::npos) << r.err;
  writeFile(journal, "refine3\nexport lnk.mesh\n");
  r = hexforge("run " + q(journal) + " --force");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("SQLite database"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(p), before);
  EXPECT_EQ(hexforge("verify " + q(p)).exitCode, 0);
}

TEST(CliSafety, APluginThatThrows42IsAnErrorNotACrash) {
  TempDir dir;
  const fs::path p = dir / "p.hexf";
  ASSERT_EQ(hexforge("new " + q(p)).exitCode, 0);
  CommandResult r = sh(withFixtures("apply " + q(p) + " fixture.throws-int"));
  EXPECT_EQ(r.exitCode, 1) << r.err;  // not 134 (terminate)
  EXPECT_NE(r.err.find("fixture.throws-int (fixture-faulty@1.0.0) failed with something that is not an exception"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(lineCount(r.err), 1);
  const fs::path journal = dir / "j.hexj";
  writeFile(journal, "fixture.throws-int\n");
  r = sh(withFixtures("run " + q(journal)));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(hexforge("log --json " + q(p)).exitCode, 0);
}

TEST(CliSafety, LabelsWithEscapeCodesAndBadBytesPrintHarmlessly) {
  TempDir dir;
  const fs::path p = dir / "p.hexf";
  ASSERT_EQ(hexforge("new " + q(p)).exitCode, 0);
  CommandResult r = sh(withFixtures("apply " + q(p) + " fixture.bad-label"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << "an escape reached the terminal";
  r = hexforge("log " + q(p));
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.out.find('\x07'), std::string::npos);
  EXPECT_NE(r.out.find("\\x1B]0;pwned"), std::string::npos) << r.out;
  r = hexforge("log --json " + q(p));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto log = nlohmann::json::parse(r.out);
  EXPECT_EQ(log["events"][1]["label"], "\x1b]0;pwned\x07" "caf\xEF\xBF\xBD");  // escaped by JSON, valid UTF-8
}

TEST(CliSafety, HugeGrowthIsRefusedWithTheNumbersUnlessAsked) {
  TempDir dir;
  const fs::path p = dir / "p.hexf";
  ASSERT_EQ(hexforge("new " + q(p)).exitCode, 0);
  for (int i = 0; i < 4; ++i) ASSERT_EQ(hexforge("apply " + q(p) + " refine3").exitCode, 0);  // 531,441 hexes
  const std::string before = readFile(p);
  CommandResult r = hexforge("apply " + q(p) + " refine3");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("would create about 14,348,907 hexes"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--yes"), std::string::npos);
  EXPECT_EQ(readFile(p), before);
}

TEST(CliSafety, ArgumentsAreNeverMergedSilently) {
  TempDir dir;
  const fs::path p = dir / "p.hexf";
  ASSERT_EQ(hexforge("new " + q(p)).exitCode, 0);
  ASSERT_EQ(hexforge("apply " + q(p) + " subdivide2").exitCode, 0);
  CommandResult r = hexforge("apply " + q(p) + " refine3 hexes=1 hexes=2");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("hexes is given twice"), std::string::npos) << r.err;
}

TEST(CliSafety, JournalsWithAByteOrderMarkRunAndANulIsNamed) {
  TempDir dir;
  const fs::path bom = dir / "bom.hexj", nul = dir / "nul.hexj";
  writeFile(bom, "\xEF\xBB\xBFsubdivide2\nrefine3 hexes=1\n");
  CommandResult r = hexforge("run " + q(bom));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  writeFile(nul, std::string("subdivide2\nrefine3 hexes=1\0 and more\n", 36));
  r = hexforge("run " + q(nul));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("nul.hexj:2:16: a NUL byte"), std::string::npos) << r.err;
}

TEST(CliSafety, CheckoutTakesBookmarkNames) {
  TempDir dir;
  const fs::path p = dir / "p.hexf", journal = dir / "j.hexj";
  writeFile(journal, "subdivide2\nbookmark halves\nrefine3 hexes=1\n");
  ASSERT_EQ(hexforge("run " + q(journal) + " -o " + q(p)).exitCode, 0);
  CommandResult r = hexforge("checkout " + q(p) + " halves");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("head: event 1"), std::string::npos) << r.out;
  r = hexforge("checkout " + q(p) + " nowhere");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("bookmarks: halves"), std::string::npos) << r.err;
}

TEST(CliSafety, MissingFoldersAreNamed) {
  CommandResult r = hexforge("new /nonexistent-hexforge-folder/x.hexf");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("the folder /nonexistent-hexforge-folder does not exist"), std::string::npos) << r.err;
}

}  // namespace

namespace {

TEST(CliSafety, RunOnAFullDiskPublishesNothingAndLeavesNoSideFiles) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs (CI runs as root)";
  TempDir dir;
  const fs::path mount = dir / "small";
  fs::create_directories(mount);
  if (std::system(("mount -t tmpfs -o size=600k tmpfs " + q(mount)).c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here";
  const fs::path journal = dir / "big.hexj", out = mount / "out.hexf";
  writeFile(journal, "refine3\nrefine3\nrefine3\nrefine3\n");  // 531,441 hexes: far more than 600 KB
  const CommandResult r = hexforge("run " + q(journal) + " -o " + q(out));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(mount)) left.push_back(e.path().filename().string());
  std::system(("umount " + q(mount)).c_str());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("full"), std::string::npos) << r.err;
  EXPECT_TRUE(left.empty()) << left.front();
}

}  // namespace
