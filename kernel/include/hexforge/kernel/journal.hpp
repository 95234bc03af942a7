#pragma once
// The journal language (docs/journal.md): one line per action, text a person can read,
// edit and diff, and that replays to the same state bit for bit.
//
//   # a ring                          comment (also after a command)
//   import models/part.mesh           root from a mesh (first command only)
//   extrude faces=0:1 distance=0.5    operator (core. optional), parameters, selection
//   bookmark tower                    names the head state
//   undo | redo [EVENT] | checkout EVENT|BOOKMARK
//   export out/tower.vtu              writes the head state
//
// This header is text only: lines to commands and events to lines. Running commands is
// journal_replay.hpp; files are the caller's (cli/, storage/).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/history.hpp"
#include "hexforge/kernel/operator.hpp"

namespace hexforge::kernel {

class Registry;

// A journal problem at a place: what() is "LINE:COLUMN: problem" (columns count bytes
// from 1); callers prefix the file name.
class JournalError : public KernelError {
 public:
  JournalError(std::size_t line, std::size_t column, const std::string& problem)
      : KernelError(std::to_string(line) + ":" + std::to_string(column) + ": " + problem),
        line(line), column(column), problem(problem) {}
  std::size_t line, column;
  std::string problem;
};

enum class JournalCommandKind { Operator, Undo, Redo, Checkout, Bookmark, Import, Export };

struct JournalCommand {
  JournalCommandKind kind = JournalCommandKind::Operator;
  std::size_t line = 0, column = 0;  // of the command word
  // Operator: complete parameters (defaults filled in, ranges checked) and selection;
  // `op` points into the registry the line was parsed with, which must outlive it.
  const Operator* op = nullptr;
  Parameters parameters;
  Selection selection;
  // Redo (optional) and Checkout: an event id; Checkout and Bookmark: or a name.
  std::optional<EventId> event;
  std::string name;
  std::string path;  // Import, Export: as written (relative to the journal's folder)
};

// One line; nullopt for a blank or comment line. Operator ids are resolved in `registry`
// and arguments checked against the declaration, so every error a journal can have before
// it runs is found here, with its column.
std::optional<JournalCommand> parseJournalLine(std::string_view line, std::size_t lineNumber,
                                               const Registry& registry);
// A whole journal; `import` may only be the first command.
std::vector<JournalCommand> parseJournal(std::string_view text, const Registry& registry);

// "extrude faces=12:3 distance=0.5": the `core.` prefix dropped where that still reads
// back as the same operator, parameters equal to their defaults left out, strings quoted
// where needed. Without a declaration (a plugin that is missing) every parameter is
// written, under the full operator id.
std::string formatOperatorLine(const std::string& operatorId, const OperatorDeclaration* declaration,
                               const Parameters& parameters, const Selection& selection);
std::string formatEventLine(const Event& event, const Registry& registry);
// A path or name as one journal word (quoted when it has spaces, quotes, '#', …).
std::string quoteJournalWord(const std::string& word);

// Why `name` cannot name a state in a journal (a number would read as an event id; an
// empty name), or nullopt when it can. Projects refuse such bookmarks too.
std::optional<std::string> bookmarkNameProblem(std::string_view name);

// The line that recreates a history's root: "import part.mesh" for a root imported from a
// mesh (its label names the file), empty for the unit cube.
std::string journalRootLine(const Event& root);

struct JournalOptions {
  // The line that recreates the root ("import part.mesh"); empty: the unit cube, no line.
  std::string rootLine;
  std::vector<std::pair<EventId, std::string>> bookmarks;
  // false: the root→head path only. true: every event of the tree in id order with a
  // checkout before each that does not continue the previous one, then a checkout of
  // head, so the replay also has the same event ids and branches.
  bool allBranches = false;
};
// The journal of a history, starting with a comment header.
std::string formatJournal(const History& history, const Registry& registry, const JournalOptions& options = {});

}  // namespace hexforge::kernel
