#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands/commands.hpp"
#include "hexforge/kernel/text.hpp"
#include "hexforge/kernel/journal_replay.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "hexforge/storage/blobs.hpp"
#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "hexforge/storage/project.hpp"
#include "hexforge/storage/protected_files.hpp"
#include "operators_session.hpp"
#include "statistics_report.hpp"

namespace hexforge::cli {

namespace {

namespace fs = std::filesystem;

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

std::string readJournal(const fs::path& path) {
  if (path == "-") return {std::istreambuf_iterator<char>(std::cin), {}};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw storage::FileError(path.string(), 0, "cannot read the journal");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void removeProjectFiles(const fs::path& p) {
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix, ignored);
}

// Writes the project; an existing one (--force) is replaced only once the new one is
// complete and closed, so a failure keeps the old file.
void writeProject(const fs::path& target, kernel::Document& document,
                  const std::vector<std::pair<kernel::EventId, std::string>>& bookmarks) {
  const bool replace = fs::exists(target);
  const fs::path written = replace ? fs::path(target.string() + ".run.hexf") : target;
  if (replace) removeProjectFiles(written);
  auto project = storage::Project::create(written, document);  // refuses an existing file
  try {
    for (const auto& [event, name] : bookmarks) project->setBookmark(event, name);
    project->finish();  // the file alone holds everything, or this throws
    project.reset();
  } catch (...) {
    // Nothing half-finished stays published (a full disk): the file this run made goes,
    // with its side files.
    project.reset();
    removeProjectFiles(written);
    throw;
  }
  if (!replace) return;
  // The old project's WAL must not meet the new file; the new one's (if SQLite kept it
  // on close) travels with it.
  fs::remove(target.string() + "-wal");
  fs::remove(target.string() + "-shm");
  fs::remove(written.string() + "-shm");
  if (fs::exists(written.string() + "-wal")) fs::rename(written.string() + "-wal", target.string() + "-wal");
  fs::rename(written, target);
}

}  // namespace

int runJournalFile(const RunArgs& args) {
  const std::string name = args.journal == "-" ? "<stdin>" : args.journal.string();
  // Paths inside a journal are relative to its folder, so examples run from anywhere.
  const fs::path base = args.journal == "-" ? fs::path(".") : args.journal.parent_path();
  std::vector<fs::path> inputs;
  if (args.journal != "-") inputs.push_back(args.journal);

  // Every output is checked before the run: a long run never ends in "exists".
  auto checkOutput = [&](const fs::path& out) {
    for (const auto& in : inputs)
      if (sameFile(in, out))
        throw storage::FileError(out.string(), 0, "is an input of this run; refusing to overwrite it");
    if (!args.force && fs::exists(out)) throw storage::FileError(out.string(), 0, "exists; use --force to replace it");
  };
  if (!args.project.empty() && args.project.extension() != storage::kProjectExtension)
    throw storage::FileError(args.project.string(), 0, "project files end in .hexf");
  if (!args.exportPath.empty()) storage::requireWritableMeshPath(args.exportPath);

  const OperatorsSession ops;
  std::vector<kernel::JournalCommand> commands;
  try {
    commands = kernel::parseJournal(readJournal(args.journal), ops.registry);
  } catch (const kernel::JournalError& e) {
    throw std::runtime_error(name + ":" + e.what());
  }
  auto resolve = [&](const std::string& p) { return fs::path(p).is_absolute() ? fs::path(p) : base / p; };
  if (!commands.empty() && commands[0].kind == kernel::JournalCommandKind::Import)
    inputs.push_back(resolve(commands[0].path));
  std::vector<std::unique_ptr<storage::ProtectedFile>> guards;  // no export lands on an input
  for (const auto& in : inputs) guards.push_back(std::make_unique<storage::ProtectedFile>(in));
  if (!args.project.empty()) checkOutput(args.project);
  if (!args.exportPath.empty()) checkOutput(args.exportPath);
  for (const auto& c : commands) {
    if (c.kind != kernel::JournalCommandKind::Export) continue;
    try {
      storage::requireWritableMeshPath(resolve(c.path));
      checkOutput(resolve(c.path));
    } catch (const std::exception& e) {
      throw std::runtime_error(name + ":" + kernel::JournalError(c.line, c.column, e.what()).what());
    }
  }

  // Exports are kept until the whole journal has run: a failing line leaves no file.
  std::vector<std::pair<fs::path, storage::GroupedSoup>> exports;
  kernel::JournalHooks hooks;
  hooks.import = [&](const kernel::JournalCommand& c) {
    const fs::path file = resolve(c.path);
    auto loaded = storage::loadMesh(file);
    std::vector<std::string> notes = loaded.notes;
    // The label `hexforge new --from` gives the root, so a replayed project reads the same.
    kernel::Document imported = storage::documentFromFile(std::move(loaded), "Import " + file.filename().string(), &notes);
    for (const auto& note : notes) std::cerr << "note: " << note << "\n";
    return imported;
  };
  hooks.exportState = [&](const kernel::JournalCommand& c, const kernel::Document& doc) {
    exports.emplace_back(resolve(c.path), storage::exportedMesh(doc.mesh(), doc.state()));
  };
  hooks.readFiles = [&](const kernel::JournalCommand& c) {
    std::vector<std::string> notes;
    auto files = storage::readOperatorFiles(c.op->declaration(), c.parameters, base, &notes);
    for (const auto& note : notes) std::cerr << "note: " << note << "\n";
    return files;
  };
  kernel::JournalRun run;
  try {
    run = kernel::runJournal(commands, ops.registry, hooks);
  } catch (const kernel::JournalError& e) {
    throw std::runtime_error(name + ":" + e.what());
  }
  const kernel::Document& doc = *run.document;

  std::vector<std::string> wrote;
  for (const auto& [path, mesh] : exports) {
    storage::saveMesh(path, mesh, {.overwrite = true});  // checked above
    wrote.push_back(path.string());
  }
  if (!args.exportPath.empty()) {
    storage::saveMesh(args.exportPath, storage::exportedMesh(doc.mesh(), doc.state()), {.overwrite = true});
    wrote.push_back(args.exportPath.string());
  }
  if (!args.project.empty()) {
    writeProject(args.project, *run.document, run.bookmarks);  // an existing one: --force, checked above
    wrote.push_back(args.project.string());
  }

  const kernel::Event& head = doc.history().event(doc.head());
  if (args.json) {
    nlohmann::json j{{"journal", name},
                     {"commands", commands.size()},
                     {"events", doc.history().size()},
                     {"head", doc.head()},
                     {"head_label", head.label},
                     {"hexes", doc.mesh().liveHexCount()},
                     {"unchanged", run.unchanged},
                     {"wrote", wrote}};
    if (args.stats) j["statistics"] = statisticsJson(kernel::computeStatistics(doc.mesh()));
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  std::cout << "ran " << name << ": " << commands.size() << " commands, " << doc.history().size()
            << " events, head event " << doc.head() << " (" << kernel::printable(head.label) << ", " << doc.mesh().liveHexCount()
            << " hexes)\n";
  if (run.unchanged) std::cout << "note: " << run.unchanged << " operator lines changed nothing\n";
  for (const auto& w : wrote) std::cout << "wrote " << w << "\n";
  if (args.stats) std::cout << statisticsTable(kernel::computeStatistics(doc.mesh()));
  return 0;
}

}  // namespace hexforge::cli
