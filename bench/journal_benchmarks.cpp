// Journal and history figures with the real operators: running an example journal end to
// end (read, parse, run; no process start or plugin loading), and moving head between
// branches of a history (checkout reverts to the common ancestor and re-applies).

#include <fstream>
#include <stdexcept>
#include <sstream>

#include "harness.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/journal.hpp"
#include "hexforge/kernel/journal_replay.hpp"
#include "hexforge/kernel/registry.hpp"
#include "core/core_operators.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::kernel;

const Registry& coreRegistry() { return hexforge::operators::coreRegistry("bench"); }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// size = hexes of the final state (the input is the unit cube).
Register journalRun("journal.run", [](const Context& ctx) {
  const std::string path = std::string(HEXFORGE_EXAMPLE_JOURNALS_DIR) + "/tic-tac-toe.hexj";
  std::size_t hexes = 0;
  Result r{"journal.run", 0, "ms", {}};
  r.samples = timeRuns(ctx.quick ? 3 : 21, nullptr, [&] {
    const auto run = runJournal(parseJournal(readFile(path), coreRegistry()), coreRegistry());
    hexes = run.document->mesh().liveHexCount();
  });
  r.size = hexes;
  return std::vector<Result>{r};
});

// A 10,000-event history (real extrusions on a 100×100 slab, every 10th undone and
// replaced: branches): printing the journal of its head path (~9,000 lines; what File →
// Export journal costs), parsing it, and running it (checked equal to the original).
Register journalLong("journal.print_10k", [](const Context& ctx) {
  const int n = 100;
  const std::size_t events = ctx.quick ? 500 : 10000;
  Document doc(makeGrid(n, n, 1), "grid", 0);
  const Operator& extrude = *coreRegistry().find("extrude");
  for (std::size_t i = 0; doc.history().size() <= events; ++i) {
    const HexId h = HexId((i * 37) % (n * n));
    if (!doc.mesh().isBoundaryFace({h, 1})) continue;
    doc.apply(extrude, {{"distance", 0.1 + 1e-4 * double(i % 1000)}}, Selection{{}, {{h, 1}}, {}, {}}, {.timeMs = 0});
    if (i % 10 == 9) doc.undo();
  }
  const std::size_t hexes = doc.mesh().liveHexCount();
  std::string text;
  Result print{"journal.print_10k", hexes, "ms", {}};
  // The grid root is "imported" through the hook, so the run below is runJournal's own.
  const JournalOptions options{.rootLine = "import grid.mesh"};
  print.samples =
      timeRuns(ctx.quick ? 3 : 11, nullptr, [&] { text = formatJournal(doc.history(), coreRegistry(), options); });
  std::vector<JournalCommand> commands;
  Result parse{"journal.parse_10k", hexes, "ms", {}};
  parse.samples = timeRuns(ctx.quick ? 3 : 11, nullptr, [&] { commands = parseJournal(text, coreRegistry()); });
  Result run{"journal.run_10k", hexes, "ms", {}};
  JournalHooks hooks;
  hooks.import = [&](const JournalCommand&) { return Document(makeGrid(n, n, 1), "grid", 0); };
  run.samples = timeRuns(ctx.quick ? 1 : 5, nullptr, [&] {
    const auto replay = runJournal(commands, coreRegistry(), hooks);
    if (!(replay.document->mesh() == doc.mesh())) throw std::runtime_error("journal.run_10k: replay differs");
  });
  return std::vector<Result>{print, parse, run};
});

// From a 20×20×20 grid: two branches of `depth` real extrusions each (different
// distances, so the states differ everywhere the branches touched), checked out in turn:
// 2·depth deltas per checkout. The sibling figure is the same with depth 1: what a
// click on a neighbouring branch costs.
std::vector<Result> checkoutBetween(const Context& ctx, const std::string& name, std::size_t depth) {
  const int n = 20;
  Document doc(makeGrid(n, n, n), "grid", 0);
  const Operator& extrude = *coreRegistry().find("extrude");
  for (int b = 0; b < 2; ++b) {
    doc.checkout(0);
    for (std::size_t i = 0; i < depth; ++i) {
      // Walk the top layer's faces; each extrusion lands on a fresh spot of the grid.
      const HexId h = HexId(n * n * (n - 1) + (i * 7) % (n * n));
      doc.apply(extrude, {{"distance", 0.25 + 0.5 * b}}, Selection{{}, {{h, 1}}, {}, {}}, {.timeMs = 0});
    }
  }
  const auto leaves = doc.history().leaves();
  std::size_t k = 0;
  Result r{name, doc.mesh().liveHexCount(), "ms", {}};
  r.samples = timeRuns(ctx.quick ? 3 : 21, nullptr, [&] { doc.checkout(leaves[k++ % 2]); });
  return {r};
}

Register checkoutBranches("history.checkout_branches", [](const Context& ctx) {
  auto out = checkoutBetween(ctx, "history.checkout_branches", ctx.quick ? 20 : 200);
  for (auto& r : checkoutBetween(ctx, "history.checkout_sibling", 1)) out.push_back(std::move(r));
  return out;
});

}  // namespace
}  // namespace hexforge::bench
