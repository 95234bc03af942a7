#include <filesystem>

#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/groups.hpp"
#include "targets/target_operators.hpp"
#include "targets/target_parameters.hpp"

namespace hexforge::operators {

using namespace kernel;

const OperatorDeclaration& TargetAdd::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.target-add",
      .label = "Add target",
      .description = "Reads a triangle surface (OBJ, OFF, STL or PLY) as a target to project the mesh onto. Its "
                     "triangles are stored in the project, so the project needs the file no more; the placement "
                     "parameters align it with the model (scale, then rotate about x, y, z, then translate).",
      .parameters = {{.name = "file",
                      .type = ParamType::String,
                      .defaultValue = std::string(),
                      .help = "the surface file, relative to the journal or the working folder",
                      .fileKind = std::string(kTriangleSurfaceBlobKind)},
                     {.name = "name",
                      .type = ParamType::String,
                      .defaultValue = std::string(),
                      .help = "what to call it (default: the file's name)"},
                     kTranslateParameter, kRotateParameter, kScaleParameter},
  };
  return d;
}

OperatorResult TargetAdd::run(const OperatorInput& input, Transaction& tx) const {
  const std::string& id = declaration().id;
  const std::string file = std::get<std::string>(input.parameters.at("file"));
  if (file.empty()) throw KernelError(id + ": say which surface to add: file=FILE (OBJ, OFF, STL or PLY)");
  const BlobPtr surface = input.file("file");
  if (!surface) throw KernelError(id + ": the surface file '" + file + "' was not read (run it from the CLI, a journal or the GUI)");
  std::string name = std::get<std::string>(input.parameters.at("name"));
  if (name.empty()) {
    std::vector<std::string> taken;
    for (const Target& t : tx.state().targets()) taken.push_back(t.name);
    name = sanitizedGroupName(std::filesystem::path(file).stem().string(), taken);
  }
  try {
    addTarget(tx, name, surface, placementFromParameters(input.parameters));
  } catch (const KernelError& e) {
    throw KernelError(id + ": " + e.what());
  }
  const Target& added = *tx.state().findTarget(name);
  return {"Add target " + name + " (" + std::to_string(added.surface->triangles.size()) + " triangles)"};
}

std::optional<WorkEstimate> TargetAdd::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
