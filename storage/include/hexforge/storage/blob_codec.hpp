#pragma once
// Binary encodings of the BLOB columns of a project file (docs/projects.md, "Blobs").
//
// Every blob starts with a format byte (1 for all of them today), then little-endian
// fields: LEB128 varints for counts and ids (ids of a list zig-zag delta-coded against
// the previous one, so runs of nearby ids take a byte each), raw 8-byte IEEE doubles
// (bit-exact, -0.0 and NaN payloads included), and bitsets for liveness flags.
//
// Blobs come from untrusted files. Decoders check every count against the bytes left
// before allocating, never read past the end, refuse overlong varints, non-zero padding
// bits and trailing bytes, and throw BlobError naming the blob and the problem; each
// accepted blob therefore has exactly one encoding, and encode(decode(b)) == b.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hexforge/kernel/dag.hpp"
#include "hexforge/kernel/delta.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/state_arrays.hpp"

namespace hexforge::storage {

// A blob that cannot be decoded; what() reads e.g.
// "delta blob: born hex count 4294967295 exceeds remaining 12 bytes".
class BlobError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint8_t kBlobFormat = 1;
// A delta with document state edits (groups): the mesh part, then its records and set
// edits. Deltas without any keep format 1, byte for byte as earlier releases wrote them.
inline constexpr std::uint8_t kDeltaWithStateFormat = 2;
// A delta that also brings blobs (a target's triangles): format 2's parts, then each
// blob's digest and kind. The bytes are the project's `blobs` rows, found by `lookup`.
inline constexpr std::uint8_t kDeltaWithBlobsFormat = 3;

// A delta without its DAG operations (those are rows of dag_operations): decodeDelta
// returns it with `operations` empty. Throws std::invalid_argument for a malformed
// delta (bornLive and bornHexes of different lengths).
std::string encodeDelta(const kernel::Delta& delta);
// A format-3 delta needs `lookup` to find its blobs (BlobError without, or for a digest
// it does not know).
kernel::Delta decodeDelta(std::string_view blob, const kernel::BlobLookup& lookup = {});

// Hex id lists (the inputs and outputs of a DAG operation).
std::string encodeIds(const std::vector<kernel::HexId>& ids);
std::vector<kernel::HexId> decodeIds(std::string_view blob);

// Checkpoints: the mesh state (every vertex position, every hex ever created with its
// vertices and liveness) and the DAG state (its operations with their events).
std::string encodeMeshCheckpoint(const kernel::Mesh& mesh);
// The state's plain arrays (what opening replays the path's deltas onto).
kernel::StateArrays decodeStateArrays(std::string_view blob);
// Builds the adjacency in bulk (Mesh::fromState); a state the kernel refuses is a
// BlobError too.
kernel::Mesh decodeMeshCheckpoint(std::string_view blob);

using DagOperations = std::vector<std::pair<kernel::EventId, kernel::DagOperation>>;
std::string encodeDagCheckpoint(const kernel::Dag& dag);
DagOperations decodeDagOperations(std::string_view blob);
// decodeDagOperations + Dag::rebuild for a mesh of `hexCount` hexes.
kernel::Dag decodeDagCheckpoint(std::string_view blob, std::size_t hexCount);

}  // namespace hexforge::storage
