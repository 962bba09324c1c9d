#include "store/schema.h"

#include <string>
#include <vector>

namespace pbrcheck::store {
namespace {

// One dialect for both backends: TEXT, INTEGER, DOUBLE PRECISION (SQLite's REAL affinity,
// https://sqlite.org/datatype3.html#affinity_name_examples; PostgreSQL's float8).
const std::vector<const char*>& migrations() {
  static const std::vector<const char*> m = {
      // 0 -> 1: the benchmark history (bench --store, issue 12).
      "CREATE TABLE pbrcheck_store (key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "INSERT INTO pbrcheck_store VALUES ('format', 'pbrcheck history');"
      "CREATE TABLE results ("
      "  run_id TEXT NOT NULL, benchmark TEXT NOT NULL, commit_id TEXT NOT NULL,"
      "  date TEXT NOT NULL, gpu TEXT NOT NULL, driver TEXT NOT NULL, clock TEXT NOT NULL,"
      "  estimate_ms DOUBLE PRECISION NOT NULL, low_ms DOUBLE PRECISION NOT NULL,"
      "  high_ms DOUBLE PRECISION NOT NULL, samples INTEGER NOT NULL,"
      "  statistics_json TEXT NOT NULL, PRIMARY KEY (run_id, benchmark));"
      "CREATE INDEX results_by_benchmark ON results (benchmark, date, run_id);",
      // 1 -> 2: every command's runs, each with its result document and its checks.
      "ALTER TABLE results RENAME TO bench_results;"
      "UPDATE pbrcheck_store SET value = 'pbrcheck store' WHERE key = 'format';"
      "INSERT INTO pbrcheck_store VALUES ('schema_version', '2');"
      "CREATE TABLE runs ("
      "  run_id TEXT PRIMARY KEY, tool TEXT NOT NULL, date TEXT NOT NULL,"
      "  commit_id TEXT NOT NULL, machine TEXT NOT NULL, gpu TEXT NOT NULL,"
      "  driver TEXT NOT NULL, shard TEXT NOT NULL, pass INTEGER NOT NULL,"
      "  document TEXT NOT NULL);"
      "CREATE TABLE checks ("
      "  run_id TEXT NOT NULL, position INTEGER NOT NULL, stage TEXT NOT NULL,"
      "  check_group TEXT NOT NULL, name TEXT NOT NULL, pass INTEGER NOT NULL,"
      "  closeness DOUBLE PRECISION, value DOUBLE PRECISION, threshold DOUBLE PRECISION,"
      "  location TEXT NOT NULL, PRIMARY KEY (run_id, position));"
      "CREATE INDEX checks_by_name ON checks (stage, check_group, name);"};
  static_assert(kStoreSchemaVersion == 2, "a migration for each version");
  return m;
}

std::string format(Connection& db) {
  std::string f;
  db.query("SELECT value FROM pbrcheck_store WHERE key = 'format'", {},
           [&](const Row& r) { f = r.text(0); });
  return f;
}

}  // namespace

int schemaVersion(Connection& db) {
  if (!db.hasTable("pbrcheck_store")) {
    if (db.tableCount() == 0) return 0;
    failStore(db.shown(), "not a pbrcheck store (a database with other tables)");
  }
  const std::string f = format(db);
  if (f != "pbrcheck history" && f != "pbrcheck store")
    failStore(db.shown(), "not a pbrcheck store (no format mark)");
  int version = 1;  // the history of issue 12 kept its version in PRAGMA user_version only
  db.query("SELECT value FROM pbrcheck_store WHERE key = 'schema_version'", {},
           [&](const Row& r) { version = static_cast<int>(std::stol(r.text(0))); });
  return version;
}

void migrate(Connection& db, Backend backend) {
  auto refuseNewer = [&](int version) {
    if (version > kStoreSchemaVersion)
      failStore(db.shown(), "schema version " + std::to_string(version) +
                                " is newer than this pbrcheck's " +
                                std::to_string(kStoreSchemaVersion) + " (update pbrcheck)");
  };
  const int seen = schemaVersion(db);
  refuseNewer(seen);
  if (seen == kStoreSchemaVersion) return;
  db.transaction([&] {
    const int version = schemaVersion(db);  // again, under the lock: another may have migrated
    refuseNewer(version);
    for (int v = version; v < kStoreSchemaVersion; ++v) db.execute(migrations()[v]);
    if (version < kStoreSchemaVersion)
      db.execute("UPDATE pbrcheck_store SET value = $1 WHERE key = 'schema_version'",
                 {std::to_string(kStoreSchemaVersion)});
    if (backend == Backend::sqlite)
      db.execute("PRAGMA user_version = " + std::to_string(kStoreSchemaVersion));
  });
}

}  // namespace pbrcheck::store
