#include "store/results_store.h"

#include <regex.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "io/error.h"
#include "reports/result_json.h"
#include "store/schema.h"
#include "util/provenance.h"

namespace pbrcheck::store {
namespace {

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

constexpr const char* kRunColumns =
    "run_id, tool, date, commit_id, machine, gpu, driver, shard, pass";

RunSummary runSummary(const Row& r) {
  return {r.text(0), r.text(1), r.text(2), r.text(3),        r.text(4),
          r.text(5), r.text(6), r.text(7), r.integer(8) != 0};
}

std::int64_t flag(bool b) { return b ? 1 : 0; }

// Sorted here, byte by byte, not by the database: a PostgreSQL collation may order text otherwise.
template <typename T>
void sortByDate(std::vector<T>& v) {
  std::stable_sort(v.begin(), v.end(), [](const T& a, const T& b) {
    return std::tie(a.date, a.run_id) < std::tie(b.date, b.run_id);
  });
}

}  // namespace

ResultsStore ResultsStore::open(const std::string& url, Open mode) {
  const StoreUrl u = parseStoreUrl(url);
  std::unique_ptr<Connection> db =
      u.backend == Backend::sqlite ? openSqlite(u, mode == Open::existing) : openPostgres(u);
  if (mode == Open::existing && schemaVersion(*db) == 0)
    failStore(db->shown(), "an empty database, not yet a pbrcheck store (--store writes one)");
  migrate(*db, u.backend);
  return ResultsStore(std::move(db));
}

// Under the write lock: the run's row, after refusing an id that another tool's run holds.
void ResultsStore::writeRunRow(const RunSummary& run, const std::string& document) {
  std::string held;
  db_->query("SELECT tool FROM runs WHERE run_id = $1", {run.run_id},
             [&](const Row& r) { held = r.text(0); });
  if (!held.empty() && held != run.tool)
    failStore(shown(), "run id " + run.run_id + " is a run of `" + held + "`, not of `" + run.tool +
                           "`; give this run another --run-id");
  db_->execute("DELETE FROM checks WHERE run_id = $1", {run.run_id});
  db_->execute("DELETE FROM bench_results WHERE run_id = $1", {run.run_id});
  db_->execute(
      "INSERT INTO runs VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10) ON CONFLICT (run_id) DO "
      "UPDATE SET tool = excluded.tool, date = excluded.date, commit_id = excluded.commit_id, "
      "machine = excluded.machine, gpu = excluded.gpu, driver = excluded.driver, shard = "
      "excluded.shard, pass = excluded.pass, document = excluded.document",
      {run.run_id, run.tool, run.date, run.commit, run.machine, run.gpu, run.driver, run.shard,
       flag(run.pass), document});
}

void ResultsStore::writeRun(const std::string& run_id, const std::string& shard,
                            const check::ResultDocument& document) {
  const check::Provenance& p = document.provenance;
  const RunSummary run{run_id,
                       document.tool,
                       p.invocation.date,
                       p.build.commit,
                       p.invocation.machine,
                       p.gpu.renderer,
                       p.gpu.driver,
                       shard,
                       document.pass()};
  const std::string json = reports::toJson(document).dump();
  db_->transaction([&] {
    writeRunRow(run, json);
    std::int64_t position = 0;
    for (const check::StageResult& stage : document.stages)
      for (const check::CheckSummary& c : stage.checks())
        db_->execute("INSERT INTO checks VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10)",
                     {run_id, position++, stage.id, c.group, c.name, flag(c.pass), c.closeness,
                      c.value, c.threshold.value_or(std::nan("")), c.where});
  });
}

void ResultsStore::writeBench(const std::string& run_id, const std::string& tool,
                              const std::string& shard, bool pass,
                              const std::vector<BenchRecord>& records) {
  // This process's machine, as a result document's provenance has it.
  RunSummary run{run_id, tool, "", "", util::invocation().machine, "", "", shard, pass};
  if (!records.empty()) {
    const BenchRecord& r = records.front();
    run.date = r.date, run.commit = r.commit, run.gpu = r.gpu, run.driver = r.driver;
  }
  db_->transaction([&] {
    writeRunRow(run, "");
    for (const BenchRecord& r : records)
      db_->execute(
          "INSERT INTO bench_results VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12)",
          {run_id, r.benchmark, r.commit, r.date, r.gpu, r.driver, r.clock, r.estimate_ms, r.low_ms,
           r.high_ms, std::int64_t{r.samples}, r.statistics_json});
  });
}

std::vector<RunSummary> ResultsStore::runs(const std::string& tool) const {
  std::vector<RunSummary> out;
  const std::string sql = std::string("SELECT ") + kRunColumns + " FROM runs" +
                          (tool.empty() ? "" : " WHERE tool = $1");
  db_->query(sql, tool.empty() ? std::vector<Param>{} : std::vector<Param>{tool},
             [&](const Row& r) { out.push_back(runSummary(r)); });
  sortByDate(out);
  return out;
}

check::ResultDocument ResultsStore::document(const std::string& run_id) const {
  std::string text;
  bool found = false;
  db_->query("SELECT document FROM runs WHERE run_id = $1", {run_id}, [&](const Row& r) {
    text = r.text(0);
    found = true;
  });
  const std::string where = "store " + shown() + ", run " + run_id;
  if (!found) throw InputError(where + ": no such run");
  if (text.empty()) throw InputError(where + ": a bench run, which has no result document");
  const auto json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded()) throw InputError(where + ": the stored document is not JSON");
  return reports::readResultDocument(json, where);
}

std::vector<StoredCheck> ResultsStore::checks(const std::string& run_id) const {
  std::vector<StoredCheck> out;
  db_->query(
      "SELECT run_id, stage, check_group, name, location, pass, closeness, value, threshold FROM "
      "checks WHERE run_id = $1 ORDER BY position",
      {run_id}, [&](const Row& r) {
        out.push_back({r.text(0), r.text(1), r.text(2), r.text(3), r.text(4), r.integer(5) != 0,
                       r.real(6), r.real(7), r.real(8)});
      });
  return out;
}

std::vector<std::string> ResultsStore::benchmarks(const std::string& filter) const {
  const Filter match(filter);
  std::vector<std::string> names;
  db_->query("SELECT DISTINCT benchmark FROM bench_results", {}, [&](const Row& r) {
    if (std::string name = r.text(0); match(name)) names.push_back(std::move(name));
  });
  std::sort(names.begin(), names.end());
  return names;
}

// `column` is one of this file's names, never the caller's text.
std::vector<BenchRecord> ResultsStore::benchRows(const std::string& column,
                                                 const std::string& value) const {
  std::vector<BenchRecord> out;
  db_->query(
      "SELECT run_id, benchmark, commit_id, date, gpu, driver, clock, estimate_ms, low_ms, "
      "high_ms, samples, statistics_json FROM bench_results WHERE " +
          column + " = $1",
      {value}, [&](const Row& r) {
        out.push_back({r.text(0), r.text(1), r.text(2), r.text(3), r.text(4), r.text(5), r.text(6),
                       r.real(7), r.real(8), r.real(9), static_cast<int>(r.integer(10)),
                       r.text(11)});
      });
  return out;
}

std::vector<BenchRecord> ResultsStore::series(const std::string& benchmark) const {
  std::vector<BenchRecord> out = benchRows("benchmark", benchmark);
  sortByDate(out);
  return out;
}

std::vector<BenchRecord> ResultsStore::benchRun(const std::string& run_id) const {
  std::vector<BenchRecord> out = benchRows("run_id", run_id);
  std::sort(out.begin(), out.end(),
            [](const BenchRecord& a, const BenchRecord& b) { return a.benchmark < b.benchmark; });
  return out;
}

}  // namespace pbrcheck::store
