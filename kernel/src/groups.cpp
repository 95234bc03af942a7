#include "hexforge/kernel/groups.hpp"

#include <algorithm>

#include "hexforge/kernel/errors.hpp"

namespace hexforge::kernel {

namespace {

constexpr std::size_t kMaxNameLength = 64;

bool nameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
}
bool firstNameChar(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

std::string groupValue(GroupKind kind, std::string_view name) { return std::string(toString(kind)) + "\n" + std::string(name); }

const Group& existing(const Transaction& tx, SetId id) {
  const Group* g = tx.state().group(id);
  if (!g) throw KernelError("there is no group " + std::to_string(id));
  return *g;
}

void requireFreeName(const Transaction& tx, std::string_view name) {
  if (const std::string problem = groupNameProblem(name); !problem.empty()) throw KernelError(problem);
  if (const Group* other = tx.state().findGroup(name))
    throw KernelError("a group named '" + std::string(name) + "' exists already (" + toString(other->kind) +
                      "); pick another name, or add to that group");
}

}  // namespace

std::string groupNameProblem(std::string_view name) { return stateNameProblem("group", name); }

std::string stateNameProblem(std::string_view what, std::string_view name) {
  const std::string w(what);
  if (name.empty()) return "a " + w + " needs a name";
  if (name.size() > kMaxNameLength)
    return w + " name '" + std::string(name.substr(0, 20)) + "…' is longer than " + std::to_string(kMaxNameLength) +
           " characters";
  if (!firstNameChar(name.front()) || !std::all_of(name.begin(), name.end(), nameChar))
    return w + " name '" + std::string(name) +
           "' is not one every solver format can carry: use letters, digits, '_', '-' and '.', starting with a "
           "letter or '_'";
  return {};
}

std::string sanitizedGroupName(std::string_view text, const std::vector<std::string>& taken) {
  std::string base;
  for (char c : text) base += nameChar(c) ? c : '_';
  if (base.empty() || !firstNameChar(base.front())) base.insert(0, "g_");
  if (base.size() > kMaxNameLength - 8) base.resize(kMaxNameLength - 8);
  std::string name = base;
  for (int n = 2; std::find(taken.begin(), taken.end(), name) != taken.end(); ++n) name = base + "_" + std::to_string(n);
  return name;
}

SetId createGroup(Transaction& tx, std::string_view name, GroupKind kind) {
  requireFreeName(tx, name);
  const SetId id = tx.state().nextGroupId();
  tx.setRecord(groupRecordKey(id), groupValue(kind, name));
  return id;
}

void renameGroup(Transaction& tx, SetId id, std::string_view newName) {
  const Group& g = existing(tx, id);
  if (g.name == newName) return;
  requireFreeName(tx, newName);
  tx.setRecord(groupRecordKey(id), groupValue(g.kind, newName));
}

void deleteGroup(Transaction& tx, SetId id) {
  existing(tx, id);
  for (std::uint32_t e : tx.state().members(id)) tx.removeFromSet(id, e);
  tx.setRecord(groupRecordKey(id), "");
}

std::uint32_t groupElement(FaceRef face) { return packFace(face.hex, face.face); }

}  // namespace hexforge::kernel
