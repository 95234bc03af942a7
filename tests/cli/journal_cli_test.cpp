// hexforge log --journal and hexforge run as a user runs them: a project's journal
// replays to the same state, errors name FILE:LINE:COLUMN, outputs are never partial and
// never replace an input or an existing file without --force.

#include <algorithm>
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A project with a branch and head moved off the newest event.
void buildBranchedProject(const fs::path& project) {
  for (const std::string& cmd :
       {"new " + q(project), "apply " + q(project) + " extrude faces=0:3 distance=0.30000000000000004",
        "apply " + q(project) + " refine3 hexes=1", "undo " + q(project),
        "apply " + q(project) + " extrude faces=0:1 distance=0.7", "apply " + q(project) + " face-refine faces=2:1",
        "checkout " + q(project) + " 3"}) {
    const CommandResult r = hexforge(cmd);
    ASSERT_EQ(r.exitCode, 0) << cmd << ": " << r.err;
  }
}

TEST(CliJournal, LogJournalThenRunReproducesTheHeadState) {
  TempDir dir;
  const fs::path p = dir / "p.hexf", j = dir / "p.hexj", out = dir / "q.hexf";
  buildBranchedProject(p);
  CommandResult r = hexforge("log " + q(p) + " --journal " + q(j));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string journal = readFile(j);
  EXPECT_NE(journal.find("extrude faces=0:3 distance=0.30000000000000004\n"), std::string::npos) << journal;
  EXPECT_EQ(journal.find("refine3"), std::string::npos) << "an undone branch is not on the head path";
  EXPECT_EQ(hexforge("log " + q(p) + " --journal -").out, journal);

  r = hexforge("run " + q(j) + " -o " + q(out) + " --export " + q(dir / "q.mesh"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(hexforge("export " + q(p) + " " + q(dir / "p.mesh")).exitCode, 0);
  // MEDIT coordinates are shortest round-trip text: equal files, equal bits.
  EXPECT_EQ(readFile(dir / "q.mesh"), readFile(dir / "p.mesh"));
  for (const char* what : {"hexes", "vertices", "faces"})
    EXPECT_EQ(hexforge("list " + q(out) + " " + what).out, hexforge("list " + q(p) + " " + what).out) << what;
  EXPECT_EQ(hexforge("log " + q(out) + " --journal -").out, journal);
  EXPECT_EQ(hexforge("verify " + q(out)).exitCode, 0);
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Random sessions through the executable (fixed seeds): apply, undo, checkout; then
// log --journal, run, and compare what the two projects say about their head states.
TEST(CliJournal, RandomSessionsReplayToTheSameState) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    TempDir dir;
    const fs::path p = dir / "p.hexf", j = dir / "p.hexj", out = dir / "q.hexf";
    ASSERT_EQ(hexforge("new " + q(p)).exitCode, 0);
    std::mt19937 rng(seed);
    auto pick = [&](const std::vector<std::string>& items) {
      return items[std::uniform_int_distribution<std::size_t>(0, items.size() - 1)(rng)];
    };
    std::size_t events = 1;
    for (int step = 0; step < 14; ++step) {
      const int choice = std::uniform_int_distribution<int>(0, 9)(rng);
      std::string cmd;
      if (choice <= 4) {
        const double d = std::uniform_real_distribution<double>(0.1, 2.0)(rng);
        char distance[32];
        std::snprintf(distance, sizeof distance, "%.17g", d);
        cmd = "apply " + q(p) + " extrude faces=" + pick(words(hexforge("list " + q(p) + " faces --boundary").out)) +
              " distance=" + distance;
      } else if (choice == 5) {
        cmd = "apply " + q(p) + " refine3 hexes=" + pick(words(hexforge("list " + q(p) + " hexes").out));
      } else if (choice == 6) {
        cmd = "apply " + q(p) + " face-refine faces=" + pick(words(hexforge("list " + q(p) + " faces --boundary").out));
      } else if (choice <= 8) {
        cmd = "undo " + q(p);
      } else {
        cmd = "checkout " + q(p) + " " + std::to_string(std::uniform_int_distribution<std::size_t>(0, events - 1)(rng));
      }
      const CommandResult r = hexforge(cmd);
      if (r.exitCode == 0 && cmd.starts_with("apply") && r.out.starts_with("event")) ++events;
      // Refusals (an extrusion into the mesh, undo at the root) are part of a session.
    }
    ASSERT_EQ(hexforge("log " + q(p) + " --journal " + q(j)).exitCode, 0);
    const CommandResult r = hexforge("run " + q(j) + " -o " + q(out) + " --export " + q(dir / "q.mesh"));
    ASSERT_EQ(r.exitCode, 0) << r.err << readFile(j);
    ASSERT_EQ(hexforge("export " + q(p) + " " + q(dir / "p.mesh")).exitCode, 0);
    EXPECT_EQ(readFile(dir / "q.mesh"), readFile(dir / "p.mesh")) << "seed " << seed;
    for (const char* what : {"hexes", "vertices"})
      EXPECT_EQ(hexforge("list " + q(out) + " " + what).out, hexforge("list " + q(p) + " " + what).out) << what;
    EXPECT_GT(events, 3u) << "seed " << seed << " made too few events to mean anything";
  }
}

TEST(CliJournal, AllBranchesReplayTheTreeWithItsEventIds) {
  TempDir dir;
  const fs::path p = dir / "p.hexf", j = dir / "all.hexj", out = dir / "all.hexf";
  buildBranchedProject(p);
  ASSERT_EQ(hexforge("log " + q(p) + " --journal " + q(j) + " --all-branches").exitCode, 0);
  const CommandResult r = hexforge("run " + q(j) + " -o " + q(out));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto events = [&](const fs::path& project) {
    auto log = nlohmann::json::parse(hexforge("log --json " + q(project)).out);
    for (auto& e : log["events"]) e.erase("time_ms");
    return log;
  };
  EXPECT_EQ(events(out), events(p));
}

TEST(CliJournal, BookmarksTravelThroughJournals) {
  TempDir dir;
  const fs::path j = dir / "b.hexj";
  writeFile(j, "extrude faces=0:1\nbookmark tall\nundo\nextrude faces=0:3\ncheckout tall\n");
  ASSERT_EQ(hexforge("run " + q(j) + " -o " + q(dir / "b.hexf")).exitCode, 0);
  const std::string journal = hexforge("log " + q(dir / "b.hexf") + " --journal - --all-branches").out;
  EXPECT_NE(journal.find("extrude faces=0:1\nbookmark tall\n"), std::string::npos) << journal;
}

TEST(CliJournal, FailingLineNamesFileLineColumnAndWritesNothing) {
  TempDir dir;
  const fs::path j = dir / "bad.hexj";
  writeFile(j, "# two good lines, then a hex that does not exist\nextrude faces=0:3\nexport part.mesh\n"
               "  refine3 hexes=77\n");
  CommandResult r = hexforge("run " + q(j) + " -o " + q(dir / "out.hexf") + " --export " + q(dir / "out.vtu"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(j.string() + ":4:3: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("77"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.hexf"));
  EXPECT_FALSE(fs::exists(dir / "out.vtu"));
  EXPECT_FALSE(fs::exists(dir / "part.mesh"));  // the journal's own export, before the bad line

  writeFile(j, "extrude faces=0:3 distance=-2\n");
  r = hexforge("run " + q(j));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(j.string() + ":1:19: "), std::string::npos) << r.err;
}

TEST(CliJournal, OutputsAreCheckedBeforeTheRun) {
  TempDir dir;
  const fs::path j = dir / "ok.hexj", existing = dir / "existing.hexf";
  writeFile(j, "extrude faces=0:3\nexport ok.mesh\n");
  ASSERT_EQ(hexforge("new " + q(existing)).exitCode, 0);
  CommandResult r = hexforge("run " + q(j) + " -o " + q(existing));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("exists"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "ok.mesh")) << "nothing is written when an output is refused";
  r = hexforge("run " + q(j) + " --export " + q(j));
  EXPECT_EQ(r.exitCode, 1);
  r = hexforge("run " + q(j) + " -o " + q(existing) + " --force");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "ok.mesh"));  // relative to the journal, not the working directory
  EXPECT_EQ(nlohmann::json::parse(hexforge("log --json " + q(existing)).out)["events"].size(), 2u);
  r = hexforge("run " + q(j));  // ok.mesh now exists
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(j.string() + ":2:1: "), std::string::npos) << r.err;
  // A journal file named as the journal output of log is refused too.
  r = hexforge("log " + q(existing) + " --journal " + q(j));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
}

TEST(CliJournal, RunJsonWithStats) {
  TempDir dir;
  const fs::path j = dir / "s.hexj";
  writeFile(j, "refine3 hexes=0\n");
  const CommandResult r = hexforge("run " + q(j) + " --stats --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["hexes"], 27);
  EXPECT_EQ(out["events"], 2);
  EXPECT_EQ(out["statistics"]["H"], 27);
  EXPECT_EQ(out["statistics"]["V"], 64);
}

}  // namespace

namespace {

// Groups are state like the mesh: a project reopened, its journal replayed and a project
// written by `run -o` all hold the same groups with the same members.
TEST(CliJournal, GroupsSurviveReopeningAndJournalReplay) {
  TempDir dir;
  const fs::path p = dir / "g.hexf", j = dir / "g.hexj", out = dir / "h.hexf";
  for (const std::string& cmd :
       {"new " + q(p), "apply " + q(p) + " group-add faces=0:1 name=lid", "apply " + q(p) + " group-add hexes=0 name=body",
        "apply " + q(p) + " extrude faces=0:1", "apply " + q(p) + " refine3 hexes=1",
        "apply " + q(p) + " group-add vertices=0,1 name=pins", "apply " + q(p) + " group-rename name=pins to=anchors"}) {
    const CommandResult r = hexforge(cmd);
    ASSERT_EQ(r.exitCode, 0) << cmd << ": " << r.err;
  }
  // The lid went up with the extrusion and was split by the refinement: 9 faces; the
  // body is the cube, its extrusion, and that one's 27 children.
  EXPECT_EQ(hexforge("list " + q(p) + " groups").out, "lid faces 9\nbody hexes 28\nanchors vertices 2\n");
  ASSERT_EQ(hexforge("log " + q(p) + " --journal " + q(j)).exitCode, 0);
  EXPECT_NE(readFile(j).find("group-add faces=0:1 name=lid\n"), std::string::npos) << readFile(j);
  ASSERT_EQ(hexforge("run " + q(j) + " -o " + q(out)).exitCode, 0);
  for (const char* what : {"groups", "faces --group lid", "hexes --group body", "vertices --group anchors"})
    EXPECT_EQ(hexforge("list " + q(out) + " " + what).out, hexforge("list " + q(p) + " " + what).out) << what;
  EXPECT_EQ(lineCount(hexforge("list " + q(p) + " faces --group lid").out), 9);
  EXPECT_EQ(hexforge("verify " + q(out)).exitCode, 0);
  // Undo of the rename, then of the node set: exact.
  ASSERT_EQ(hexforge("undo " + q(p)).exitCode, 0);
  EXPECT_EQ(hexforge("list " + q(p) + " groups").out, "lid faces 9\nbody hexes 28\npins vertices 2\n");
  const CommandResult wrong = hexforge("list " + q(p) + " hexes --group lid");
  EXPECT_NE(wrong.exitCode, 0);
  EXPECT_NE(wrong.err.find("group 'lid' holds faces, not hexes"), std::string::npos) << wrong.err;
}

}  // namespace

namespace {

// A target read by `target-add file=…` (in a journal, relative to it; with apply, to the
// working folder): the project holds its triangles, so the journal of that project
// replays to the same bits, and a project needs the file no more once it is added.
TEST(CliJournal, TargetsAndProjectionReplayBitForBit) {
  TempDir dir;
  const fs::path sphere = fs::path(HEXFORGE_EXAMPLE_JOURNALS_DIR) / ".." / "targets" / "sphere.obj";
  fs::copy_file(sphere, dir / "ball.obj");
  const fs::path p = dir / "p.hexf";
  for (const std::string& cmd : {"new " + q(p), "apply " + q(p) + " refine3 hexes=0", "apply " + q(p) + " pad",
                                 "apply " + q(p) + " target-add file=" + q(dir / "ball.obj") + " translate=0.5,0.5,0.5 scale=0.7",
                                 "apply " + q(p) + " project iterations=3"}) {
    const CommandResult r = hexforge(cmd);
    ASSERT_EQ(r.exitCode, 0) << cmd << ": " << r.err;
  }
  fs::remove(dir / "ball.obj");  // the project keeps the triangles
  ASSERT_EQ(hexforge("verify " + q(p)).exitCode, 0);
  ASSERT_EQ(hexforge("export " + q(p) + " " + q(dir / "p.mesh")).exitCode, 0);
  const fs::path j = dir / "p.hexj";
  ASSERT_EQ(hexforge("log " + q(p) + " --journal " + q(j)).exitCode, 0);
  const std::string journal = readFile(j);
  EXPECT_NE(journal.find("target-add file="), std::string::npos) << journal;
  // Replaying needs the file again, where the journal says it was.
  CommandResult r = hexforge("run " + q(j) + " --export " + q(dir / "q.mesh"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("ball.obj"), std::string::npos) << r.err;
  fs::copy_file(sphere, dir / "ball.obj");
  r = hexforge("run " + q(j) + " --export " + q(dir / "q.mesh"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readFile(dir / "q.mesh"), readFile(dir / "p.mesh"));
}

TEST(CliApply, AMissingOrBrokenTargetIsRefusedWithoutAnEvent) {
  TempDir dir;
  const fs::path p = dir / "p.hexf";
  ASSERT_EQ(hexforge("new " + q(p)).exitCode, 0);
  CommandResult r = hexforge("apply " + q(p) + " target-add file=" + q(dir / "none.stl"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("none.stl"), std::string::npos) << r.err;
  writeFile(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n");
  r = hexforge("apply " + q(p) + " target-add file=" + q(dir / "bad.obj"));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("bad.obj:3"), std::string::npos) << r.err;
  const std::string log = hexforge("log " + q(p)).out;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;  // the root only
}

}  // namespace
