#include <iostream>
#include <stdexcept>

#include "commands/commands.hpp"
#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "hexforge/storage/protected_files.hpp"

namespace hexforge::cli {

int runConvert(const ConvertArgs& args) {
  std::error_code ec;
  if (std::filesystem::equivalent(args.input, args.output, ec))
    throw storage::FileError(args.output.string(), 0, "output is the input file; refusing to overwrite an input mesh");
  // Check the output format before the (possibly long) load.
  storage::requireWritableMeshPath(args.output, args.format);
  const storage::ProtectedFile input(args.input);  // whatever name the output reaches it by
  auto loaded = storage::loadMesh(args.input, kernel::BuildPolicy::Strict, args.fromFormat);
  storage::saveMesh(args.output, storage::exportedMesh(loaded), {.overwrite = args.force, .format = args.format});
  for (const auto& note : loaded.notes) std::cerr << "note: " << note << "\n";
  std::cout << "wrote " << args.output.string() << " (" << loaded.mesh.liveVertexCount() << " vertices, "
            << loaded.mesh.liveHexCount() << " hexes";
  if (!loaded.groups.empty()) std::cout << ", " << loaded.groups.size() << (loaded.groups.size() == 1 ? " group" : " groups");
  std::cout << ")\n";
  return 0;
}

}  // namespace hexforge::cli
