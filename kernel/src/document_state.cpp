#include "hexforge/kernel/document_state.hpp"

#include <algorithm>
#include <bit>
#include <charconv>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::kernel {

namespace {

constexpr std::string_view kGroupPrefix = "group/";

// A group record's value: its kind, a newline, its name (names have no newline).
bool parseGroupValue(std::string_view value, Group& out) {
  const auto nl = value.find('\n');
  if (nl == std::string_view::npos) return false;
  const std::string_view kind = value.substr(0, nl);
  if (kind == "hexes") out.kind = GroupKind::Hexes;
  else if (kind == "faces") out.kind = GroupKind::Faces;
  else if (kind == "vertices") out.kind = GroupKind::Vertices;
  else return false;
  out.name = std::string(value.substr(nl + 1));
  return !out.name.empty();
}

}  // namespace

const char* toString(GroupKind kind) {
  switch (kind) {
    case GroupKind::Hexes: return "hexes";
    case GroupKind::Faces: return "faces";
    case GroupKind::Vertices: return "vertices";
  }
  return "?";
}

std::string groupRecordKey(SetId id) { return std::string(kGroupPrefix) + std::to_string(id); }

std::string_view DocumentState::record(std::string_view key) const {
  const auto it = records_.find(key);
  return it == records_.end() ? std::string_view{} : std::string_view(it->second);
}

bool DocumentState::contains(SetId set, std::uint32_t element) const {
  const auto it = sets_.find(set);
  if (it == sets_.end()) return false;
  const std::size_t word = element / 64;
  return word < it->second.words.size() && ((it->second.words[word] >> (element % 64)) & 1u);
}

std::size_t DocumentState::size(SetId set) const {
  const auto it = sets_.find(set);
  return it == sets_.end() ? 0 : it->second.count;
}

std::vector<std::uint32_t> DocumentState::members(SetId set) const {
  std::vector<std::uint32_t> out;
  const auto it = sets_.find(set);
  if (it == sets_.end()) return out;
  out.reserve(it->second.count);
  const auto& words = it->second.words;
  for (std::size_t w = 0; w < words.size(); ++w)
    for (std::uint64_t bits = words[w]; bits != 0; bits &= bits - 1)
      out.push_back(std::uint32_t(w * 64 + std::size_t(std::countr_zero(bits))));
  return out;
}

const Group* DocumentState::group(SetId id) const {
  const auto it = std::lower_bound(groups_.begin(), groups_.end(), id, [](const Group& g, SetId i) { return g.id < i; });
  return it != groups_.end() && it->id == id ? &*it : nullptr;
}

const Group* DocumentState::findGroup(std::string_view name) const {
  for (const Group& g : groups_)
    if (g.name == name) return &g;
  return nullptr;
}

bool DocumentState::hasGroups(GroupKind kind) const {
  return std::any_of(groups_.begin(), groups_.end(), [&](const Group& g) { return g.kind == kind; });
}

SetId DocumentState::nextGroupId() const { return groups_.empty() ? 1 : groups_.back().id + 1; }

std::vector<std::uint32_t> DocumentState::liveMembers(const Group& group, const Mesh& mesh) const {
  std::vector<std::uint32_t> out = members(group.id);
  std::erase_if(out, [&](std::uint32_t e) {
    switch (group.kind) {
      case GroupKind::Hexes: return !(e < mesh.hexCount() && mesh.isLive(e));
      case GroupKind::Faces: {
        const FaceRef f = unpackFace(e);
        return !(f.hex < mesh.hexCount() && mesh.isLive(f.hex) && mesh.isBoundaryFace(f));
      }
      case GroupKind::Vertices: return !(e < mesh.vertexCount() && mesh.isVertexLive(e));
    }
    return true;
  });
  return out;
}

void DocumentState::rebuildGroups() {
  groups_.clear();
  for (auto it = records_.lower_bound(kGroupPrefix); it != records_.end() && it->first.starts_with(kGroupPrefix); ++it) {
    const std::string_view idText = std::string_view(it->first).substr(kGroupPrefix.size());
    Group g;
    const auto [end, ec] = std::from_chars(idText.data(), idText.data() + idText.size(), g.id);
    if (ec != std::errc() || end != idText.data() + idText.size() || !parseGroupValue(it->second, g)) continue;
    groups_.push_back(std::move(g));
  }
  // The record keys sort as text ("group/10" before "group/9"); the view sorts by id.
  std::sort(groups_.begin(), groups_.end(), [](const Group& a, const Group& b) { return a.id < b.id; });
}

void DocumentState::setRecord(const std::string& key, std::string_view expected, const std::string& value) {
  if (record(key) != expected)
    throw DeltaMismatch("state record '" + key + "' is not what the delta expects before it");
  if (value.empty()) records_.erase(key);
  else records_[key] = value;
  if (key.starts_with(kGroupPrefix)) rebuildGroups();
}

void DocumentState::toggle(SetId set, std::uint32_t element, bool add) {
  if (contains(set, element) == add)
    throw DeltaMismatch("element " + std::to_string(element) + (add ? " is already in" : " is not in") + " set " +
                        std::to_string(set));
  Bits& bits = sets_[set];
  const std::size_t word = element / 64;
  if (word >= bits.words.size()) bits.words.resize(word + 1, 0);
  bits.words[word] ^= std::uint64_t(1) << (element % 64);
  bits.count += add ? 1 : -1;
  // Canonical form (no trailing zero words, no empty sets), so equal states compare equal.
  while (!bits.words.empty() && bits.words.back() == 0) bits.words.pop_back();
  if (bits.count == 0) sets_.erase(set);
}

void DocumentState::apply(const RecordEdit& e) { setRecord(e.key, e.before, e.after); }
void DocumentState::revert(const RecordEdit& e) { setRecord(e.key, e.after, e.before); }
void DocumentState::apply(const SetEdit& e) { toggle(e.set, e.element, e.added); }
void DocumentState::revert(const SetEdit& e) { toggle(e.set, e.element, !e.added); }

void DocumentState::apply(const Delta& d) {
  std::size_t records = 0, sets = 0;
  try {
    for (; records < d.records.size(); ++records) apply(d.records[records]);
    for (; sets < d.setEdits.size(); ++sets) apply(d.setEdits[sets]);
  } catch (...) {
    while (sets > 0) revert(d.setEdits[--sets]);
    while (records > 0) revert(d.records[--records]);
    throw;
  }
}

void DocumentState::revert(const Delta& d) {
  std::size_t sets = d.setEdits.size(), records = d.records.size();
  try {
    for (; sets > 0; --sets) revert(d.setEdits[sets - 1]);
    for (; records > 0; --records) revert(d.records[records - 1]);
  } catch (...) {
    for (; sets < d.setEdits.size(); ++sets) apply(d.setEdits[sets]);
    for (; records < d.records.size(); ++records) apply(d.records[records]);
    throw;
  }
}

}  // namespace hexforge::kernel
