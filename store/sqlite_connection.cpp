// The SQLite backend of a results store: one file, its write lock taken up front and waited for
// through the busy timeout (https://sqlite.org/c3ref/busy_timeout.html).
#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "io/error.h"
#include "store/connection.h"

namespace pbrcheck::store {
namespace {

namespace fs = std::filesystem;

constexpr int kBusyTimeoutMs = 60000;

// $N (the common dialect) as ?N, SQLite's numbered parameter.
std::string numberedParameters(const std::string& sql) {
  std::string out = sql;
  for (size_t i = 0; i + 1 < out.size(); ++i)
    if (out[i] == '$' && std::isdigit(static_cast<unsigned char>(out[i + 1]))) out[i] = '?';
  return out;
}

class SqliteRow final : public Row {
 public:
  explicit SqliteRow(sqlite3_stmt* s) : s_(s) {}
  std::string text(int c) const override {
    const auto* p = sqlite3_column_text(s_, c);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  double real(int c) const override {
    return sqlite3_column_type(s_, c) == SQLITE_NULL ? std::nan("") : sqlite3_column_double(s_, c);
  }
  std::int64_t integer(int c) const override { return sqlite3_column_int64(s_, c); }

 private:
  sqlite3_stmt* s_;
};

class SqliteConnection final : public Connection {
 public:
  SqliteConnection(std::string shown, sqlite3* db) : Connection(std::move(shown)), db_(db) {}
  ~SqliteConnection() override { sqlite3_close_v2(db_); }

  void transaction(const std::function<void()>& body) override {
    for (int attempt = 0;; ++attempt) {
      const int rc = sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr);
      if (rc == SQLITE_BUSY && attempt < 100) {  // past the busy timeout: back off and retry
        std::this_thread::sleep_for(std::chrono::milliseconds(10 + 10 * attempt));
        continue;
      }
      if (rc != SQLITE_OK) failStore(shown(), sqlite3_errmsg(db_));
      break;
    }
    try {
      body();
      execute("COMMIT", {});
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }

  void execute(const std::string& sql, const std::vector<Param>& params) override {
    if (params.empty()) {  // possibly several statements (a migration)
      char* err = nullptr;
      if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        const std::string msg = err ? err : sqlite3_errmsg(db_);
        sqlite3_free(err);
        failStore(shown(), msg);
      }
      return;
    }
    query(sql, params, [](const Row&) {});
  }

  void query(const std::string& sql, const std::vector<Param>& params,
             const std::function<void(const Row&)>& row) override {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, numberedParameters(sql).c_str(), -1, &s, nullptr) != SQLITE_OK)
      failStore(shown(), sqlite3_errmsg(db_));
    const std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> owned(s, sqlite3_finalize);
    for (size_t i = 0; i < params.size(); ++i) bind(s, static_cast<int>(i) + 1, params[i]);
    const SqliteRow view(s);
    for (;;) {
      const int rc = sqlite3_step(s);
      if (rc == SQLITE_DONE) return;
      if (rc != SQLITE_ROW) failStore(shown(), sqlite3_errmsg(db_));
      row(view);
    }
  }

  bool hasTable(const std::string& table) override {
    return count("SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = $1", {table}) >
           0;
  }
  int tableCount() override { return count("SELECT count(*) FROM sqlite_schema", {}); }

 private:
  static void bind(sqlite3_stmt* s, int i, const Param& p) {
    if (const auto* n = std::get_if<std::int64_t>(&p)) sqlite3_bind_int64(s, i, *n);
    if (const auto* x = std::get_if<double>(&p)) sqlite3_bind_double(s, i, *x);  // NaN: NULL
    if (const auto* t = std::get_if<std::string>(&p))
      sqlite3_bind_text(s, i, t->c_str(), static_cast<int>(t->size()), SQLITE_TRANSIENT);
  }
  int count(const std::string& sql, const std::vector<Param>& params) {
    int n = 0;
    query(sql, params, [&](const Row& r) { n = static_cast<int>(r.integer(0)); });
    return n;
  }
  sqlite3* db_;
};

}  // namespace

[[noreturn]] void failStore(const std::string& shown, const std::string& what) {
  throw InputError("store " + shown + ": " + what);
}

std::unique_ptr<Connection> openSqlite(const StoreUrl& url, bool must_exist) {
  const std::string& path = url.target;
  std::error_code ec;
  const fs::path folder = fs::absolute(path).parent_path();
  if (!fs::is_directory(folder, ec))
    failStore(url.shown, "cannot open: folder " + folder.string() + " does not exist");
  if (must_exist && !fs::exists(path, ec)) failStore(url.shown, "no such file");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    failStore(url.shown, "not a regular file");
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  auto db = std::make_unique<SqliteConnection>(url.shown, raw);  // closes `raw` in all cases
  if (rc != SQLITE_OK) failStore(url.shown, std::string("cannot open: ") + sqlite3_errstr(rc));
  sqlite3_busy_timeout(raw, kBusyTimeoutMs);
  sqlite3_extended_result_codes(raw, 0);
  return db;
}

}  // namespace pbrcheck::store
