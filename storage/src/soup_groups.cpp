#include "soup_groups.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

namespace hexforge::storage::detail {

void requireValidGroups(const GroupedSoup& mesh) {
  for (const FileGroup& g : mesh.groups) {
    std::uint64_t limit = 0;
    switch (g.kind) {
      case FileGroupKind::Hexes: limit = mesh.soup.hexes.size(); break;
      case FileGroupKind::Faces: limit = std::uint64_t{mesh.soup.hexes.size()} * 6; break;
      case FileGroupKind::Vertices: limit = mesh.soup.points.size(); break;
    }
    for (std::uint32_t m : g.members)
      if (m >= limit)
        throw std::invalid_argument("group '" + g.name + "' (" + toString(g.kind) + ") has member " +
                                    std::to_string(m) + ", out of range 0.." +
                                    (limit == 0 ? std::string("(none)") : std::to_string(limit - 1)));
  }
}

std::vector<GroupPartition> partitionByGroups(const GroupedSoup& mesh, FileGroupKind kind,
                                              std::uint64_t everyItem) {
  // (item, group) pairs sorted by item give each item's group set in one walk.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t g = 0; g < mesh.groups.size(); ++g)
    if (mesh.groups[g].kind == kind)
      for (std::uint32_t m : mesh.groups[g].members) pairs.emplace_back(m, g);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  std::vector<GroupPartition> parts;
  std::map<std::vector<std::uint32_t>, std::size_t> partOf;
  auto place = [&](std::uint32_t item, std::vector<std::uint32_t>&& groups) {
    auto [it, fresh] = partOf.try_emplace(groups, parts.size());
    if (fresh) parts.push_back({.groups = std::move(groups), .members = {}});
    parts[it->second].members.push_back(item);
  };
  std::size_t i = 0;
  if (everyItem > 0) {
    for (std::uint64_t item = 0; item < everyItem; ++item) {
      std::vector<std::uint32_t> groups;
      for (; i < pairs.size() && pairs[i].first == item; ++i) groups.push_back(pairs[i].second);
      place(static_cast<std::uint32_t>(item), std::move(groups));
    }
  } else {
    while (i < pairs.size()) {
      const std::uint32_t item = pairs[i].first;
      std::vector<std::uint32_t> groups;
      for (; i < pairs.size() && pairs[i].first == item; ++i) groups.push_back(pairs[i].second);
      place(item, std::move(groups));
    }
  }
  return parts;
}

void normalizeMembers(std::vector<std::uint32_t>& members) {
  std::sort(members.begin(), members.end());
  members.erase(std::unique(members.begin(), members.end()), members.end());
}

}  // namespace hexforge::storage::detail
