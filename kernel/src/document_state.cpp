#include "hexforge/kernel/document_state.hpp"

#include <algorithm>
#include <bit>
#include <charconv>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::kernel {

namespace {

constexpr std::string_view kGroupPrefix = "group/";
constexpr std::string_view kTargetPrefix = "target/";
constexpr std::string_view kFeaturePrefix = "feature/";

bool parseId(std::string_view text, std::uint32_t& id) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

// A target record's value (targetRecordValue): name, digest, 12 numbers.
bool parseTargetValue(std::string_view value, Target& out) {
  const auto nl1 = value.find('\n');
  if (nl1 == std::string_view::npos || nl1 == 0) return false;
  const auto nl2 = value.find('\n', nl1 + 1);
  if (nl2 == std::string_view::npos) return false;
  out.name = std::string(value.substr(0, nl1));
  if (!parseDigest(value.substr(nl1 + 1, nl2 - nl1 - 1), out.surfaceDigest)) return false;
  const char* p = value.data() + nl2 + 1;
  const char* end = value.data() + value.size();
  for (std::size_t i = 0; i < 12; ++i) {
    if (i > 0) {
      if (p == end || *p != ' ') return false;
      ++p;
    }
    const auto [next, ec] = std::from_chars(p, end, out.placement.rows[i]);
    if (ec != std::errc()) return false;
    p = next;
  }
  return p == end;
}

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
  const bool target = key.starts_with(kTargetPrefix);
  if (target && !value.empty()) {
    // Checked before anything changes: a target names its triangles, which must be here.
    Target t;
    std::uint32_t id = 0;
    if (!parseId(std::string_view(key).substr(kTargetPrefix.size()), id) || !parseTargetValue(value, t))
      throw DeltaMismatch("state record '" + key + "' is not a target record");
    if (!blobs_.contains(t.surfaceDigest))
      throw DeltaMismatch("target record '" + key + "' refers to triangles (" + toHex(t.surfaceDigest) +
                          ") no delta on the way here brought");
  }
  if (value.empty()) records_.erase(key);
  else records_[key] = value;
  if (key.starts_with(kGroupPrefix)) rebuildGroups();
  if (target) rebuildTargets();
  if (key.starts_with(kFeaturePrefix)) rebuildFeaturePairs();
}

std::uint32_t DocumentState::nextFeaturePairId() const {
  return featurePairs_.empty() ? 1 : featurePairs_.back().id + 1;
}

void DocumentState::rebuildFeaturePairs() {
  featurePairs_.clear();
  for (auto it = records_.lower_bound(kFeaturePrefix); it != records_.end() && it->first.starts_with(kFeaturePrefix);
       ++it) {
    FeaturePair f;
    if (!parseId(std::string_view(it->first).substr(kFeaturePrefix.size()), f.id)) continue;
    // target \n curve \n angle
    const std::string_view v = it->second;
    const auto nl1 = v.find('\n'), nl2 = v.rfind('\n');
    if (nl1 == std::string_view::npos || nl2 == nl1) continue;
    f.target = std::string(v.substr(0, nl1));
    const std::string_view curve = v.substr(nl1 + 1, nl2 - nl1 - 1), angle = v.substr(nl2 + 1);
    if (!parseId(curve, f.curve)) continue;
    if (std::from_chars(angle.data(), angle.data() + angle.size(), f.angle).ec != std::errc()) continue;
    featurePairs_.push_back(std::move(f));
  }
  std::sort(featurePairs_.begin(), featurePairs_.end(),
            [](const FeaturePair& a, const FeaturePair& b) { return a.id < b.id; });
}

BlobPtr DocumentState::blob(const BlobDigest& digest) const {
  const auto it = blobs_.find(digest);
  return it == blobs_.end() ? nullptr : it->second.blob;
}

const Target* DocumentState::target(std::uint32_t id) const {
  const auto it = std::lower_bound(targets_.begin(), targets_.end(), id,
                                   [](const Target& t, std::uint32_t i) { return t.id < i; });
  return it != targets_.end() && it->id == id ? &*it : nullptr;
}

const Target* DocumentState::findTarget(std::string_view name) const {
  for (const Target& t : targets_)
    if (t.name == name) return &t;
  return nullptr;
}

std::uint32_t DocumentState::nextTargetId() const { return targets_.empty() ? 1 : targets_.back().id + 1; }

void DocumentState::rebuildTargets() {
  targets_.clear();
  for (auto it = records_.lower_bound(kTargetPrefix); it != records_.end() && it->first.starts_with(kTargetPrefix);
       ++it) {
    Target t;
    if (!parseId(std::string_view(it->first).substr(kTargetPrefix.size()), t.id) || !parseTargetValue(it->second, t))
      continue;  // setRecord admits only well-formed ones
    HeldBlob& held = blobs_.at(t.surfaceDigest);
    if (!held.surface) held.surface = std::make_shared<const TriangleSurface>(decodeTriangleSurface(held.blob->bytes));
    t.surface = held.surface;
    targets_.push_back(std::move(t));
  }
  std::sort(targets_.begin(), targets_.end(), [](const Target& a, const Target& b) { return a.id < b.id; });
}

void DocumentState::apply(const BlobRef& ref) {
  HeldBlob& held = blobs_[ref.digest()];
  if (!held.blob) held.blob = ref.blob;
  ++held.references;
}

void DocumentState::revert(const BlobRef& ref) {
  const auto it = blobs_.find(ref.digest());
  if (it == blobs_.end()) throw DeltaMismatch("blob " + toHex(ref.digest()) + " is not in the state");
  if (it->second.references == 1) {
    for (const Target& t : targets_)
      if (t.surfaceDigest == ref.digest())
        throw DeltaMismatch("blob " + toHex(ref.digest()) + " is still shown by target '" + t.name + "'");
    blobs_.erase(it);
  } else {
    --it->second.references;
  }
}

std::vector<BlobDigest> DocumentState::blobDigests() const {
  std::vector<BlobDigest> out;
  out.reserve(blobs_.size());
  for (const auto& [digest, held] : blobs_) out.push_back(digest);
  return out;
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
  std::size_t blobs = 0, records = 0, sets = 0;
  try {
    for (; blobs < d.blobs.size(); ++blobs) apply(d.blobs[blobs]);
    for (; records < d.records.size(); ++records) apply(d.records[records]);
    for (; sets < d.setEdits.size(); ++sets) apply(d.setEdits[sets]);
  } catch (...) {
    while (sets > 0) revert(d.setEdits[--sets]);
    while (records > 0) revert(d.records[--records]);
    while (blobs > 0) revert(d.blobs[--blobs]);
    throw;
  }
}

void DocumentState::revert(const Delta& d) {
  std::size_t sets = d.setEdits.size(), records = d.records.size(), blobs = d.blobs.size();
  try {
    for (; sets > 0; --sets) revert(d.setEdits[sets - 1]);
    for (; records > 0; --records) revert(d.records[records - 1]);
    for (; blobs > 0; --blobs) revert(d.blobs[blobs - 1]);
  } catch (...) {
    for (; blobs < d.blobs.size(); ++blobs) apply(d.blobs[blobs]);
    for (; sets < d.setEdits.size(); ++sets) apply(d.setEdits[sets]);
    for (; records < d.records.size(); ++records) apply(d.records[records]);
    throw;
  }
}

}  // namespace hexforge::kernel
