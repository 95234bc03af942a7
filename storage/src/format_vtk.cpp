#include "format_vtk.hpp"

#include "hexforge/kernel/quality.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/vtk.hpp"

namespace hexforge::storage {

namespace {

VtkHexMesh vtkMesh(const GroupedSoup& mesh) {
  VtkHexMesh vtk;
  vtk.points.reserve(mesh.soup.points.size());
  for (const auto& p : mesh.soup.points) vtk.points.push_back({p.x(), p.y(), p.z()});
  vtk.hexes = mesh.soup.hexes;
  CellScalar sj{"scaled_jacobian", {}};
  sj.values.reserve(mesh.soup.hexes.size());
  for (const auto& hex : mesh.soup.hexes) {
    std::array<kernel::Vec3, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = mesh.soup.points[hex[c]];
    sj.values.push_back(kernel::scaledJacobian(corners));
  }
  vtk.cellData.push_back(std::move(sj));
  return vtk;
}

}  // namespace

void writeVtkLegacyGrouped(const std::filesystem::path& path, const GroupedSoup& mesh) {
  writeFileAtomically(path, formatVtkLegacy(vtkMesh(mesh)));
}

void writeVtuGrouped(const std::filesystem::path& path, const GroupedSoup& mesh) {
  writeFileAtomically(path, formatVtu(vtkMesh(mesh)));
}

}  // namespace hexforge::storage
