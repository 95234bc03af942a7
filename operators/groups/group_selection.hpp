#pragma once
// What a selection is as group members: one kind of element (hexes, boundary faces or
// vertices) as the group's elements (hex ids, packed faces, vertex ids).

#include <cstdint>
#include <string>
#include <vector>

#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/parameters.hpp"

namespace hexforge::operators {

struct GroupMembers {
  kernel::GroupKind kind = kernel::GroupKind::Hexes;
  std::vector<std::uint32_t> elements;  // ascending, no repeats
};

// KernelError (naming `operatorId`) when the selection mixes kinds or holds edges.
GroupMembers groupMembers(const kernel::Selection& selection, const std::string& operatorId);

// The group called `name`; KernelError naming what exists when there is none.
const kernel::Group& namedGroup(const kernel::DocumentState& state, const std::string& name, const std::string& operatorId);

// "3 faces", "1 hex", for labels.
std::string countMembers(std::size_t n, kernel::GroupKind kind);

}  // namespace hexforge::operators
