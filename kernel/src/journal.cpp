#include "hexforge/kernel/journal.hpp"

#include "hexforge/kernel/text.hpp"

#include <charconv>
#include <map>

#include "hexforge/kernel/operator_arguments.hpp"
#include "hexforge/kernel/registry.hpp"

namespace hexforge::kernel {

namespace {

struct Word {
  std::string text;    // unquoted
  std::size_t column;  // 1-based, of its first byte
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Splits at blanks outside double quotes; a word starting with '#' starts a comment.
// Inside quotes \" and \\ are the only escapes.
std::vector<Word> splitWords(std::string_view line, std::size_t lineNumber) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    if (isSpace(line[i])) {
      ++i;
      continue;
    }
    if (line[i] == '#') break;
    Word w{"", i + 1};
    while (i < line.size() && !isSpace(line[i])) {
      if (line[i] != '"') {
        w.text += line[i++];
        continue;
      }
      const std::size_t open = i++;
      for (;;) {
        if (i >= line.size()) throw JournalError(lineNumber, open + 1, "unterminated quote");
        if (line[i] == '"') break;
        if (line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == '"' || line[i + 1] == '\\')) ++i;
        w.text += line[i++];
      }
      ++i;
    }
    words.push_back(std::move(w));
  }
  return words;
}

std::optional<EventId> parseEventId(const std::string& text) {
  std::uint64_t v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v >= kNone) return std::nullopt;
  return EventId(v);
}

bool isDigits(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

// Bookmark names are one word that cannot be mistaken for an event id.
void checkName(const Word& w, std::size_t line) {
  if (const auto problem = bookmarkNameProblem(w.text)) throw JournalError(line, w.column, *problem);
}

const std::vector<std::string_view> kKeywords = {"undo", "redo", "checkout", "bookmark", "import", "export"};

bool isKeyword(std::string_view s) {
  for (auto k : kKeywords)
    if (s == k) return true;
  return false;
}

}  // namespace

std::string quoteJournalWord(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_of(" \t\r\n\"\\#") == std::string::npos;
  if (plain) return word;
  std::string out = "\"";
  for (char c : word) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::optional<JournalCommand> parseJournalLine(std::string_view line, std::size_t lineNumber, const Registry& registry) {
  if (const auto nl = line.find('\n'); nl != std::string_view::npos)
    throw JournalError(lineNumber, nl + 1, "a line break inside a line");
  const std::vector<Word> words = splitWords(line, lineNumber);
  if (words.empty()) return std::nullopt;
  JournalCommand c;
  c.line = lineNumber;
  c.column = words[0].column;
  const std::string& verb = words[0].text;
  auto arity = [&](std::size_t least, std::size_t most, const char* usage) {
    if (words.size() - 1 < least)
      throw JournalError(lineNumber, line.size() + 1, std::string("missing argument: ") + usage);
    if (words.size() - 1 > most)
      throw JournalError(lineNumber, words[most + 1].column, std::string("unexpected '") + words[most + 1].text +
                                                                 "': " + usage);
  };
  if (verb == "undo") {
    c.kind = JournalCommandKind::Undo;
    arity(0, 0, "undo takes no arguments");
  } else if (verb == "redo") {
    c.kind = JournalCommandKind::Redo;
    arity(0, 1, "redo [EVENT]");
    if (words.size() == 2) {
      c.event = parseEventId(words[1].text);
      if (!c.event) throw JournalError(lineNumber, words[1].column, "'" + words[1].text + "' is not an event id");
    }
  } else if (verb == "checkout") {
    c.kind = JournalCommandKind::Checkout;
    arity(1, 1, "checkout EVENT or checkout BOOKMARK");
    if (isDigits(words[1].text)) {
      c.event = parseEventId(words[1].text);
      if (!c.event) throw JournalError(lineNumber, words[1].column, "'" + words[1].text + "' is not an event id");
    } else {
      checkName(words[1], lineNumber);
      c.name = words[1].text;
    }
  } else if (verb == "bookmark") {
    c.kind = JournalCommandKind::Bookmark;
    arity(1, 1, "bookmark NAME");
    checkName(words[1], lineNumber);
    c.name = words[1].text;
  } else if (verb == "import" || verb == "export") {
    c.kind = verb == "import" ? JournalCommandKind::Import : JournalCommandKind::Export;
    arity(1, 1, verb == "import" ? "import FILE (a mesh file: .mesh, .msh, .inp, .exo, .vtu, …)" : "export FILE (its extension names the format)");
    if (words[1].text.empty()) throw JournalError(lineNumber, words[1].column, "empty file name");
    c.path = words[1].text;
  } else {
    c.kind = JournalCommandKind::Operator;
    c.op = registry.find(verb);
    if (!c.op) {
      std::string known;
      for (const auto* op : registry.operators()) known += (known.empty() ? "" : ", ") + op->declaration().id;
      throw JournalError(lineNumber, c.column,
                         "unknown command or operator '" + verb + "' (commands: undo, redo, checkout, bookmark, "
                         "import, export; operators: " + (known.empty() ? "none loaded" : known) + ")");
    }
    const OperatorDeclaration& decl = c.op->declaration();
    std::vector<std::string> args;
    for (std::size_t i = 1; i < words.size(); ++i) args.push_back(words[i].text);
    OperatorArguments parsed;
    try {
      parsed = parseOperatorArguments(decl, args);
    } catch (const ArgumentError& e) {
      throw JournalError(lineNumber, words[e.word + 1].column, e.what());
    }
    // Ranges one parameter at a time, so that the error points at its word.
    for (const auto& [name, value] : parsed.parameters) {
      try {
        (void)completeParameters(decl, {{name, value}});
      } catch (const KernelError& e) {
        std::size_t column = c.column;
        for (std::size_t i = 1; i < words.size(); ++i)
          if (words[i].text.starts_with(name + "=")) column = words[i].column;
        throw JournalError(lineNumber, column, e.what());
      }
    }
    c.parameters = completeParameters(decl, parsed.parameters);
    c.selection = std::move(parsed.selection);
  }
  return c;
}

std::vector<JournalCommand> parseJournal(std::string_view text, const Registry& registry) {
  std::vector<JournalCommand> out;
  // Editors on some systems start UTF-8 files with a byte-order mark: it is not a command.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::size_t lineNumber = 0, start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    ++lineNumber;
    const std::string_view line = text.substr(start, end - start);
    // A NUL would cut every message that quotes the line short; invalid UTF-8 would end
    // up in project files and JSON.
    if (const std::size_t nul = line.find('\0'); nul != std::string_view::npos)
      throw JournalError(lineNumber, nul + 1, "a NUL byte: journals are text (is this a binary file?)");
    if (!isValidUtf8(line)) throw JournalError(lineNumber, 1, "the line is not valid UTF-8 text");
    if (auto c = parseJournalLine(text.substr(start, end - start), lineNumber, registry)) {
      if (c->kind == JournalCommandKind::Import && !out.empty())
        throw JournalError(lineNumber, c->column, "import must be the first command (it makes the root)");
      out.push_back(std::move(*c));
    }
    start = end + 1;
  }
  return out;
}

std::string formatOperatorLine(const std::string& operatorId, const OperatorDeclaration* decl,
                               const Parameters& parameters, const Selection& selection) {
  std::string head = operatorId;
  if (decl && operatorId.starts_with("core.") && !isKeyword(operatorId.substr(5))) head = operatorId.substr(5);
  std::vector<std::string> words;
  if (decl) {
    words = formatOperatorArguments(*decl, parameters, selection);
  } else {
    // No declaration, so no defaults to leave out: the selection, then every parameter.
    static const OperatorDeclaration none;
    words = formatOperatorArguments(none, {}, selection);
    for (const auto& [name, value] : parameters) {
      words.push_back(name + "=" + formatParameterValue(value));
    }
  }
  std::string line = head;
  for (const std::string& w : words) {
    // Only a string value can need quotes; quote the value part, keep name= bare.
    const auto eq = w.find('=');
    line += ' ' + w.substr(0, eq + 1) + (w.size() > eq + 1 ? quoteJournalWord(w.substr(eq + 1)) : "\"\"");
  }
  return line;
}

std::string formatEventLine(const Event& event, const Registry& registry) {
  const Operator* op = registry.find(event.operatorId);
  return formatOperatorLine(event.operatorId, op ? &op->declaration() : nullptr, event.parameters, event.selection);
}

std::string formatJournal(const History& history, const Registry& registry, const JournalOptions& options) {
  // No counts or times in the header: printing a replay gives the same text.
  std::string out = options.allBranches ? "# hexforge journal: every branch (docs/journal.md)\n"
                                        : "# hexforge journal: root to head (docs/journal.md)\n";
  if (history.empty()) return out;
  out += "# root: " + history.event(0).label + "\n";
  if (!options.rootLine.empty()) out += options.rootLine + "\n";
  std::multimap<EventId, const std::string*> names;  // a GUI project may have many
  for (const auto& [event, name] : options.bookmarks) names.emplace(event, &name);
  auto bookmarksOf = [&](EventId e) {
    for (auto [it, end] = names.equal_range(e); it != end; ++it) out += "bookmark " + quoteJournalWord(*it->second) + "\n";
  };
  bookmarksOf(0);
  auto emit = [&](EventId e) {
    const Event& ev = history.event(e);
    out += formatEventLine(ev, registry) + "\n";
    bookmarksOf(e);
  };
  if (!options.allBranches) {
    const auto path = history.pathFromRoot(history.head());
    for (std::size_t i = 1; i < path.size(); ++i) emit(path[i]);
    return out;
  }
  EventId at = 0;
  for (EventId e = 1; e < history.size(); ++e) {
    if (history.event(e).parent != at) out += "checkout " + std::to_string(history.event(e).parent) + "\n";
    emit(e);
    at = e;
  }
  if (at != history.head()) out += "checkout " + std::to_string(history.head()) + "\n";
  return out;
}

std::string journalRootLine(const Event& root) {
  const std::string prefix = "Import ";
  if (root.label.starts_with(prefix)) return "import " + quoteJournalWord(root.label.substr(prefix.size()));
  return "";
}

std::optional<std::string> bookmarkNameProblem(std::string_view name) {
  if (name.empty()) return "empty bookmark name";
  if (isDigits(std::string(name)))
    return "a bookmark name cannot be a number ('" + std::string(name) + "'): it would read as an event id";
  return std::nullopt;
}

}  // namespace hexforge::kernel
