#include "project_load.hpp"

#include <algorithm>

#include "head_move_kinds.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/text.hpp"
#include <map>

#include "hexforge/storage/blob_codec.hpp"
#include "hexforge/storage/blobs.hpp"
#include "hexforge/storage/parameters_json.hpp"
#include "stored_events.hpp"

namespace hexforge::storage::load {

using kernel::Event;
using kernel::EventId;
using kernel::kNone;

namespace {

std::string eventName(EventId e) { return "event " + std::to_string(e); }

// The rows of table `blobs` (schema 4), each read once, checked against its digest, and
// shared by every delta that refers to it.
class StoredBlobs {
 public:
  StoredBlobs(sql::Database& db, int version) : db_(db), hasTable_(version >= 4) {}
  kernel::BlobPtr find(const kernel::BlobDigest& digest) {
    if (const auto it = cache_.find(digest); it != cache_.end()) return it->second;
    if (!hasTable_) return nullptr;
    sql::Statement s(db_.get(), "SELECT kind, data FROM blobs WHERE digest = ?1");
    s.bindBlob(1, std::string_view(reinterpret_cast<const char*>(digest.data()), digest.size()));
    if (!s.step()) return nullptr;
    kernel::BlobPtr blob = makeBlob(std::string(s.text(0)), std::string(s.blob(1)));
    if (blob->digest != digest)
      throw Damage("blob " + kernel::toHex(digest) + " is damaged: its bytes do not have its digest");
    return cache_[digest] = blob;
  }

 private:
  sql::Database& db_;
  bool hasTable_;
  std::map<kernel::BlobDigest, kernel::BlobPtr> cache_;
};

// One stored event decoded; any decode error names the event.
Event eventFromRow(const StoredEventRow& row, std::int64_t expectedId, bool withDelta, StoredBlobs* blobs = nullptr) {
  const std::int64_t id = row.id;
  if (id != expectedId)
    throw Damage("events are not numbered 0, 1, 2, ...: found event " + std::to_string(id) + " where event " +
                 std::to_string(expectedId) + " should be");
  Event e;
  e.id = EventId(id);
  try {
    if (!row.hasParent) {
      if (id != 0) throw Damage("has no parent");
    } else {
      if (id == 0) throw Damage("the root event has a parent");
      if (row.parent < 0 || row.parent >= id)
        throw Damage("parent " + std::to_string(row.parent) + " is not an earlier event");
      e.parent = EventId(row.parent);
    }
    // Files written before names were kept valid, or edited by hand: stored text is made
    // valid UTF-8 here, so listings and JSON never fail on it.
    e.operatorId = kernel::toValidUtf8(row.operatorId);
    e.label = kernel::toValidUtf8(row.label);
    e.parameters = parametersFromJson(std::string(row.parameters));
    e.selection = selectionFromJson(std::string(row.selection));
    e.plugin = kernel::toValidUtf8(row.plugin);
    e.timeMs = row.timeMs;
    if (row.inverts != 0 && row.inverts != 1) throw Damage("inverts is " + std::to_string(row.inverts) + ", not 0 or 1");
    e.invertsElements = row.inverts == 1;
    if (withDelta)
      e.delta = decodeDelta(row.delta, blobs ? kernel::BlobLookup([blobs](const kernel::BlobDigest& d) {
                                                 return blobs->find(d);
                                               })
                                             : kernel::BlobLookup());
    for (const auto& op : row.operations) {
      const std::size_t index = e.delta.operations.size();
      if (op.ordinal != std::int64_t(index))
        throw Damage("DAG operation " + std::to_string(op.ordinal) + " where " + std::to_string(index) + " should be");
      try {
        e.delta.operations.push_back({std::string(op.kind), decodeIds(op.inputs), decodeIds(op.outputs)});
      } catch (const std::exception& x) {
        throw Damage("DAG operation " + std::to_string(index) + ": " + x.what());
      }
    }
  } catch (const std::exception& x) {
    throw Damage(eventName(e.id) + ": " + x.what());
  }
  return e;
}


// Schema 3: the checksum chain computed over the rows read equals the stored one.
void checkDigests(sql::Database& db, const std::vector<Digest>& computed) {
  sql::Statement s(db.get(), "SELECT event, digest FROM event_digests ORDER BY event");
  std::size_t next = 0;
  while (s.step()) {
    const std::int64_t event = s.integer(0);
    if (event < 0 || std::uint64_t(event) >= computed.size())
      throw Damage("the checksum of event " + std::to_string(event) + " is stored, but there is no such event (events "
                   "were deleted from the file)");
    if (std::uint64_t(event) != next) throw Damage(eventName(EventId(next)) + " has no checksum");
    const std::string_view stored = s.blob(1);
    const Digest& d = computed[next];
    if (stored.size() != d.size() || !std::equal(d.begin(), d.end(), stored.begin(),
                                                 [](unsigned char a, char b) { return a == static_cast<unsigned char>(b); }))
      throw Damage(eventName(EventId(next)) +
                   ": its stored content does not match its checksum: it was changed after it was written (or the "
                   "file is damaged there); `hexforge verify` lists the events");
    ++next;
  }
  if (next != computed.size()) throw Damage(eventName(EventId(next)) + " has no checksum");
  sql::Statement head(db.get(), "SELECT value FROM meta WHERE key = 'chain_head'");
  Digest recorded{};
  if (!head.step() || !fromHex(head.text(0), recorded) || recorded != computed.back())
    throw Damage("the newest event's checksum is not the one the file recorded with it: events were deleted from "
                 "its end, or the record is damaged");
}

struct Counts {
  std::uint64_t vertices = 0;
  std::uint64_t hexes = 0;
};

// What can be checked without replaying: the delta starts where its parent's state
// ends and names only elements of its lineage; its DAG operations produce exactly hexes
// it creates. Liveness and geometry are checked by the kernel when a delta is applied.
void checkLineage(const Event& e, const Counts& before) {
  const kernel::Delta& d = e.delta;
  auto fail = [&](const std::string& problem) { throw Damage(eventName(e.id) + ": " + problem); };
  if (d.firstVertex != before.vertices || d.firstHex != before.hexes)
    fail("delta starts at vertex " + std::to_string(d.firstVertex) + " and hex " + std::to_string(d.firstHex) +
         ", but its parent's state has " + std::to_string(before.vertices) + " vertices and " +
         std::to_string(before.hexes) + " hexes");
  if (e.id == 0 && (d.bornHexes.empty() || !d.moves.empty() || !d.killedHexes.empty()))
    fail("the root event must only create vertices and hexes");
  const std::uint64_t vertices = before.vertices + d.addedVertices.size();
  const std::uint64_t hexes = before.hexes + d.bornHexes.size();
  // The selection names elements of the state the operator ran on, its parent's.
  const kernel::Selection& sel = e.selection;
  for (kernel::HexId h : sel.hexes)
    if (h >= before.hexes) fail("its selection names hex " + std::to_string(h) + ", which never existed before it");
  for (const kernel::FaceRef& f : sel.faces)
    if (f.hex >= before.hexes)
      fail("its selection names a face of hex " + std::to_string(f.hex) + ", which never existed before it");
  for (kernel::VertexId v : sel.vertices)
    if (v >= before.vertices) fail("its selection names vertex " + std::to_string(v) + ", which never existed before it");
  for (const auto& [a, b] : sel.edges)
    if (a >= before.vertices || b >= before.vertices)
      fail("its selection names edge " + std::to_string(a) + "-" + std::to_string(b) + ", a vertex of which never existed before it");
  for (const auto& m : d.moves)
    if (m.vertex >= before.vertices) fail("delta moves vertex " + std::to_string(m.vertex) + ", which does not exist");
  for (kernel::HexId h : d.killedHexes)
    if (h >= before.hexes) fail("delta removes hex " + std::to_string(h) + ", which does not exist");
  for (std::size_t i = 0; i < d.bornHexes.size(); ++i)
    for (kernel::VertexId v : d.bornHexes[i])
      if (v >= vertices)
        fail("new hex " + std::to_string(d.firstHex + i) + " uses vertex " + std::to_string(v) + ", which does not exist");
  for (const auto& op : d.operations) {
    for (kernel::HexId h : op.inputs)
      if (h >= hexes) fail("DAG operation '" + op.kind + "' consumes hex " + std::to_string(h) + ", which does not exist");
    for (kernel::HexId h : op.outputs)
      if (h < before.hexes || h >= hexes)
        fail("DAG operation '" + op.kind + "' produces hex " + std::to_string(h) + ", which this event did not create");
  }
}

std::vector<EventId> readHeadMoves(sql::Database& db, std::size_t eventCount) {
  std::vector<EventId> moves;
  sql::Statement s(db.get(), "SELECT seq, event, kind FROM head_moves ORDER BY seq");
  while (s.step()) {
    const std::int64_t seq = s.integer(0);
    const std::int64_t event = s.integer(1);
    const std::string kind = s.text(2);
    if (event < 0 || std::uint64_t(event) >= eventCount)
      throw Damage("head move " + std::to_string(seq) + " goes to event " + std::to_string(event) +
                   ", which does not exist");
    if (!headmove::known(kind)) throw Damage("head move " + std::to_string(seq) + " has unknown kind '" + kind + "'");
    moves.push_back(EventId(event));
  }
  if (moves.empty()) throw Damage("no head position recorded (table head_moves is empty)");
  return moves;
}

}  // namespace

LoadedFile read(sql::Database& db, int version) {
  LoadedFile file;
  std::vector<Digest> digests;
  Digest chain = kNoDigest;
  std::optional<std::int64_t> stray;  // reported after the events: a missing event is named as such first
  StoredBlobs blobs(db, version);
  forEachStoredEvent(
      db, true,
      [&](const StoredEventRow& row) {
        if (file.events.size() >= kNone) throw Damage("too many events");
        file.events.push_back(eventFromRow(row, std::int64_t(file.events.size()), true, &blobs));
        if (version >= 3) digests.push_back(chain = digestOf(chain, row));
      },
      [&](std::int64_t event, std::int64_t) {
        if (!stray) stray = event;
      });
  if (stray) throw Damage("DAG operation of event " + std::to_string(*stray) + ", which does not exist");
  if (file.events.empty()) throw Damage("the project has no events");
  std::vector<Counts> after(file.events.size());
  for (const Event& e : file.events) {
    const Counts before = e.parent == kNone ? Counts{} : after[e.parent];
    checkLineage(e, before);
    after[e.id] = {before.vertices + e.delta.addedVertices.size(), before.hexes + e.delta.bornHexes.size()};
  }
  file.headMoves = readHeadMoves(db, file.events.size());
  sql::Statement s(db.get(), "SELECT event FROM checkpoints ORDER BY event");
  while (s.step()) {
    const std::int64_t event = s.integer(0);
    if (event < 0 || std::uint64_t(event) >= file.events.size())
      throw Damage("checkpoint of event " + std::to_string(event) + ", which does not exist");
    file.checkpoints.push_back(EventId(event));
  }
  // Last: damage the checks above can name precisely is reported as itself; the chain
  // catches what they cannot see (a flipped coordinate bit, an edited label).
  if (version >= 3) checkDigests(db, digests);
  return file;
}

HistoryRows readHistoryRows(sql::Database& db) {
  HistoryRows rows;
  forEachStoredEvent(
      db, false,
      [&](const StoredEventRow& row) {
        if (rows.events.size() >= kNone) throw Damage("too many events");
        // The DAG operations are not needed for a listing (and are small next to a delta).
        StoredEventRow bare = row;
        bare.operations.clear();
        rows.events.push_back(eventFromRow(bare, std::int64_t(rows.events.size()), false));
      },
      [](std::int64_t, std::int64_t) {});
  if (rows.events.empty()) throw Damage("the project has no events");
  rows.headMoves = readHeadMoves(db, rows.events.size());
  return rows;
}

kernel::Document::StoredState readCheckpoint(sql::Database& db, const LoadedFile& file, EventId event) {
  sql::Statement s(db.get(), "SELECT mesh, dag FROM checkpoints WHERE event = ?1");
  s.bind(1, event);
  if (!s.step()) throw Damage("checkpoint of event " + std::to_string(event) + " vanished");
  try {
    kernel::StateArrays state = decodeStateArrays(s.blob(0));
    DagOperations operations = decodeDagOperations(s.blob(1));
    s.reset();
    // The state must be the one the lineage's deltas lead to, at least in size.
    std::uint64_t vertices = 0, hexes = 0;
    for (EventId e = event; e != kNone; e = file.events[e].parent) {
      vertices += file.events[e].delta.addedVertices.size();
      hexes += file.events[e].delta.bornHexes.size();
    }
    if (state.positions.size() != vertices || state.hexes.size() != hexes)
      throw Damage("holds " + std::to_string(state.positions.size()) + " vertices and " +
                   std::to_string(state.hexes.size()) + " hexes, the events lead to " + std::to_string(vertices) +
                   " and " + std::to_string(hexes));
    return {event, std::move(state), std::move(operations)};
  } catch (const std::exception& x) {
    throw Damage("checkpoint of event " + std::to_string(event) + ": " + x.what());
  }
}

std::vector<EventId> redoVisits(const std::vector<Event>& events, const std::vector<EventId>& headMoves) {
  const std::size_t n = events.size();
  std::vector<EventId> memory(n, kNone);  // per event: the child redo goes to
  std::vector<std::uint32_t> children(n, 0), depth(n, 0);
  for (const Event& e : events)
    if (e.parent != kNone) {
      ++children[e.parent];
      depth[e.id] = depth[e.parent] + 1;
    }
  // Newest move first: a branch point keeps the child of the latest visit below it. When
  // a parent is already set, a later visit passed through it and set everything above.
  for (auto it = headMoves.rbegin(); it != headMoves.rend(); ++it)
    for (EventId x = *it; events[x].parent != kNone && memory[events[x].parent] == kNone; x = events[x].parent)
      memory[events[x].parent] = x;
  std::vector<EventId> branchPoints;
  for (EventId e = 0; e < n; ++e)
    if (children[e] > 1 && memory[e] != kNone) branchPoints.push_back(e);
  std::stable_sort(branchPoints.begin(), branchPoints.end(), [&](EventId a, EventId b) { return depth[a] > depth[b]; });
  std::vector<EventId> visits;
  for (EventId p : branchPoints) {
    // Follow remembered choices only: visiting there re-sets exactly those choices.
    EventId x = p;
    while (memory[x] != kNone) x = memory[x];
    visits.push_back(x);
  }
  visits.push_back(headMoves.back());
  return visits;
}

std::unique_ptr<kernel::Document> restore(sql::Database& db, LoadedFile file) {
  const EventId head = file.head();
  std::optional<kernel::Document::StoredState> base;  // none: from the root's own delta
  for (EventId e = head; e != kNone && !base; e = file.events[e].parent)
    if (e != 0 && std::binary_search(file.checkpoints.begin(), file.checkpoints.end(), e))
      base = readCheckpoint(db, file, e);
  const auto visits = redoVisits(file.events, file.headMoves);
  std::unique_ptr<kernel::Document> doc;
  try {
    doc = std::make_unique<kernel::Document>(
        kernel::Document::restore(std::move(file.events), head, std::move(base), visits));
  } catch (const kernel::KernelError& x) {
    throw Damage("cannot restore the state at event " + std::to_string(head) + ": " + x.what());
  }
  return doc;
}

}  // namespace hexforge::storage::load
