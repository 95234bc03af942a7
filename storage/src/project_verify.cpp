// Project::verify: everything open() trusts, checked the long way. The connection is
// query-only (project_open.hpp); every event of every branch is replayed from the empty mesh (a depth-first
// walk that applies a delta going down and reverts it coming back), every checkpoint is
// compared with the replayed state it claims to hold, and the state open() restores is
// compared with the replayed head.

#include <algorithm>
#include <set>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/invariants.hpp"
#include "hexforge/kernel/journal.hpp"
#include "hexforge/kernel/text.hpp"
#include "hexforge/storage/blobs.hpp"
#include "hexforge/storage/project.hpp"
#include "project_load.hpp"
#include "project_open.hpp"

namespace hexforge::storage {

using kernel::EventId;
using kernel::kNone;

namespace {

constexpr std::size_t kMaxProblems = 200;

class Problems {
 public:
  explicit Problems(std::vector<std::string>& out) : out_(out) {}
  void finish() {
    if (dropped_ > 0) out_.push_back("... and " + std::to_string(dropped_) + " more problems");
    dropped_ = 0;
  }
  void add(std::string line) {
    if (out_.size() < kMaxProblems) out_.push_back(std::move(line));
    else ++dropped_;
  }
  template <class List>
  void addAll(const std::string& prefix, const List& lines) {
    for (const auto& l : lines) add(prefix + l);
  }

 private:
  std::vector<std::string>& out_;
  std::size_t dropped_ = 0;
};

void checkIntegrity(sql::Database& db, Problems& problems) {
  sql::Statement s(db.get(), "PRAGMA integrity_check");
  while (s.step()) {
    const std::string line = s.text(0);
    if (line != "ok") problems.add("SQLite integrity check: " + line);
  }
}

// The replay of every branch from the empty mesh.
class Replay {
 public:
  Replay(sql::Database& db, const load::LoadedFile& file, const kernel::Document* opened, Problems& problems)
      : db_(db), file_(file), opened_(opened), problems_(problems), children_(file.events.size()) {
    for (const auto& e : file.events)
      if (e.parent != kNone) children_[e.parent].push_back(e.id);
  }

  void run() {
    struct Frame {
      EventId event;
      std::size_t next = 0;
    };
    if (!enter(0)) return;
    std::vector<Frame> stack{{0}};
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (top.next < children_[top.event].size()) {
        const EventId child = children_[top.event][top.next++];
        if (enter(child)) stack.push_back({child});
        continue;
      }
      leave(top.event);
      stack.pop_back();
    }
  }

 private:
  const kernel::Event& event(EventId e) const { return file_.events[e]; }

  bool enter(EventId e) {
    const kernel::Delta& d = event(e).delta;
    try {
      mesh_.apply(d);
      try {
        dag_.apply(d, e, mesh_.hexCount());
      } catch (...) {
        mesh_.revert(d);
        throw;
      }
    } catch (const std::exception& x) {
      problems_.add("event " + std::to_string(e) + ": " + x.what() + " (its " + std::to_string(subtreeSize(e) - 1) +
                    " descendants were not checked)");
      return false;
    }
    problems_.addAll("event " + std::to_string(e) + ": ",
                     kernel::checkDelta(mesh_, d,
                                        {.requirePositiveJacobian = !event(e).invertsElements,
                                         .rejectCoincidentVertices = false}));
    if (e != 0 && std::binary_search(file_.checkpoints.begin(), file_.checkpoints.end(), e)) compareCheckpoint(e);
    if (e == file_.head()) compareHead();
    return true;
  }

  void leave(EventId e) {
    const kernel::Delta& d = event(e).delta;
    try {
      dag_.revert(d);
      mesh_.revert(d);
    } catch (const std::exception& x) {
      // Cannot happen for a delta that applied; stop rather than report nonsense.
      throw load::Damage("event " + std::to_string(e) + ": cannot revert: " + x.what());
    }
  }

  void compareCheckpoint(EventId e) {
    try {
      auto stored = load::readCheckpoint(db_, file_, e);
      const kernel::Dag dag = kernel::Dag::rebuild(stored.operations, stored.state.hexes.size());
      const kernel::Mesh mesh = std::move(stored.state).build();
      if (!(mesh == mesh_)) problems_.add("checkpoint of event " + std::to_string(e) + ": mesh differs from the replayed state");
      if (!(dag == dag_)) problems_.add("checkpoint of event " + std::to_string(e) + ": DAG differs from the replayed state");
    } catch (const std::exception& x) {
      problems_.add(x.what());
    }
  }

  void compareHead() {
    const std::string at = "head (event " + std::to_string(file_.head()) + "): ";
    if (opened_) {
      if (!(opened_->mesh() == mesh_)) problems_.add(at + "the mesh open() restores differs from the replayed one");
      if (!(opened_->dag() == dag_)) problems_.add(at + "the DAG open() restores differs from the replayed one");
    }
    bool inverts = false;
    for (EventId x = file_.head(); x != kNone; x = event(x).parent) inverts = inverts || event(x).invertsElements;
    problems_.addAll(at, kernel::checkInvariants(mesh_, {.requirePositiveJacobian = !inverts,
                                                         .rejectCoincidentVertices = false}));
    problems_.addAll(at, dag_.checkConsistency(mesh_));
  }

  std::size_t subtreeSize(EventId e) const {
    std::size_t n = 0;
    std::vector<EventId> stack{e};
    while (!stack.empty()) {
      const EventId x = stack.back();
      stack.pop_back();
      ++n;
      stack.insert(stack.end(), children_[x].begin(), children_[x].end());
    }
    return n;
  }

  sql::Database& db_;
  const load::LoadedFile& file_;
  const kernel::Document* opened_;
  Problems& problems_;
  std::vector<std::vector<EventId>> children_;
  kernel::Mesh mesh_;
  kernel::Dag dag_;
};

}  // namespace

namespace {

// An event's arguments as its operator declares them (when the operator is known).
void checkArguments(const kernel::Event& e, const kernel::Registry& operators, Problems& problems) {
  const kernel::Operator* op = operators.find(e.operatorId);
  if (!op || e.id == 0) return;
  const kernel::OperatorDeclaration& decl = op->declaration();
  const std::string at = "event " + std::to_string(e.id) + " (" + decl.id + "): ";
  try {
    if (kernel::completeParameters(decl, e.parameters) != e.parameters)
      problems.add(at + "its parameters are not the complete set its declaration gives (" + kernel::toJson(e.parameters) +
                   ")");
  } catch (const std::exception& x) {
    problems.add(at + "its parameters do not fit the declaration: " + x.what());
  }
  const kernel::Selection& s = e.selection;
  const unsigned a = decl.accepts;
  if ((!s.hexes.empty() && !(a & kernel::kSelectHexes)) ||
      (!s.faces.empty() && !(a & (kernel::kSelectFaces | kernel::kSelectBoundaryFaces))) ||
      (!s.edges.empty() && !(a & kernel::kSelectEdges)) || (!s.vertices.empty() && !(a & kernel::kSelectVertices)))
    problems.add(at + "its selection holds kinds the operator does not accept (it works on " +
                 kernel::describeSelectionKinds(a) + ")");
}

void checkBookmarks(sql::Database& db, int version, std::size_t events, Problems& problems) {
  if (version < 2) return;
  sql::Statement s(db.get(), "SELECT event, name FROM bookmarks ORDER BY event");
  while (s.step()) {
    const std::int64_t event = s.integer(0);
    const std::string name = s.text(1);
    if (event < 0 || std::uint64_t(event) >= events)
      problems.add("bookmark '" + kernel::toValidUtf8(name) + "' names event " + std::to_string(event) +
                   ", which does not exist");
    else if (const auto problem = kernel::bookmarkNameProblem(name))
      problems.add("bookmark of event " + std::to_string(event) + ": " + *problem);
  }
}

// Every stored blob, not only those the events name: its bytes must have its digest, and
// some event's delta must bring it (a row nothing refers to is left by no Hexforge).
void checkBlobs(sql::Database& db, int version, const load::LoadedFile& file, Problems& problems) {
  if (version < 4) return;
  std::set<kernel::BlobDigest> referenced;
  for (const kernel::Event& e : file.events)
    for (const kernel::BlobRef& ref : e.delta.blobs) referenced.insert(ref.digest());
  sql::Statement s(db.get(), "SELECT digest, kind, data FROM blobs ORDER BY digest");
  while (s.step()) {
    const std::string_view raw = s.blob(0);
    kernel::BlobDigest digest{};
    if (raw.size() != digest.size()) {
      problems.add("a blob's digest has " + std::to_string(raw.size()) + " bytes, not 32");
      continue;
    }
    std::copy(raw.begin(), raw.end(), digest.begin());
    if (blobDigest(s.text(1), s.blob(2)) != digest)
      problems.add("blob " + kernel::toHex(digest) + " is damaged: its bytes do not have its digest");
    if (!referenced.contains(digest)) problems.add("blob " + kernel::toHex(digest) + " is referred to by no event");
  }
}

}  // namespace

Project::VerifyReport Project::verify(const std::filesystem::path& path, const kernel::Registry* operators) {
  VerifyReport report;
  Problems problems(report.problems);
  try {
    auto validated = project_open::openValidated(path, project_open::Purpose::Inspect);
    sql::Database& db = validated.db;
    project_open::guarded(path, [&] {
      sql::ReadTransaction read(db);  // one snapshot: a writer appending meanwhile changes nothing here
      checkIntegrity(db, problems);
      const load::LoadedFile file = load::read(db, validated.version);
      report.events = file.events.size();
      report.checkpoints = file.checkpoints.size();
      report.headMoves = file.headMoves.size();
      checkBookmarks(db, validated.version, file.events.size(), problems);
      checkBlobs(db, validated.version, file, problems);
      if (operators)
        for (const kernel::Event& e : file.events) checkArguments(e, *operators, problems);
      std::unique_ptr<kernel::Document> opened;
      try {
        opened = load::restore(db, file);
      } catch (const std::exception& x) {
        problems.add(std::string("open() would fail: ") + x.what());
      }
      Replay(db, file, opened.get(), problems).run();
    });
  } catch (const ProjectError& e) {
    problems.add(e.problem());
  }
  problems.finish();
  return report;
}

}  // namespace hexforge::storage
