#include <iostream>

#include "commands/commands.hpp"
#include "hexforge/kernel/text.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "hexforge/storage/project.hpp"
#include "hexforge/storage/file_error.hpp"

namespace hexforge::cli {

int runNew(const NewArgs& args) {
  if (args.project.extension() != storage::kProjectExtension)
    throw storage::FileError(args.project.string(), 0, "project files end in .hexf");
  kernel::Document document = [&] {
    if (args.from.empty()) return kernel::Document::withUnitCube();
    auto loaded = storage::loadMesh(args.from);
    std::vector<std::string> notes = loaded.notes;
    kernel::Document imported =
        storage::documentFromFile(std::move(loaded), "Import " + args.from.filename().string(), &notes);
    for (const auto& note : notes) std::cerr << "note: " << note << "\n";
    return imported;
  }();
  auto project = storage::Project::create(args.project, document);
  project->finish();
  std::cout << "created " << args.project.string() << ": root event 0 (" << kernel::printable(document.history().event(0).label) << ", "
            << document.mesh().liveHexCount() << " hexes)\n";
  return 0;
}

}  // namespace hexforge::cli
