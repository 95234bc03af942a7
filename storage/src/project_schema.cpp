#include "project_schema.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>
#include <vector>

#include "hexforge/storage/project.hpp"
#include "stored_events.hpp"

namespace hexforge::storage::schema {

namespace {

struct Object {
  const char* type;
  const char* name;
  const char* sql;  // nullptr: an index SQLite makes for a PRIMARY KEY (no DDL of its own)
};

// Version 1, kept verbatim forever: it is the base every migration starts from, and the
// validator compares the DDL SQLite stored in the file with these strings.
const std::vector<Object> kVersion1 = {
    {"table", "meta", "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)"},
    {"index", "sqlite_autoindex_meta_1", nullptr},
    {"table", "events",
     "CREATE TABLE events(id INTEGER PRIMARY KEY, parent INTEGER, operator TEXT NOT NULL, label TEXT NOT NULL, "
     "parameters TEXT NOT NULL, selection TEXT NOT NULL, plugin TEXT NOT NULL, time_ms INTEGER NOT NULL, "
     "inverts INTEGER NOT NULL, delta BLOB NOT NULL)"},
    {"table", "head_moves",
     "CREATE TABLE head_moves(seq INTEGER PRIMARY KEY AUTOINCREMENT, event INTEGER NOT NULL, kind TEXT NOT NULL, "
     "time_ms INTEGER NOT NULL)"},
    {"table", "sqlite_sequence", "CREATE TABLE sqlite_sequence(name,seq)"},  // made by AUTOINCREMENT
    {"table", "dag_operations",
     "CREATE TABLE dag_operations(event INTEGER NOT NULL, ordinal INTEGER NOT NULL, kind TEXT NOT NULL, "
     "inputs BLOB NOT NULL, outputs BLOB NOT NULL, PRIMARY KEY(event, ordinal))"},
    {"index", "sqlite_autoindex_dag_operations_1", nullptr},
    {"table", "checkpoints", "CREATE TABLE checkpoints(event INTEGER PRIMARY KEY, mesh BLOB NOT NULL, dag BLOB NOT NULL)"},
    {"table", "targets",
     "CREATE TABLE targets(id INTEGER PRIMARY KEY, name TEXT NOT NULL, format TEXT NOT NULL, data BLOB NOT NULL)"},
};

// What each later version adds.
const std::vector<Object> kAddedIn2 = {
    {"table", "bookmarks", "CREATE TABLE bookmarks(event INTEGER PRIMARY KEY, name TEXT NOT NULL)"},
};

const std::vector<Object> kAddedIn3 = {
    {"table", "event_digests", "CREATE TABLE event_digests(event INTEGER PRIMARY KEY, digest BLOB NOT NULL)"},
};

// Large payloads (a target's triangles), content-addressed: `digest` is SHA-256 over kind
// and data (storage/blobs.hpp), checked whenever a row is read; deltas refer to rows by
// digest, so a payload is stored once however many events bring it.
const std::vector<Object> kAddedIn4 = {
    {"table", "blobs", "CREATE TABLE blobs(digest BLOB PRIMARY KEY, kind TEXT NOT NULL, data BLOB NOT NULL)"},
    {"index", "sqlite_autoindex_blobs_1", nullptr},
};

std::vector<Object> objectsOf(int version) {
  std::vector<Object> all = kVersion1;
  if (version >= 2) all.insert(all.end(), kAddedIn2.begin(), kAddedIn2.end());
  if (version >= 3) all.insert(all.end(), kAddedIn3.begin(), kAddedIn3.end());
  if (version >= 4) all.insert(all.end(), kAddedIn4.begin(), kAddedIn4.end());
  return all;
}

void createObjects(sql::Database& db, const std::vector<Object>& objects) {
  for (const Object& o : objects)
    if (o.sql && std::string(o.name) != "sqlite_sequence") db.exec(o.sql);
}

void setVersion(sql::Database& db, int version) {
  db.exec("INSERT OR REPLACE INTO meta(key, value) VALUES('schema_version', '" + std::to_string(version) + "')");
  db.exec("PRAGMA user_version = " + std::to_string(version));
}

void fill(sql::Database& db, int version, const std::string& appVersion, std::int64_t createdMs) {
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  createObjects(db, objectsOf(1));
  if (version >= 2) createObjects(db, kAddedIn2);
  if (version >= 3) createObjects(db, kAddedIn3);
  if (version >= 4) createObjects(db, kAddedIn4);
  setVersion(db, version);
  sql::Statement meta(db.get(), "INSERT INTO meta(key, value) VALUES(?1, ?2)");
  meta.bindText(1, "app_version").bindText(2, appVersion).run();
  meta.bindText(1, "created_ms").bindText(2, std::to_string(createdMs)).run();
}

struct Stored {
  std::string type;
  std::optional<std::string> sql;
};

[[noreturn]] void refuse(const std::string& problem) { throw std::runtime_error(problem); }

}  // namespace

void writeDigestChain(sql::Database& db) {
  sql::Statement insert(db.get(), "INSERT INTO event_digests(event, digest) VALUES(?1, ?2)");
  Digest chain = kNoDigest;
  forEachStoredEvent(
      db, true,
      [&](const StoredEventRow& row) {
        chain = digestOf(chain, row);
        insert.bind(1, row.id).bindBlob(2, std::string_view(reinterpret_cast<const char*>(chain.data()), chain.size())).run();
      },
      [](std::int64_t, std::int64_t) {});
  sql::Statement head(db.get(), "INSERT OR REPLACE INTO meta(key, value) VALUES('chain_head', ?1)");
  head.bindText(1, toHex(chain)).run();
}

void create(sql::Database& db, const std::string& appVersion, std::int64_t createdMs) {
  fill(db, kProjectSchemaVersion, appVersion, createdMs);
}

void createVersion1(sql::Database& db, const std::string& appVersion, std::int64_t createdMs) {
  fill(db, 1, appVersion, createdMs);
}

int validate(sql::Database& db) {
  const std::int64_t appId = db.queryInt("PRAGMA application_id");
  if (appId != kApplicationId) refuse("not a Hexforge project (application id " + std::to_string(appId) + ")");

  std::map<std::string, Stored> stored;
  {
    sql::Statement s(db.get(), "SELECT type, name, sql FROM sqlite_master");
    while (s.step())
      stored[s.text(1)] = {s.text(0), s.isNull(2) ? std::nullopt : std::optional<std::string>(s.text(2))};
  }
  // The version lives in meta, so meta must be exactly ours before it is read.
  const Object& metaDef = kVersion1.front();
  const auto meta = stored.find(metaDef.name);
  if (meta == stored.end() || meta->second.type != "table" || meta->second.sql != metaDef.sql)
    refuse("damaged project: table 'meta' is missing or altered");

  std::optional<std::string> versionText;
  {
    sql::Statement s(db.get(), "SELECT value FROM meta WHERE key = 'schema_version'");
    if (s.step()) versionText = s.text(0);
    s.reset();
  }
  if (!versionText) refuse("damaged project: no schema_version in table 'meta'");
  int version = 0;
  if (versionText->empty() || versionText->size() > 6 ||
      !std::all_of(versionText->begin(), versionText->end(), [](char c) { return c >= '0' && c <= '9'; }))
    refuse("damaged project: schema_version '" + *versionText + "' is not a number");
  version = std::stoi(*versionText);
  if (version > kProjectSchemaVersion)
    refuse("written by a newer Hexforge (schema " + std::to_string(version) + "; this build reads up to " +
           std::to_string(kProjectSchemaVersion) + ")");
  if (version < 1) refuse("damaged project: schema_version " + std::to_string(version));
  const std::int64_t userVersion = db.queryInt("PRAGMA user_version");
  if (userVersion != version)
    refuse("damaged project: schema_version " + std::to_string(version) + " but user_version " +
           std::to_string(userVersion));

  const auto expected = objectsOf(version);
  for (const auto& entry : stored) {
    const std::string& name = entry.first;
    const Stored& object = entry.second;
    const auto it = std::find_if(expected.begin(), expected.end(), [&](const Object& o) { return name == o.name; });
    if (it == expected.end())
      refuse("unexpected " + object.type + " '" + name + "' in the schema (project files hold only Hexforge's tables)");
    const bool sameSql = it->sql ? object.sql == std::string(it->sql) : !object.sql.has_value();
    if (object.type != it->type || !sameSql)
      refuse("damaged project: " + object.type + " '" + name + "' has an unexpected definition");
  }
  for (const Object& o : expected)
    if (!stored.count(o.name)) refuse(std::string("damaged project: ") + o.type + " '" + o.name + "' is missing");
  return version;
}

void migrate(sql::Database& db, int version) {
  if (version >= kProjectSchemaVersion) return;
  sql::WriteTransaction tx(db);
  if (version < 2) createObjects(db, kAddedIn2);
  if (version < 3) {
    // The chain over the events as they are now: from here on a change shows. Events
    // were checked against their lineage and replayed before any migration runs.
    createObjects(db, kAddedIn3);
    writeDigestChain(db);
  }
  // Older files hold no blobs (they could not have targets): the table starts empty.
  if (version < 4) createObjects(db, kAddedIn4);
  setVersion(db, kProjectSchemaVersion);
  tx.commit();
}

}  // namespace hexforge::storage::schema
