// The hexforge executable as a user runs it: exit codes, one-line errors, JSON output.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

TEST(Cli, StatsJsonHasTheDocumentedKeysAndValues) {
  ASSERT_TRUE(fs::exists(model("val5.mesh"))) << "tests/data/hexbox-models/val5.mesh missing";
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
  for (const char* cmd : {"--help", "stats --help", "convert --help", "new --help", "log --help", "list --help",
                          "apply --help", "undo --help", "redo --help", "checkout --help", "export --help",
                          "verify --help", "plugins --help", "ops --help", "help --help", "run --help"}) {
    const CommandResult r = hexforge(cmd);
    EXPECT_EQ(r.exitCode, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
  EXPECT_NE(hexforge("stats --help").out.find("--json"), std::string::npos);
  EXPECT_NE(hexforge("convert --help").out.find("--force"), std::string::npos);
}

TEST(CliProject, NewLogListExportUndoRedoCheckoutVerify) {
  TempDir dir;
  const std::string project = (dir / "p.hexf").string();
  CommandResult r = hexforge("new '" + project + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("root event 0"), std::string::npos) << r.out;
  EXPECT_EQ(hexforge("new '" + project + "'").exitCode, 1);  // never replaces a project

  r = hexforge("list '" + project + "' faces --boundary --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out), (nlohmann::json{"0:0", "0:1", "0:2", "0:3", "0:4", "0:5"}));
  r = hexforge("list '" + project + "' vertices");
  EXPECT_EQ(lineCount(r.out), 8);

  r = hexforge("log --json '" + project + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto log = nlohmann::json::parse(r.out);
  EXPECT_EQ(log["head"], 0);
  ASSERT_EQ(log["events"].size(), 1u);
  EXPECT_EQ(log["events"][0]["operator"], "root");
  EXPECT_EQ(log["events"][0]["label"], "Unit cube");

  r = hexforge("undo '" + project + "'");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("nothing to undo"), std::string::npos) << r.err;
  r = hexforge("checkout '" + project + "' 7");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("no event 7"), std::string::npos) << r.err;

  r = hexforge("export '" + project + "' '" + (dir / "cube.mesh").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = hexforge("stats --json '" + (dir / "cube.mesh").string() + "'");
  EXPECT_EQ(nlohmann::json::parse(r.out)["H"], 1);

  r = hexforge("verify '" + project + "'");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ok"), std::string::npos);
}

TEST(CliProject, NewFromMeshAndBadProjects) {
  TempDir dir;
  const std::string project = (dir / "cog.hexf").string();
  CommandResult r = hexforge("new '" + project + "' --from '" + std::string(HEXFORGE_EXAMPLE_MODELS_DIR) + "/Cogwheel1.mesh'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = hexforge("list '" + project + "' hexes --json");
  EXPECT_EQ(nlohmann::json::parse(r.out).size(), 688u);
  std::ofstream(dir / "junk.hexf") << "this is not a database at all, just text that goes on for a while....";
  r = hexforge("log '" + (dir / "junk.hexf").string() + "'");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("junk.hexf"), std::string::npos) << r.err;
  r = hexforge("new '" + (dir / "x.mesh").string() + "'");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(".hexf"), std::string::npos) << r.err;
}

TEST(CliProject, ApplyNamesUnknownOperatorsAndBadArguments) {
  TempDir dir;
  const std::string project = (dir / "p.hexf").string();
  ASSERT_EQ(hexforge("new '" + project + "'").exitCode, 0);
  CommandResult r = hexforge("apply '" + project + "' frobnicate");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("unknown operator 'frobnicate'"), std::string::npos) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
}

TEST(Cli, UsageErrorsAreOneLineAndNonZero) {
  for (const char* cmd : {"frobnicate", "stats", "stats a.mesh --bogus"}) {
    const CommandResult r = hexforge(cmd);
    EXPECT_NE(r.exitCode, 0) << cmd;
    EXPECT_EQ(lineCount(r.err), 1) << cmd << ": " << r.err;
  }
}

TEST(CliList, BoundaryFacesAreWhatExtrudeAcceptsInterfaceFacesAreListedApart) {
  // A subdivided cube with one octant refined: 24 outer faces become 21 coarse + 27 fine;
  // the octant's 3 inner sides are interfaces: 3 coarse faces with 9 fine ones on each.
  TempDir dir;
  const std::string project = (dir / "p.hexf").string();
  ASSERT_EQ(hexforge("new '" + project + "'").exitCode, 0);
  ASSERT_EQ(hexforge("apply '" + project + "' subdivide2").exitCode, 0);
  ASSERT_EQ(hexforge("apply '" + project + "' refine3 hexes=1").exitCode, 0);
  CommandResult surface = hexforge("list '" + project + "' faces --boundary --json");
  ASSERT_EQ(surface.exitCode, 0) << surface.err;
  CommandResult interface = hexforge("list '" + project + "' faces --interface --json");
  ASSERT_EQ(interface.exitCode, 0) << interface.err;
  const auto s = nlohmann::json::parse(surface.out), i = nlohmann::json::parse(interface.out);
  EXPECT_EQ(s.size(), 48u);
  EXPECT_EQ(i.size(), 30u);
  // Extrude refuses an interface face and takes a surface one.
  const std::string coarse = i.front().get<std::string>();
  CommandResult r = hexforge("apply '" + project + "' extrude faces=" + coarse);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("interior"), std::string::npos) << r.err;
  r = hexforge("apply '" + project + "' extrude faces=" + s.front().get<std::string>());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(hexforge("list '" + project + "' faces --boundary --interface").exitCode, 2);
}

TEST(Cli, StatsTableSaysWhyTheGenusIsUndefinedInFull) {
  // An octant refined 3×3×3: 3 interface faces of 12 hanging points each, 6 shared.
  // The reason is longer than a terminal line; it used to be cut at 160 bytes together
  // with its newline, so the next row ran into it.
  TempDir dir;
  const std::string project = (dir / "p.hexf").string(), mesh = (dir / "p.mesh").string();
  ASSERT_EQ(hexforge("new '" + project + "'").exitCode, 0);
  ASSERT_EQ(hexforge("apply '" + project + "' subdivide2").exitCode, 0);
  ASSERT_EQ(hexforge("apply '" + project + "' refine3 hexes=1").exitCode, 0);
  ASSERT_EQ(hexforge("export '" + project + "' '" + mesh + "'").exitCode, 0);
  const CommandResult r = hexforge("stats '" + mesh + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("undefined: 30 hanging vertices"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(make it conforming first)\n  blocks (#B)"), std::string::npos) << r.out;
}
