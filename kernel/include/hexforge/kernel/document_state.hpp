#pragma once
// Document state beyond the mesh (DESIGN.md): named groups today, target surfaces,
// feature pairings and symmetry settings as they come. One mechanism for all of them:
//  - records: small values under a key ("group/3" → "faces\ninlet"), and
//  - element sets: sets of hex ids, packed faces or vertex ids (a group's members),
// changed only by the RecordEdit/SetEdit entries of deltas (delta.hpp), so every change
// is an event's, exactly revertible, stored and replayed like the mesh's. Features keep
// typed views over their records (groups() below); operators read the state through
// OperatorInput and change it through their Transaction.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/blob.hpp"
#include "hexforge/kernel/delta.hpp"
#include "hexforge/kernel/targets.hpp"

namespace hexforge::kernel {

class Mesh;

enum class GroupKind : std::uint8_t {
  Hexes,     // an element block (material)
  Faces,     // a side set: boundary faces
  Vertices,  // a node set
};
const char* toString(GroupKind kind);  // "hexes", "faces", "vertices"

struct Group {
  SetId id = 0;  // its members are element set `id`; its record is groupRecordKey(id)
  std::string name;
  GroupKind kind = GroupKind::Hexes;
  friend bool operator==(const Group&, const Group&) = default;
};

std::string groupRecordKey(SetId id);  // "group/<id>"

class DocumentState {
 public:
  // ---- records ----
  const std::map<std::string, std::string, std::less<>>& records() const { return records_; }
  std::string_view record(std::string_view key) const;  // "" when absent

  // ---- element sets ----
  bool contains(SetId set, std::uint32_t element) const;
  std::size_t size(SetId set) const;
  std::vector<std::uint32_t> members(SetId set) const;  // ascending
  bool anySets() const { return !sets_.empty(); }

  // ---- groups (the typed view over records "group/<id>") ----
  const std::vector<Group>& groups() const { return groups_; }  // ascending ids
  const Group* group(SetId id) const;
  const Group* findGroup(std::string_view name) const;
  bool hasGroups(GroupKind kind) const;
  SetId nextGroupId() const;  // one past the largest id in use, from 1
  // Members that name something in `mesh`: live hexes, boundary faces of live hexes,
  // live vertices (a removed element leaves its groups; undo brings it back with them).
  std::vector<std::uint32_t> liveMembers(const Group& group, const Mesh& mesh) const;

  // ---- blobs (large payloads the records refer to by digest) ----
  // The blob with this digest that a delta on the way here brought; nullptr when none.
  BlobPtr blob(const BlobDigest& digest) const;
  std::size_t blobCount() const { return blobs_.size(); }

  // ---- targets (the typed view over records "target/<id>") ----
  const std::vector<Target>& targets() const { return targets_; }  // ascending ids
  const Target* target(std::uint32_t id) const;
  const Target* findTarget(std::string_view name) const;
  std::uint32_t nextTargetId() const;  // one past the largest id in use, from 1
  // Feature pairings (records "feature/<id>"), ascending ids.
  const std::vector<FeaturePair>& featurePairs() const { return featurePairs_; }
  std::uint32_t nextFeaturePairId() const;

  // ---- changes ----
  // The delta's records and set edits, in order; DeltaMismatch (state unchanged) when
  // an edit does not fit (a record's `before` is not what is there, an element added
  // twice or removed when absent). The delta's blobs come in first and leave last.
  void apply(const Delta& delta);
  void revert(const Delta& delta);  // exact inverse
  void apply(const RecordEdit& edit);
  void revert(const RecordEdit& edit);
  void apply(const SetEdit& edit);
  void revert(const SetEdit& edit);
  void apply(const BlobRef& blob);   // one more reference
  void revert(const BlobRef& blob);  // one fewer; gone at none

  friend bool operator==(const DocumentState& a, const DocumentState& b) {
    return a.records_ == b.records_ && a.sets_ == b.sets_ && a.blobDigests() == b.blobDigests();
  }

 private:
  void setRecord(const std::string& key, std::string_view expected, const std::string& value);
  void toggle(SetId set, std::uint32_t element, bool add);
  void rebuildGroups();
  void rebuildTargets();
  void rebuildFeaturePairs();
  std::vector<BlobDigest> blobDigests() const;

  struct Bits {
    std::vector<std::uint64_t> words;
    std::size_t count = 0;
    friend bool operator==(const Bits&, const Bits&) = default;
  };
  std::map<std::string, std::string, std::less<>> records_;
  std::map<SetId, Bits> sets_;  // non-empty sets only, so equal states compare equal
  std::vector<Group> groups_;
  struct HeldBlob {
    BlobPtr blob;
    std::size_t references = 0;
    std::shared_ptr<const TriangleSurface> surface;  // decoded once, when a target shows it
  };
  std::map<BlobDigest, HeldBlob> blobs_;
  std::vector<Target> targets_;
  std::vector<FeaturePair> featurePairs_;
};

}  // namespace hexforge::kernel
