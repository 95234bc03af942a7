// The journal language's text side: lines to commands with line/column errors, events to
// lines, and numbers and strings that read back to the same bits.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <memory>
#include <random>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/journal.hpp"
#include "hexforge/kernel/journal_replay.hpp"
#include "hexforge/kernel/registry.hpp"
#include "test_operators.hpp"

namespace hexforge::test {
namespace {

// Every parameter type, for formatting and quoting.
class TagOperator : public Operator {
 public:
  const OperatorDeclaration& declaration() const override {
    static const OperatorDeclaration d{"acme.tag", "Tag", "Changes nothing; has one parameter of each type.",
                                       {{"name", ParamType::String, std::string("plain"), {}, {}, {}, "a text"},
                                        {"count", ParamType::Int, std::int64_t(3), 0.0, 100.0, {}, "a count"},
                                        {"flag", ParamType::Bool, false, {}, {}, {}, "a flag"},
                                        {"weight", ParamType::Real, 1.0, -1e300, 1e300, {}, "a number"}},
                                       kSelectNothing, false};
    return d;
  }
  OperatorResult run(const OperatorInput&, Transaction&) const override { return {"nothing"}; }
};

Registry makeRegistry() {
  Registry r;
  r.beginPlugin("test", "1");
  r.addOperator(std::make_unique<MoveVerticesOperator>());
  r.addOperator(std::make_unique<ExtrudeFacesOperator>());
  r.addOperator(std::make_unique<RemoveHexesOperator>());
  r.addOperator(std::make_unique<TagOperator>());
  r.commitPlugin();
  return r;
}

const Registry& registry() {
  static const Registry r = makeRegistry();
  return r;
}

// The line and column a bad journal is reported at.
std::pair<std::size_t, std::size_t> errorAt(const std::string& text) {
  try {
    (void)parseJournal(text, registry());
  } catch (const JournalError& e) {
    EXPECT_EQ(std::string(e.what()), std::to_string(e.line) + ":" + std::to_string(e.column) + ": " + e.problem);
    return {e.line, e.column};
  }
  ADD_FAILURE() << "no error for: " << text;
  return {0, 0};
}

TEST(JournalParse, CommandsParametersAndSelections) {
  const auto cmds = parseJournal(
      "# a comment line\n"
      "\n"
      "  test.extrude faces=0:1,0:3 distance=0.25   # trailing comment\n"
      "test.move vertices=3,4 dz=-1e-3\n"
      "undo\n"
      "redo 2\n"
      "bookmark first\n"
      "checkout first\n"
      "checkout 0\n"
      "export \"out dir/a #1.vtu\"\n",
      registry());
  ASSERT_EQ(cmds.size(), 8u);
  EXPECT_EQ(cmds[0].kind, JournalCommandKind::Operator);
  EXPECT_EQ(cmds[0].line, 3u);
  EXPECT_EQ(cmds[0].column, 3u);
  EXPECT_EQ(cmds[0].op->declaration().id, "test.extrude");
  EXPECT_EQ(cmds[0].selection.faces, (std::vector<FaceRef>{{0, 1}, {0, 3}}));
  EXPECT_EQ(std::get<double>(cmds[0].parameters.at("distance")), 0.25);
  // Parameters come complete: defaults filled in.
  EXPECT_EQ(std::get<double>(cmds[1].parameters.at("dx")), 0.0);
  EXPECT_EQ(std::get<double>(cmds[1].parameters.at("dz")), -1e-3);
  EXPECT_EQ(cmds[1].selection.vertices, (std::vector<VertexId>{3, 4}));
  EXPECT_EQ(cmds[2].kind, JournalCommandKind::Undo);
  EXPECT_EQ(cmds[3].kind, JournalCommandKind::Redo);
  EXPECT_EQ(cmds[3].event, EventId(2));
  EXPECT_EQ(cmds[4].kind, JournalCommandKind::Bookmark);
  EXPECT_EQ(cmds[4].name, "first");
  EXPECT_EQ(cmds[5].name, "first");
  EXPECT_FALSE(cmds[5].event);
  EXPECT_EQ(cmds[6].event, EventId(0));
  EXPECT_EQ(cmds[7].kind, JournalCommandKind::Export);
  EXPECT_EQ(cmds[7].path, "out dir/a #1.vtu");
}

TEST(JournalParse, ErrorsNameLineAndColumn) {
  EXPECT_EQ(errorAt("test.extrude faces=0:1\n  bogus hexes=1\n"), std::make_pair(2ul, 3ul));
  EXPECT_EQ(errorAt("test.remove hexes=1,x\n"), std::make_pair(1ul, 13ul));
  EXPECT_EQ(errorAt("test.extrude faces=0:9\n"), std::make_pair(1ul, 14ul));
  EXPECT_EQ(errorAt("test.extrude faces=0:1 distance=abc\n"), std::make_pair(1ul, 24ul));
  EXPECT_EQ(errorAt("test.extrude faces=0:1 distance=500\n"), std::make_pair(1ul, 24ul));  // above max 100
  EXPECT_EQ(errorAt("test.extrude faces=0:1 height=2\n"), std::make_pair(1ul, 24ul));
  EXPECT_EQ(errorAt("test.extrude faces=0:1 distance=1 distance=2\n"), std::make_pair(1ul, 35ul));
  EXPECT_EQ(errorAt("test.extrude faces=0:1 distance=nan\n"), std::make_pair(1ul, 24ul));
  EXPECT_EQ(errorAt("\n\ncheckout\n"), std::make_pair(3ul, 9ul));
  EXPECT_EQ(errorAt("undo now\n"), std::make_pair(1ul, 6ul));
  EXPECT_EQ(errorAt("redo x\n"), std::make_pair(1ul, 6ul));
  EXPECT_EQ(errorAt("bookmark 12\n"), std::make_pair(1ul, 10ul));
  EXPECT_EQ(errorAt("acme.tag name=\"open\n"), std::make_pair(1ul, 15ul));
  EXPECT_EQ(errorAt("undo\n\n   import a.mesh\n"), std::make_pair(3ul, 4ul));
  EXPECT_EQ(errorAt("acme.tag count=1.5\n"), std::make_pair(1ul, 10ul));
}

TEST(JournalParse, UnknownOperatorListsWhatExists) {
  try {
    (void)parseJournal("twist hexes=0\n", registry());
    FAIL();
  } catch (const JournalError& e) {
    EXPECT_NE(e.problem.find("'twist'"), std::string::npos);
    EXPECT_NE(e.problem.find("test.extrude"), std::string::npos);
  }
}

TEST(JournalFormat, LeavesOutDefaultsAndQuotesStrings) {
  const auto& tag = registry().find("acme.tag")->declaration();
  EXPECT_EQ(formatOperatorLine("acme.tag", &tag, completeParameters(tag, {}), {}), "acme.tag");
  const Parameters p = completeParameters(tag, {{"name", std::string("two words # \"q\" \\")},
                                                {"count", std::int64_t(7)},
                                                {"flag", true}});
  const std::string line = formatOperatorLine("acme.tag", &tag, p, {});
  EXPECT_EQ(line, "acme.tag name=\"two words # \\\"q\\\" \\\\\" count=7 flag=true");
  const auto back = parseJournalLine(line, 1, registry());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->parameters, p);
  const Parameters empty = completeParameters(tag, {{"name", std::string()}});
  EXPECT_EQ(parseJournalLine(formatOperatorLine("acme.tag", &tag, empty, {}), 1, registry())->parameters, empty);
}

TEST(JournalFormat, CorePrefixIsDroppedOnlyWhereItReadsBack) {
  const OperatorDeclaration d{"core.undo", "", "", {}, kSelectNothing, false};
  EXPECT_EQ(formatOperatorLine("core.undo", &d, {}, {}), "core.undo");
  const OperatorDeclaration e{"core.extrude", "", "", {}, kSelectBoundaryFaces, true};
  EXPECT_EQ(formatOperatorLine("core.extrude", &e, {}, Selection{{}, {{12, 3}, {13, 3}}, {}, {}}),
            "extrude faces=12:3,13:3");
  // Without a declaration every parameter is written, under the full id.
  EXPECT_EQ(formatOperatorLine("core.extrude", nullptr, {{"distance", 0.5}}, Selection{{}, {{1, 2}}, {}, {}}),
            "core.extrude faces=1:2 distance=0.5");
}

TEST(JournalFormat, RealsReadBackToTheSameBits) {
  const auto& move = registry().find("test.move")->declaration();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-10.0, 10.0);
  std::vector<double> values{0.1 + 0.2, 1e-300, -0.0, 5e-324, std::nextafter(1.0, 2.0), 9.999999999999998};
  for (int i = 0; i < 2000; ++i) values.push_back(any(rng));
  for (double v : values) {
    const Parameters p = completeParameters(move, {{"dx", v}});
    const std::string line = formatOperatorLine("test.move", &move, p, Selection{{}, {}, {}, {1}});
    const auto back = parseJournalLine(line, 1, registry());
    ASSERT_TRUE(back) << line;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(std::get<double>(back->parameters.at("dx"))), std::bit_cast<std::uint64_t>(v))
        << line;
  }
}

TEST(JournalParse, CrLfAndCommentsAfterQuotes) {
  const auto cmds = parseJournal("test.extrude faces=0:1\r\nexport \"a # b.vtu\" # the end\r\n", registry());
  ASSERT_EQ(cmds.size(), 2u);
  EXPECT_EQ(cmds[0].selection.faces, (std::vector<FaceRef>{{0, 1}}));
  EXPECT_EQ(cmds[1].path, "a # b.vtu");
}

TEST(JournalFormat, HeadPathAndEveryBranch) {
  const auto run = runJournal(parseJournal("test.extrude faces=0:1\n"
                                           "bookmark tall\n"
                                           "undo\n"
                                           "test.extrude faces=0:3 distance=2\n"
                                           "test.move vertices=8 dz=0.5\n"
                                           "checkout 1\n",
                                           registry()),
                              registry());
  const History& h = run.document->history();
  EXPECT_EQ(formatJournal(h, registry(), {.bookmarks = run.bookmarks}),
            "# hexforge journal: root to head (docs/journal.md)\n"
            "# root: Unit cube\n"
            "test.extrude faces=0:1\n"
            "bookmark tall\n");
  EXPECT_EQ(formatJournal(h, registry(), {.bookmarks = run.bookmarks, .allBranches = true}),
            "# hexforge journal: every branch (docs/journal.md)\n"
            "# root: Unit cube\n"
            "test.extrude faces=0:1\n"
            "bookmark tall\n"
            "checkout 0\n"
            "test.extrude faces=0:3 distance=2.0\n"
            "test.move vertices=8 dz=0.5\n"
            "checkout 1\n");
  EXPECT_EQ(formatJournal(h, registry(), {.rootLine = "import \"my part.mesh\""}).find("import \"my part.mesh\"\n"),
            std::string("# hexforge journal: root to head (docs/journal.md)\n# root: Unit cube\n").size());
}

TEST(JournalRun, RuntimeErrorsNameTheLine) {
  auto runText = [](const std::string& text) { return runJournal(parseJournal(text, registry()), registry()); };
  try {
    (void)runText("test.extrude faces=0:1\n# ok so far\n  undo\n undo\n");
    FAIL();
  } catch (const JournalError& e) {
    EXPECT_EQ(e.line, 4u);
    EXPECT_EQ(e.column, 2u);
    EXPECT_NE(e.problem.find("nothing to undo"), std::string::npos) << e.problem;
  }
  try {
    (void)runText("test.extrude faces=0:1\ncheckout 9\n");
    FAIL();
  } catch (const JournalError& e) {
    EXPECT_EQ(e.line, 2u);
  }
  try {
    (void)runText("checkout nowhere\n");
    FAIL();
  } catch (const JournalError& e) {
    EXPECT_NE(e.problem.find("no bookmark 'nowhere'"), std::string::npos);
  }
  try {
    (void)runText("test.remove hexes=0\n");  // the operator's own refusal
    FAIL();
  } catch (const JournalError& e) {
    EXPECT_EQ(e.line, 1u);
    EXPECT_NE(e.problem.find("keep at least one"), std::string::npos) << e.problem;
  }
}

TEST(JournalRun, BookmarksAndBranches) {
  const auto run = runJournal(parseJournal("test.extrude faces=0:1\n"
                                           "bookmark tall\n"
                                           "undo\n"
                                           "test.extrude faces=0:3 distance=2\n"
                                           "checkout tall\n"
                                           "acme.tag\n",  // changes nothing: no event
                                           registry()),
                              registry());
  EXPECT_EQ(run.document->history().size(), 3u);
  EXPECT_EQ(run.document->head(), 1u);
  EXPECT_EQ(run.unchanged, 1u);
  ASSERT_EQ(run.bookmarks.size(), 1u);
  EXPECT_EQ(run.bookmarks[0], std::make_pair(EventId(1), std::string("tall")));
}

}  // namespace
}  // namespace hexforge::test
