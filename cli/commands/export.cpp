#include <iostream>

#include "commands/commands.hpp"
#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "hexforge/storage/project.hpp"

namespace hexforge::cli {

int runExport(const ExportArgs& args) {
  storage::requireWritableMeshPath(args.output, args.format);
  auto opened = storage::Project::openForReading(args.project);
  const kernel::Document& doc = *opened.document;
  storage::saveMesh(args.output, storage::exportedMesh(doc.mesh(), doc.state()), {.overwrite = args.force, .format = args.format});
  std::cout << "wrote " << args.output.string() << " (state of event " << opened.document->head() << ", "
            << opened.document->mesh().liveHexCount() << " hexes)\n";
  return 0;
}

}  // namespace hexforge::cli
