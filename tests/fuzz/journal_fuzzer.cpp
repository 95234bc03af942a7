// libFuzzer target for the journal parser (journal.hpp): a journal is a user's file. A
// JournalError is the only acceptable way to reject one; any other exception, crash or
// sanitizer report is a bug. Every operator line that parses must print back to a line
// that parses to the same operator, parameters and selection (the round trip the
// journals of projects rely on).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "hexforge/kernel/journal.hpp"
#include "hexforge/kernel/registry.hpp"
#include "core/core_operators.hpp"
#include "refine/refine_operators.hpp"
#include "topology/topology_operators.hpp"

namespace {

using namespace hexforge::kernel;

const Registry& coreRegistry() { return hexforge::operators::coreRegistry("fuzz"); }

[[noreturn]] void fail(const char* what, const std::string& line) {
  std::fprintf(stderr, "%s: '%s'\n", what, line.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<JournalCommand> commands;
  try {
    commands = parseJournal(text, coreRegistry());
  } catch (const JournalError&) {
    return 0;
  }
  for (const JournalCommand& c : commands) {
    if (c.kind != JournalCommandKind::Operator) continue;
    const std::string line =
        formatOperatorLine(c.op->declaration().id, &c.op->declaration(), c.parameters, c.selection);
    std::optional<JournalCommand> again;
    try {
      again = parseJournalLine(line, 1, coreRegistry());
    } catch (const JournalError& e) {
      fail(e.what(), line);
    }
    if (!again || again->op != c.op || toJson(again->parameters) != toJson(c.parameters) ||
        !(again->selection == c.selection))
      fail("printed line does not parse back to the same command", line);
  }
  return 0;
}
