#pragma once
// Runs parsed journal commands (journal.hpp) on a document. Files are not the kernel's:
// `import` and `export` go through hooks the caller provides (cli/ loads and writes
// meshes; tests and the GUI may do otherwise).

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/journal.hpp"

namespace hexforge::kernel {

struct JournalHooks {
  // The root of the document for an `import` line (only ever the first command).
  std::function<Document(const JournalCommand&)> import;
  // Called for each `export` line with the state at that point.
  std::function<void(const JournalCommand&, const Document&)> exportState;
  // The files of an operator line's file parameters (ParamDeclaration::fileKind), e.g.
  // `target-add file=torus.stl`; called only for lines that name one.
  std::function<OperatorFiles(const JournalCommand&)> readFiles;
};

struct JournalRun {
  std::unique_ptr<Document> document;
  std::vector<std::pair<EventId, std::string>> bookmarks;  // the latest event for each name
  std::size_t unchanged = 0;  // operator lines that changed nothing (and so made no event)
};

// From the unit cube unless the first command is `import`. Every failure is a
// JournalError naming the command's line and column and the problem (the operator's own
// message, an event the history does not have, undo at the root, …).
JournalRun runJournal(const std::vector<JournalCommand>& commands, const Registry& registry,
                      const JournalHooks& hooks = {});

}  // namespace hexforge::kernel
