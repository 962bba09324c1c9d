#include "bench/history_store.h"

#include <regex.h>
#include <sqlite3.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "io/error.h"

namespace pbrcheck::bench {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScheme = "sqlite:";
constexpr const char* kFormat = "pbrcheck history";
constexpr int kBusyTimeoutMs = 60000;

// The migrations: entry i takes a store from version i to i + 1.
const std::vector<const char*>& migrations() {
  static const std::vector<const char*> m = {
      "CREATE TABLE pbrcheck_store (key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "INSERT INTO pbrcheck_store VALUES ('format', 'pbrcheck history');"
      "CREATE TABLE results ("
      "  run_id TEXT NOT NULL, benchmark TEXT NOT NULL, commit_id TEXT NOT NULL,"
      "  date TEXT NOT NULL, gpu TEXT NOT NULL, driver TEXT NOT NULL, clock TEXT NOT NULL,"
      "  estimate_ms REAL NOT NULL, low_ms REAL NOT NULL, high_ms REAL NOT NULL,"
      "  samples INTEGER NOT NULL, statistics_json TEXT NOT NULL,"
      "  PRIMARY KEY (run_id, benchmark));"
      "CREATE INDEX results_by_benchmark ON results (benchmark, date, run_id);"};
  static_assert(kHistorySchemaVersion == 1, "a migration for each version");
  return m;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError("history store " + path + ": " + what);
}

// A prepared statement, finalized on scope exit; errors name the store.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& path, const char* sql) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      fail(path, sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  void bind(int i, const std::string& s) {
    sqlite3_bind_text(stmt_, i, s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
  }
  void bind(int i, double v) { sqlite3_bind_double(stmt_, i, v); }
  void bind(int i, int v) { sqlite3_bind_int(stmt_, i, v); }
  bool step() {  // true while there is a row
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail(path_, sqlite3_errmsg(db_));
    return false;
  }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  std::string text(int col) const {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  double real(int col) const { return sqlite3_column_double(stmt_, col); }
  int integer(int col) const { return sqlite3_column_int(stmt_, col); }

 private:
  sqlite3* db_;
  const std::string& path_;
  sqlite3_stmt* stmt_ = nullptr;
};

void exec(sqlite3* db, const std::string& path, const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    fail(path, msg);
  }
}

int integerQuery(sqlite3* db, const std::string& path, const char* sql) {
  Statement s(db, path, sql);
  return s.step() ? s.integer(0) : 0;
}

// Runs `body` inside BEGIN IMMEDIATE ... COMMIT: the write lock first, waited for through the
// busy timeout, and the whole retried on SQLITE_BUSY; rolled back on any error.
template <typename Body>
void transaction(sqlite3* db, const std::string& path, Body body) {
  for (int attempt = 0;; ++attempt) {
    const int rc = sqlite3_exec(db, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr);
    if (rc == SQLITE_BUSY && attempt < 100) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10 + 10 * attempt));
      continue;
    }
    if (rc != SQLITE_OK) fail(path, sqlite3_errmsg(db));
    break;
  }
  try {
    body();
    exec(db, path, "COMMIT");
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

// What is in a file of user_version `version`: a pbrcheck store, nothing (a new or empty file), or
// something else.
void checkIsStore(sqlite3* db, const std::string& path, int version) {
  const int tables = integerQuery(db, path, "SELECT count(*) FROM sqlite_schema");
  if (version == 0 && tables == 0) return;  // version 0: to be migrated
  const int marked = integerQuery(db, path,
                                  "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND "
                                  "name = 'pbrcheck_store'");
  if (!marked) fail(path, "not a pbrcheck store (an SQLite database with other tables)");
  Statement s(db, path, "SELECT value FROM pbrcheck_store WHERE key = 'format'");
  if (!s.step() || s.text(0) != kFormat) fail(path, "not a pbrcheck store (no format mark)");
}

void migrate(sqlite3* db, const std::string& path) {
  transaction(db, path, [&] {
    // Read again under the lock: another process may have migrated since.
    const int version = integerQuery(db, path, "PRAGMA user_version");
    if (version > kHistorySchemaVersion)
      fail(path, "schema version " + std::to_string(version) + " is newer than this pbrcheck's " +
                     std::to_string(kHistorySchemaVersion) + " (update pbrcheck)");
    checkIsStore(db, path, version);
    for (int v = version; v < kHistorySchemaVersion; ++v) exec(db, path, migrations()[v]);
    const std::string set = "PRAGMA user_version = " + std::to_string(kHistorySchemaVersion);
    exec(db, path, set.c_str());
  });
}

// A POSIX extended regular expression searched in a name, as Google Benchmark's --filter is; the
// empty one matches everything.
class Filter {
 public:
  explicit Filter(const std::string& filter) : empty_(filter.empty()) {
    if (empty_) return;
    const int err = regcomp(&re_, filter.c_str(), REG_EXTENDED | REG_NOSUB);
    if (err != 0) {
      char msg[256];
      regerror(err, &re_, msg, sizeof msg);
      throw InputError("--filter " + filter + ": not a regular expression: " + msg);
    }
  }
  ~Filter() {
    if (!empty_) regfree(&re_);
  }
  Filter(const Filter&) = delete;
  Filter& operator=(const Filter&) = delete;
  bool operator()(const std::string& name) const {
    return empty_ || regexec(&re_, name.c_str(), 0, nullptr, 0) == 0;
  }

 private:
  bool empty_;
  regex_t re_;
};

std::string pathOfUrl(const std::string& url) {
  if (url.rfind("postgresql://", 0) == 0 || url.rfind("postgres://", 0) == 0)
    throw InputError("history store " + url +
                     ": PostgreSQL stores are not supported yet (issue 14); use sqlite:PATH");
  if (url.rfind(kScheme, 0) != 0)
    throw InputError("history store " + url + ": unknown URL scheme; use sqlite:PATH");
  const std::string path = url.substr(std::string(kScheme).size());
  if (path.empty()) throw InputError("history store " + url + ": no path after sqlite:");
  return path;
}

}  // namespace

void HistoryStore::Close::operator()(sqlite3* db) const { sqlite3_close_v2(db); }

HistoryStore::HistoryStore(std::string path, std::unique_ptr<sqlite3, Close> db)
    : path_(std::move(path)), db_(std::move(db)) {}

HistoryStore HistoryStore::open(const std::string& url) {
  const std::string path = pathOfUrl(url);
  const fs::path folder = fs::absolute(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    fail(path, "cannot open: folder " + folder.string() + " does not exist");
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  std::unique_ptr<sqlite3, Close> db(raw);
  if (rc != SQLITE_OK) fail(path, std::string("cannot open: ") + sqlite3_errstr(rc));
  sqlite3_busy_timeout(db.get(), kBusyTimeoutMs);
  sqlite3_extended_result_codes(db.get(), 0);
  // The first read of the file: where it is not SQLite, this fails ("file is not a database").
  const int version = integerQuery(db.get(), path, "PRAGMA user_version");
  if (version > kHistorySchemaVersion)
    fail(path, "schema version " + std::to_string(version) + " is newer than this pbrcheck's " +
                   std::to_string(kHistorySchemaVersion) + " (update pbrcheck)");
  checkIsStore(db.get(), path, version);
  if (version < kHistorySchemaVersion) migrate(db.get(), path);
  return HistoryStore(path, std::move(db));
}

void HistoryStore::write(const std::vector<BenchRecord>& run) {
  transaction(db_.get(), path_, [&] {
    Statement s(db_.get(), path_,
                "INSERT OR REPLACE INTO results VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, "
                "?11, ?12)");
    for (const BenchRecord& r : run) {
      s.bind(1, r.run_id), s.bind(2, r.benchmark), s.bind(3, r.commit), s.bind(4, r.date);
      s.bind(5, r.gpu), s.bind(6, r.driver), s.bind(7, r.clock), s.bind(8, r.estimate_ms);
      s.bind(9, r.low_ms), s.bind(10, r.high_ms), s.bind(11, r.samples);
      s.bind(12, r.statistics_json);
      s.step();
      s.reset();
    }
  });
}

std::vector<std::string> HistoryStore::benchmarks(const std::string& filter) const {
  const Filter match(filter);
  std::vector<std::string> names;
  Statement s(db_.get(), path_, "SELECT DISTINCT benchmark FROM results ORDER BY benchmark");
  while (s.step())
    if (std::string name = s.text(0); match(name)) names.push_back(std::move(name));
  return names;
}

std::vector<BenchRecord> HistoryStore::series(const std::string& benchmark) const {
  Statement s(db_.get(), path_,
              "SELECT run_id, benchmark, commit_id, date, gpu, driver, clock, estimate_ms, low_ms, "
              "high_ms, samples, statistics_json FROM results WHERE benchmark = ?1 "
              "ORDER BY date, run_id");
  s.bind(1, benchmark);
  std::vector<BenchRecord> out;
  while (s.step())
    out.push_back({s.text(0), s.text(1), s.text(2), s.text(3), s.text(4), s.text(5), s.text(6),
                   s.real(7), s.real(8), s.real(9), s.integer(10), s.text(11)});
  return out;
}

}  // namespace pbrcheck::bench
