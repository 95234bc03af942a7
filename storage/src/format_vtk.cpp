#include "format_vtk.hpp"

#include <set>

#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/vtk.hpp"
#include "written_groups.hpp"

namespace hexforge::storage {

namespace {

// Groups are arrays named after them: two arrays of one name would read back as neither.
VtkHexMesh checkedVtkMesh(const std::filesystem::path& path, const GroupedSoup& mesh) {
  detail::checkGroups(mesh, "VTK export");
  std::set<std::string> cellNames = {"scaled_jacobian"}, pointNames;
  for (const auto& g : mesh.groups) {
    auto& names = g.kind == FileGroupKind::Vertices ? pointNames : cellNames;
    if (!names.insert(g.name).second)
      throw FileError(path.string(), 0,
                      "two " + std::string(g.kind == FileGroupKind::Vertices ? "point" : "cell") + " arrays would be named '" +
                          g.name + "' (VTK writes each group as an array named after it): rename the group");
  }
  return vtkHexMesh(mesh);
}

}  // namespace

GroupedSoup readVtkLegacyGrouped(const std::filesystem::path& path) { return readVtkLegacy(path); }
GroupedSoup readVtuGrouped(const std::filesystem::path& path) { return readVtu(path); }

void writeVtkLegacyGrouped(const std::filesystem::path& path, const GroupedSoup& mesh) {
  writeFileAtomically(path, formatVtkLegacy(checkedVtkMesh(path, mesh)));
}

void writeVtuGrouped(const std::filesystem::path& path, const GroupedSoup& mesh) {
  writeFileAtomically(path, formatVtu(checkedVtkMesh(path, mesh)));
}

}  // namespace hexforge::storage
