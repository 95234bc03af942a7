#include "hexforge/kernel/journal_replay.hpp"

#include <algorithm>

#include "hexforge/kernel/registry.hpp"

namespace hexforge::kernel {

namespace {

EventId resolveTarget(const JournalCommand& c, const JournalRun& run) {
  if (c.event) {
    if (!run.document->history().contains(*c.event))
      throw KernelError("no event " + std::to_string(*c.event) + " (the journal has made events 0.." +
                        std::to_string(run.document->history().size() - 1) + " so far)");
    return *c.event;
  }
  for (const auto& [event, name] : run.bookmarks)
    if (name == c.name) return event;
  throw KernelError("no bookmark '" + c.name + "' (bookmark NAME names the head state first)");
}

void runOne(const JournalCommand& c, const Registry& registry, const JournalHooks& hooks, JournalRun& run) {
  Document& doc = *run.document;
  switch (c.kind) {
    case JournalCommandKind::Operator: {
      ApplyOptions options{.plugin = registry.pluginOf(*c.op)};
      if (!namedFiles(c.op->declaration(), c.parameters).empty()) {
        if (!hooks.readFiles) throw KernelError("this line reads a file, which is not available here");
        options.files = hooks.readFiles(c);
      }
      const auto result = doc.apply(*c.op, c.parameters, c.selection, options);
      if (result.event == kNone) ++run.unchanged;
      return;
    }
    case JournalCommandKind::Undo:
      doc.undo();
      return;
    case JournalCommandKind::Redo:
      if (c.event) doc.redo(*c.event);
      else doc.redo();
      return;
    case JournalCommandKind::Checkout:
      doc.checkout(resolveTarget(c, run));
      return;
    case JournalCommandKind::Bookmark: {
      auto it = std::find_if(run.bookmarks.begin(), run.bookmarks.end(), [&](auto& b) { return b.second == c.name; });
      if (it != run.bookmarks.end()) run.bookmarks.erase(it);
      run.bookmarks.emplace_back(doc.head(), c.name);
      return;
    }
    case JournalCommandKind::Import:
      throw KernelError("import must be the first command (it makes the root)");
    case JournalCommandKind::Export:
      if (!hooks.exportState) throw KernelError("export is not available here");
      hooks.exportState(c, doc);
      return;
  }
}

}  // namespace

JournalRun runJournal(const std::vector<JournalCommand>& commands, const Registry& registry, const JournalHooks& hooks) {
  JournalRun run;
  std::size_t first = 0;
  try {
    if (!commands.empty() && commands[0].kind == JournalCommandKind::Import) {
      if (!hooks.import) throw KernelError("import is not available here");
      run.document = std::make_unique<Document>(hooks.import(commands[0]));
      first = 1;
    } else {
      run.document = std::make_unique<Document>(Document::withUnitCube());
    }
  } catch (const JournalError&) {
    throw;
  } catch (const std::exception& e) {
    throw JournalError(commands[0].line, commands[0].column, e.what());
  }
  for (std::size_t i = first; i < commands.size(); ++i) {
    try {
      runOne(commands[i], registry, hooks, run);
    } catch (const JournalError&) {
      throw;
    } catch (const std::exception& e) {
      throw JournalError(commands[i].line, commands[i].column, e.what());
    }
  }
  return run;
}

}  // namespace hexforge::kernel
