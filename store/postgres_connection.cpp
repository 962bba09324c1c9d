// The PostgreSQL backend of a results store, through libpqxx (https://pqxx.org/libpqxx/): a
// server many machines write at once. Parameters travel as text, doubles with 17 significant
// digits (exact), NaN and the infinities by PostgreSQL's own spellings.
#include <pqxx/pqxx>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "store/connection.h"

namespace pbrcheck::store {
namespace {

// Every writer of every pbrcheck store takes this transaction-level advisory lock first
// (pg_advisory_xact_lock; the number is arbitrary, "pbrc" in ASCII).
constexpr const char* kLock = "SELECT pg_advisory_xact_lock(1885499971)";

std::optional<std::string> asText(const Param& p) {
  if (const auto* n = std::get_if<std::int64_t>(&p)) return std::to_string(*n);
  if (const auto* t = std::get_if<std::string>(&p)) return *t;
  const double x = std::get<double>(p);
  if (std::isnan(x)) return std::nullopt;  // NULL, as SQLite stores a NaN
  if (std::isinf(x)) return x > 0 ? "Infinity" : "-Infinity";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return std::string(buf);
}

// libpq's messages run over several lines ("connection to server ... failed: FATAL: ..."); the
// first two say it.
std::string firstLines(const std::string& what) {
  std::string out;
  int lines = 0;
  for (char c : what) {
    if (c == '\n') {
      if (++lines == 2) break;
      out += ' ';
      continue;
    }
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

class PostgresRow final : public Row {
 public:
  explicit PostgresRow(const pqxx::row& r) : r_(r) {}
  std::string text(int c) const override { return r_[c].is_null() ? "" : r_[c].c_str(); }
  double real(int c) const override {
    return r_[c].is_null() ? std::nan("") : std::strtod(r_[c].c_str(), nullptr);
  }
  std::int64_t integer(int c) const override {
    return r_[c].is_null() ? 0 : std::strtoll(r_[c].c_str(), nullptr, 10);
  }

 private:
  const pqxx::row& r_;
};

class PostgresConnection final : public Connection {
 public:
  PostgresConnection(std::string shown, std::unique_ptr<pqxx::connection> c)
      : Connection(std::move(shown)), c_(std::move(c)) {}

  void transaction(const std::function<void()>& body) override {
    guarded([&] {
      pqxx::work w(*c_);
      txn_ = &w;
      try {
        w.exec(kLock);
        body();
        txn_ = nullptr;
        w.commit();
      } catch (...) {
        txn_ = nullptr;
        throw;  // pqxx::work aborts on destruction
      }
    });
  }

  void execute(const std::string& sql, const std::vector<Param>& params) override {
    run(sql, params);
  }

  void query(const std::string& sql, const std::vector<Param>& params,
             const std::function<void(const Row&)>& row) override {
    const pqxx::result result = run(sql, params);
    for (const pqxx::row& r : result) row(PostgresRow(r));
  }

  bool hasTable(const std::string& table) override {
    return count(
               "SELECT count(*) FROM information_schema.tables WHERE table_schema = "
               "current_schema() AND table_name = $1",
               {table}) > 0;
  }
  int tableCount() override {
    return count(
        "SELECT count(*) FROM information_schema.tables WHERE table_schema = current_schema()", {});
  }

 private:
  // libpqxx's exceptions as InputErrors naming the store; InputErrors pass through.
  template <typename F>
  auto guarded(F f) -> decltype(f()) {
    try {
      return f();
    } catch (const pqxx::failure& e) {
      failStore(shown(), firstLines(e.what()));
    }
  }

  pqxx::result run(const std::string& sql, const std::vector<Param>& params) {
    return guarded([&] {
      std::vector<std::optional<std::string>> text;
      for (const Param& p : params) text.push_back(asText(p));
      std::vector<const char*> values;
      for (const auto& t : text) values.push_back(t ? t->c_str() : nullptr);
      if (txn_) return exec(*txn_, sql, values);
      pqxx::work w(*c_);
      pqxx::result r = exec(w, sql, values);
      w.commit();
      return r;
    });
  }

  static pqxx::result exec(pqxx::transaction_base& t, const std::string& sql,
                           const std::vector<const char*>& values) {
    if (values.empty()) return t.exec(sql);
    return t.exec_params(sql, pqxx::prepare::make_dynamic_params(values));
  }

  int count(const std::string& sql, const std::vector<Param>& params) {
    int n = 0;
    query(sql, params, [&](const Row& r) { n = static_cast<int>(r.integer(0)); });
    return n;
  }

  std::unique_ptr<pqxx::connection> c_;
  pqxx::transaction_base* txn_ = nullptr;  // the open transaction(), if any
};

}  // namespace

std::unique_ptr<Connection> openPostgres(const StoreUrl& url) {
  try {
    auto c = std::make_unique<pqxx::connection>(url.target);
    c->set_variable("client_min_messages", "warning");  // no NOTICEs on stderr
    return std::make_unique<PostgresConnection>(url.shown, std::move(c));
  } catch (const pqxx::failure& e) {
    failStore(url.shown, "cannot connect: " + firstLines(e.what()));
  } catch (const std::invalid_argument& e) {
    failStore(url.shown, std::string("not a PostgreSQL connection URI: ") + e.what());
  }
}

}  // namespace pbrcheck::store
