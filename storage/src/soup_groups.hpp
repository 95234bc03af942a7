#pragma once
// Private to storage/: what the group-aware writers and readers (Gmsh, Abaqus) share about
// a GroupedSoup's groups.

#include <cstdint>
#include <string>
#include <vector>

#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage::detail {

// Throws std::invalid_argument naming the group when a member is out of range for its
// kind (hex index, hex*6+face, point index), so a writer never emits a dangling id.
void requireValidGroups(const GroupedSoup& mesh);

// Items (hexes, faces or points) split by the exact set of groups of one kind that holds
// them: formats that tag a container (a Gmsh entity) with several groups need one container
// per such set. Ordered by first member; members ascending.
struct GroupPartition {
  std::vector<std::uint32_t> groups;   // indices into GroupedSoup::groups, ascending
  std::vector<std::uint32_t> members;  // ascending
};
// `everyItem` > 0: items 0..everyItem-1 are all placed, those in no group together (the
// hexes, which must all be written); 0: only items some group of `kind` holds.
std::vector<GroupPartition> partitionByGroups(const GroupedSoup& mesh, FileGroupKind kind,
                                              std::uint64_t everyItem);

// Sorts and removes repeats, as FileGroup::members requires.
void normalizeMembers(std::vector<std::uint32_t>& members);

}  // namespace hexforge::storage::detail
