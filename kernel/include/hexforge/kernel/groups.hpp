#pragma once
// Named groups (element blocks, side sets, node sets) as document state: how a
// transaction makes and edits them. The state itself and its typed view are in
// document_state.hpp; how groups follow the mesh through edits, in docs/groups.md.

#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/transaction.hpp"

namespace hexforge::kernel {

// Group names are what every solver format can carry: 1 to 64 characters, letters,
// digits, '_', '-' and '.', starting with a letter or '_'. Empty when `name` is fine,
// else why not.
std::string groupNameProblem(std::string_view name);
// The same rules for other named state (targets), `what` naming it in the message.
std::string stateNameProblem(std::string_view what, std::string_view name);
// A valid name made from any text (a file's physical name "Inlet 2" → "Inlet_2"), not
// among `taken`.
std::string sanitizedGroupName(std::string_view text, const std::vector<std::string>& taken);

// KernelError (naming the problem) for a bad or taken name.
SetId createGroup(Transaction& tx, std::string_view name, GroupKind kind);
void renameGroup(Transaction& tx, SetId group, std::string_view newName);
// Its members leave it, then it is gone.
void deleteGroup(Transaction& tx, SetId group);

// The element a selection entry is in a group of `kind`: hex ids, packed faces, vertex ids.
std::uint32_t groupElement(FaceRef face);

}  // namespace hexforge::kernel
