#include "hexforge/storage/blob_codec.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "byte_stream.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/hex_soup.hpp"

namespace hexforge::storage {

using detail::ByteReader;
using detail::ByteWriter;
using kernel::HexId;
using kernel::HexVertices;
using kernel::Vec3;
using kernel::VertexId;

namespace {

void writeVec(ByteWriter& w, const Vec3& p) {
  w.real(p.x());
  w.real(p.y());
  w.real(p.z());
}

Vec3 readVec(ByteReader& r, const char* field) {
  const double x = r.real(field);
  const double y = r.real(field);
  const double z = r.real(field);
  return Vec3(x, y, z);
}

void readFormat(ByteReader& r) {
  const std::uint8_t format = r.byte("format");
  if (format != kBlobFormat)
    r.fail("unknown format " + std::to_string(format) + " (this build reads format " + std::to_string(kBlobFormat) + ")");
}

// Flags as a bitset, least significant bit first; the padding bits of the last byte
// are zero, so the encoding is unique.
void writeFlags(ByteWriter& w, const std::vector<std::uint8_t>& flags) {
  for (std::size_t i = 0; i < flags.size(); i += 8) {
    std::uint8_t b = 0;
    for (std::size_t k = 0; k < 8 && i + k < flags.size(); ++k)
      if (flags[i + k]) b |= std::uint8_t(1u << k);
    w.byte(b);
  }
}

std::vector<std::uint8_t> readFlags(ByteReader& r, std::size_t n, const char* field) {
  const std::string_view bits = r.bytes((n + 7) / 8, field);
  std::vector<std::uint8_t> flags(n);
  for (std::size_t i = 0; i < n; ++i) flags[i] = (std::uint8_t(bits[i / 8]) >> (i % 8)) & 1u;
  if (n % 8 != 0 && (std::uint8_t(bits.back()) >> (n % 8)) != 0)
    r.fail(std::string(field) + ": padding bits of the last byte are not zero");
  return flags;
}

void writeIdList(ByteWriter& w, const std::vector<std::uint32_t>& ids) {
  w.varint(ids.size());
  std::int64_t previous = 0;
  for (std::uint32_t id : ids) {
    w.step(std::int64_t(id) - previous);
    previous = id;
  }
}

std::vector<std::uint32_t> readIdList(ByteReader& r, const char* field) {
  const std::size_t n = r.count(field, 1);
  std::vector<std::uint32_t> ids(n);
  std::int64_t previous = 0;
  for (auto& id : ids) id = r.id(field, previous);
  return ids;
}

void writeHexes(ByteWriter& w, const std::vector<HexVertices>& hexes, std::int64_t base) {
  std::int64_t previous = base;
  for (const auto& hv : hexes)
    for (VertexId v : hv) {
      w.step(std::int64_t(v) - previous);
      previous = v;
    }
}

// Each hex takes at least 8 bytes (one per vertex id) plus its liveness bit.
constexpr std::size_t kMinHexBytes = 8;

std::vector<HexVertices> readHexes(ByteReader& r, std::size_t n, std::int64_t base, const char* field) {
  std::vector<HexVertices> hexes(n);
  std::int64_t previous = base;
  for (auto& hv : hexes)
    for (auto& v : hv) v = r.id(field, previous);
  return hexes;
}

void requireIdRange(ByteReader& r, std::uint64_t first, std::size_t count, std::uint64_t limit, const char* what) {
  if (first + count > limit)
    r.fail(std::string(what) + " ids " + std::to_string(first) + ".." + std::to_string(first + count) +
           " exceed the id range (" + std::to_string(limit) + ")");
}

void writeText(ByteWriter& w, const std::string& s) {
  w.varint(s.size());
  w.bytes(s);
}

std::string readText(ByteReader& r, const char* field) {
  const std::size_t n = r.count(field, 1);
  return std::string(r.bytes(n, field));
}

void writeStateEdits(ByteWriter& w, const kernel::Delta& d) {
  w.varint(d.records.size());
  for (const auto& e : d.records) {
    writeText(w, e.key);
    writeText(w, e.before);
    writeText(w, e.after);
  }
  w.varint(d.setEdits.size());
  std::int64_t previous = 0;
  for (const auto& e : d.setEdits) {
    w.varint(e.set);
    w.step(std::int64_t(e.element) - previous);
    previous = e.element;
    w.byte(e.added ? 1 : 0);
  }
}

void readStateEdits(ByteReader& r, kernel::Delta& d) {
  const std::size_t records = r.count("state record", 3);
  d.records.resize(records);
  for (auto& e : d.records) {
    e.key = readText(r, "state record key");
    e.before = readText(r, "state record value");
    e.after = readText(r, "state record value");
    if (e.key.empty()) r.fail("state record with an empty key");
  }
  const std::size_t sets = r.count("set edit", 3);
  d.setEdits.resize(sets);
  std::int64_t previous = 0;
  for (auto& e : d.setEdits) {
    e.set = r.u32("set edit");
    e.element = r.id("set edit", previous);
    const std::uint8_t added = r.byte("set edit");
    if (added > 1) r.fail("set edit: flag " + std::to_string(added) + " is neither 0 nor 1");
    e.added = added == 1;
  }
}

// The blobs a delta brings, by digest and kind; their bytes are rows of the project's
// `blobs` table (stored once however many deltas refer to them).
void writeBlobRefs(ByteWriter& w, const kernel::Delta& d) {
  w.varint(d.blobs.size());
  for (const auto& ref : d.blobs) {
    w.bytes(std::string_view(reinterpret_cast<const char*>(ref.digest().data()), ref.digest().size()));
    writeText(w, ref.blob->kind);
  }
}

void readBlobRefs(ByteReader& r, kernel::Delta& d, const kernel::BlobLookup& lookup) {
  const std::size_t n = r.count("blob reference", 33);
  if (n == 0) r.fail("an empty blob section (written only when there are blobs)");
  if (!lookup) r.fail("refers to stored blobs (a target's triangles), but none are available here");
  for (std::size_t i = 0; i < n; ++i) {
    kernel::BlobDigest digest{};
    const std::string_view raw = r.bytes(digest.size(), "blob reference");
    std::copy(raw.begin(), raw.end(), digest.begin());
    const std::string kind = readText(r, "blob kind");
    kernel::BlobPtr blob = lookup(digest);
    if (!blob) r.fail("refers to blob " + kernel::toHex(digest) + ", which the project does not hold");
    if (blob->kind != kind)
      r.fail("refers to blob " + kernel::toHex(digest) + " as '" + kind + "', but it holds '" + blob->kind + "'");
    for (const auto& earlier : d.blobs)
      if (earlier.digest() == digest) r.fail("names blob " + kernel::toHex(digest) + " twice");
    d.blobs.push_back({.blob = std::move(blob)});
  }
}

}  // namespace

// ---- delta ------------------------------------------------------------------------

std::string encodeDelta(const kernel::Delta& d) {
  if (d.bornLive.size() != d.bornHexes.size())
    throw std::invalid_argument("encodeDelta: " + std::to_string(d.bornHexes.size()) + " born hexes but " +
                                std::to_string(d.bornLive.size()) + " liveness flags");
  ByteWriter w(16 + 24 * d.addedVertices.size() + 50 * d.moves.size() + 2 * d.killedHexes.size() +
               12 * d.bornHexes.size());
  // Format 2 says a state section follows the mesh part, format 3 that blob references
  // follow that: a truncated blob cannot pass for a delta without them.
  w.byte(!d.blobs.empty() ? kDeltaWithBlobsFormat : d.changesState() ? kDeltaWithStateFormat : kBlobFormat);
  w.varint(d.firstVertex);
  w.varint(d.addedVertices.size());
  for (const auto& p : d.addedVertices) writeVec(w, p);
  w.varint(d.moves.size());
  std::int64_t previous = 0;
  for (const auto& m : d.moves) {
    w.step(std::int64_t(m.vertex) - previous);
    previous = m.vertex;
    writeVec(w, m.from);
    writeVec(w, m.to);
  }
  writeIdList(w, d.killedHexes);
  w.varint(d.firstHex);
  w.varint(d.bornHexes.size());
  // New hexes mostly use the vertices just added: start the id steps there.
  writeHexes(w, d.bornHexes, d.firstVertex);
  writeFlags(w, d.bornLive);
  // The state beyond the mesh follows only when there is some, so deltas of mesh edits
  // read and write as they always did.
  if (d.changesState()) writeStateEdits(w, d);
  if (!d.blobs.empty()) writeBlobRefs(w, d);
  return w.take();
}

kernel::Delta decodeDelta(std::string_view blob, const kernel::BlobLookup& lookup) {
  ByteReader r(blob, "delta blob");
  const std::uint8_t format = r.byte("format");
  if (format != kBlobFormat && format != kDeltaWithStateFormat && format != kDeltaWithBlobsFormat)
    r.fail("unknown format " + std::to_string(format) + " (this build reads formats " + std::to_string(kBlobFormat) +
           " to " + std::to_string(kDeltaWithBlobsFormat) + ")");
  kernel::Delta d;
  d.firstVertex = r.u32("first vertex");
  const std::size_t added = r.count("added vertex", 24);
  requireIdRange(r, d.firstVertex, added, kernel::kMaxVertices + 1ull, "added vertex");
  d.addedVertices.reserve(added);
  for (std::size_t i = 0; i < added; ++i) d.addedVertices.push_back(readVec(r, "added vertex"));
  const std::size_t moves = r.count("vertex move", 49);
  d.moves.resize(moves);
  std::int64_t previous = 0;
  for (auto& m : d.moves) {
    m.vertex = r.id("vertex move", previous);
    m.from = readVec(r, "vertex move");
    m.to = readVec(r, "vertex move");
  }
  d.killedHexes = readIdList(r, "killed hex");
  d.firstHex = r.u32("first hex");
  // Count check against the bytes of the ids alone; the flags are checked when read.
  const std::size_t born = r.count("born hex", kMinHexBytes);
  requireIdRange(r, d.firstHex, born, kernel::kMaxHexes, "born hex");
  d.bornHexes = readHexes(r, born, d.firstVertex, "born hex");
  d.bornLive = readFlags(r, born, "born hex liveness");
  if (format != kBlobFormat) readStateEdits(r, d);
  if (format == kDeltaWithBlobsFormat) readBlobRefs(r, d, lookup);
  // Written only when non-empty: one encoding per delta.
  if (format != kBlobFormat && !d.changesState())
    r.fail("an empty state section (written only when there are state edits)");
  if (format == kDeltaWithStateFormat && !d.blobs.empty()) r.fail("blob references in a format-2 delta");
  r.finish();
  return d;
}

// ---- id lists -----------------------------------------------------------------------

std::string encodeIds(const std::vector<HexId>& ids) {
  ByteWriter w(2 + 2 * ids.size());
  w.byte(kBlobFormat);
  writeIdList(w, ids);
  return w.take();
}

std::vector<HexId> decodeIds(std::string_view blob) {
  ByteReader r(blob, "id list blob");
  readFormat(r);
  auto ids = readIdList(r, "id");
  r.finish();
  return ids;
}

// ---- mesh checkpoint ------------------------------------------------------------------

std::string encodeMeshCheckpoint(const kernel::Mesh& mesh) {
  const auto& positions = mesh.positions();
  const auto& hexes = mesh.allHexVertices();
  ByteWriter w(16 + 24 * positions.size() + 12 * hexes.size());
  w.byte(kBlobFormat);
  w.varint(positions.size());
  for (const auto& p : positions) writeVec(w, p);
  w.varint(hexes.size());
  writeHexes(w, hexes, 0);
  writeFlags(w, mesh.liveFlags());
  return w.take();
}

kernel::StateArrays decodeStateArrays(std::string_view blob) {
  ByteReader r(blob, "mesh checkpoint");
  readFormat(r);
  kernel::StateArrays state;
  const std::size_t vertices = r.count("vertex", 24);
  requireIdRange(r, 0, vertices, kernel::kMaxVertices + 1ull, "vertex");
  state.positions.reserve(vertices);
  for (std::size_t i = 0; i < vertices; ++i) state.positions.push_back(readVec(r, "vertex"));
  const std::size_t hexes = r.count("hex", kMinHexBytes);
  requireIdRange(r, 0, hexes, kernel::kMaxHexes, "hex");
  state.hexes = readHexes(r, hexes, 0, "hex");
  state.live = readFlags(r, hexes, "hex liveness");
  r.finish();
  return state;
}

kernel::Mesh decodeMeshCheckpoint(std::string_view blob) {
  kernel::StateArrays state = decodeStateArrays(blob);
  // fromState checks vertex ids and topology.
  try {
    return std::move(state).build();
  } catch (const kernel::KernelError& e) {
    throw BlobError(std::string("mesh checkpoint: invalid state: ") + e.what());
  }
}

// ---- DAG checkpoint -----------------------------------------------------------------

std::string encodeDagCheckpoint(const kernel::Dag& dag) {
  const std::size_t n = dag.operationCount();
  // Kinds repeat (one per operator): a table in order of first use, then an index per op.
  std::vector<const std::string*> kinds;
  std::unordered_map<std::string_view, std::uint32_t> index;
  std::vector<std::uint32_t> kindOf(n);
  for (std::size_t op = 0; op < n; ++op) {
    const std::string& kind = dag.operation(kernel::OperationId(op)).kind;
    auto [it, inserted] = index.try_emplace(kind, std::uint32_t(kinds.size()));
    if (inserted) kinds.push_back(&kind);
    kindOf[op] = it->second;
  }
  ByteWriter w(16 + 8 * n);
  w.byte(kBlobFormat);
  w.varint(kinds.size());
  for (const std::string* k : kinds) {
    w.varint(k->size());
    w.bytes(*k);
  }
  w.varint(n);
  std::int64_t previousEvent = 0;
  for (std::size_t op = 0; op < n; ++op) {
    const kernel::EventId e = dag.eventOf(kernel::OperationId(op));
    w.step(std::int64_t(e) - previousEvent);
    previousEvent = e;
    w.varint(kindOf[op]);
    const auto& operation = dag.operation(kernel::OperationId(op));
    writeIdList(w, operation.inputs);
    writeIdList(w, operation.outputs);
  }
  return w.take();
}

DagOperations decodeDagOperations(std::string_view blob) {
  ByteReader r(blob, "dag checkpoint");
  readFormat(r);
  const std::size_t kindCount = r.count("operation kind", 1);
  std::vector<std::string> kinds;
  kinds.reserve(kindCount);
  std::unordered_set<std::string_view> seen;
  for (std::size_t k = 0; k < kindCount; ++k) {
    const std::size_t length = r.count("operation kind length", 1);
    kinds.emplace_back(r.bytes(length, "operation kind"));
  }
  for (const auto& k : kinds)
    if (!seen.insert(k).second) r.fail("operation kind '" + k + "' is listed twice");
  // Per operation: event step, kind index, two id-list counts.
  const std::size_t n = r.count("operation", 4);
  DagOperations ops(n);
  std::int64_t previousEvent = 0;
  std::size_t kindsUsed = 0;  // the table is in order of first use
  for (auto& [event, op] : ops) {
    event = r.id("operation event", previousEvent);
    const std::uint64_t kind = r.varint("operation kind index");
    if (kind > kindsUsed || kind >= kinds.size())
      r.fail("operation kind index " + std::to_string(kind) + " is out of order or range (" +
             std::to_string(kinds.size()) + " kinds)");
    if (kind == kindsUsed) ++kindsUsed;
    op.kind = kinds[kind];
    op.inputs = readIdList(r, "operation input");
    op.outputs = readIdList(r, "operation output");
  }
  if (kindsUsed != kinds.size()) r.fail(std::to_string(kinds.size() - kindsUsed) + " operation kinds are never used");
  r.finish();
  return ops;
}

kernel::Dag decodeDagCheckpoint(std::string_view blob, std::size_t hexCount) {
  auto ops = decodeDagOperations(blob);
  try {
    return kernel::Dag::rebuild(ops, hexCount);
  } catch (const kernel::KernelError& e) {
    throw BlobError(std::string("dag checkpoint: invalid DAG: ") + e.what());
  }
}

}  // namespace hexforge::storage
