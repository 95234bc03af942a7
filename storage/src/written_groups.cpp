#include "written_groups.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage::detail {

std::vector<std::int64_t> writtenGroupIds(const GroupedSoup& mesh) {
  std::vector<std::int64_t> ids(mesh.groups.size(), 0);
  for (FileGroupKind kind : {FileGroupKind::Hexes, FileGroupKind::Faces, FileGroupKind::Vertices}) {
    std::unordered_set<std::int64_t> used;
    // Kept ids first, so a fresh number never takes one a later group was read with.
    for (std::size_t g = 0; g < mesh.groups.size(); ++g)
      if (mesh.groups[g].kind == kind && mesh.groups[g].fileId != 0 && used.insert(mesh.groups[g].fileId).second)
        ids[g] = mesh.groups[g].fileId;
    std::int64_t next = 1;
    for (std::size_t g = 0; g < mesh.groups.size(); ++g) {
      if (mesh.groups[g].kind != kind || ids[g] != 0) continue;
      while (used.count(next)) ++next;
      ids[g] = next;
      used.insert(next);
    }
  }
  return ids;
}

void checkGroups(const GroupedSoup& mesh, const char* writer) {
  for (const auto& g : mesh.groups) {
    const std::uint64_t limit = g.kind == FileGroupKind::Hexes   ? mesh.soup.hexes.size()
                                : g.kind == FileGroupKind::Faces ? 6 * std::uint64_t{mesh.soup.hexes.size()}
                                                                 : mesh.soup.points.size();
    if (g.name.empty()) throw std::invalid_argument(std::string(writer) + ": a group without a name");
    for (std::size_t i = 0; i < g.members.size(); ++i) {
      if (g.members[i] >= limit)
        throw std::invalid_argument(std::string(writer) + ": group '" + g.name + "' member " +
                                    std::to_string(g.members[i]) + " out of range (" + std::to_string(limit) + ")");
      if (i > 0 && g.members[i] <= g.members[i - 1])
        throw std::invalid_argument(std::string(writer) + ": group '" + g.name + "' members not sorted and unique");
    }
  }
}

std::vector<std::int32_t> hexBlockOf(const GroupedSoup& mesh, const std::string& file, const char* format) {
  std::vector<std::int32_t> block(mesh.soup.hexes.size(), -1);
  for (std::size_t g = 0; g < mesh.groups.size(); ++g) {
    if (mesh.groups[g].kind != FileGroupKind::Hexes) continue;
    for (std::uint32_t h : mesh.groups[g].members) {
      if (block[h] >= 0)
        throw FileError(file, 0,
                        "hex " + std::to_string(h + 1) + " is in two element groups, '" +
                            mesh.groups[static_cast<std::size_t>(block[h])].name + "' and '" + mesh.groups[g].name +
                            "': " + format + " gives each element one block; make the groups disjoint");
      block[h] = static_cast<std::int32_t>(g);
    }
  }
  return block;
}

}  // namespace hexforge::storage::detail
