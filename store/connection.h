// One connection to a results store's database, behind the small interface both backends share:
// SQLite (sqlite_connection.cpp) and PostgreSQL through libpqxx (postgres_connection.cpp). SQL is
// written once, in the dialect both accept, with parameters $1, $2, ...; every error is an
// InputError naming the store.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "store/store_url.h"

namespace pbrcheck::store {

using Param = std::variant<std::int64_t, double, std::string>;  // NaN is stored as NULL

class Row {
 public:
  virtual ~Row() = default;
  virtual std::string text(int column) const = 0;
  virtual double real(int column) const = 0;  // NaN for NULL
  virtual std::int64_t integer(int column) const = 0;
};

class Connection {
 public:
  virtual ~Connection() = default;
  // `body` as one transaction that holds the store's write lock from its start (SQLite's BEGIN
  // IMMEDIATE, https://sqlite.org/lang_transaction.html; PostgreSQL's transaction-level advisory
  // lock, https://www.postgresql.org/docs/15/explicit-locking.html#ADVISORY-LOCKS): writers queue
  // for each other, so that a read-then-write inside it sees no other writer. Committed whole, or
  // rolled back on any exception (which goes on).
  virtual void transaction(const std::function<void()>& body) = 0;
  virtual void execute(const std::string& sql, const std::vector<Param>& params = {}) = 0;
  virtual void query(const std::string& sql, const std::vector<Param>& params,
                     const std::function<void(const Row&)>& row) = 0;
  virtual bool hasTable(const std::string& table) = 0;
  virtual int tableCount() = 0;  // the tables of the database (SQLite) or its current schema
  const std::string& shown() const { return shown_; }

 protected:
  explicit Connection(std::string shown) : shown_(std::move(shown)) {}

 private:
  std::string shown_;
};

// `must_exist`: a missing SQLite file is an error rather than a new store.
std::unique_ptr<Connection> openSqlite(const StoreUrl& url, bool must_exist);
std::unique_ptr<Connection> openPostgres(const StoreUrl& url);

// The InputError for a store: "store SHOWN: what".
[[noreturn]] void failStore(const std::string& shown, const std::string& what);

}  // namespace pbrcheck::store
