#include "format_medit.hpp"

#include <cstdint>

#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/medit.hpp"

namespace hexforge::storage {

GroupedSoup readMeditGrouped(const std::filesystem::path& path) {
  MeditMesh file = readMedit(path);
  GroupedSoup out;
  out.soup.points.reserve(file.vertices.size());
  for (const auto& p : file.vertices) out.soup.points.emplace_back(p[0], p[1], p[2]);
  out.soup.hexes = std::move(file.hexes);
  for (const auto& s : file.skippedSections) out.notes.push_back("skipped " + s + ": recomputed from the hexes");
  for (std::int32_t r : file.hexRefs)
    if (r != 0) {
      out.notes.push_back("hexahedron references (material ids) are not kept by Hexforge yet");
      break;
    }
  return out;
}

void writeMeditGrouped(const std::filesystem::path& path, const GroupedSoup& mesh) {
  MeditMesh file;
  file.vertices.reserve(mesh.soup.points.size());
  for (const auto& p : mesh.soup.points) file.vertices.push_back({p.x(), p.y(), p.z()});
  file.vertexRefs.assign(mesh.soup.points.size(), 0);
  file.hexes = mesh.soup.hexes;
  file.hexRefs.assign(mesh.soup.hexes.size(), 0);
  writeFileAtomically(path, formatMedit(file));
}

}  // namespace hexforge::storage
