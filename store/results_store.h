// The results store (issue 14): every result pbrcheck produces, in one database with one schema,
// SQLite (`sqlite:PATH`, the embedded default) or PostgreSQL (`postgresql://...`, for a team or
// a fleet). A run of validate, bake or render keeps its result document (the pbrcheck-result
// schema of reports/result_json.h, as its result file holds it) and one row per check; a run of
// bench keeps one row per benchmark. A run has an id: writing it again replaces it whole (a task
// retried by a scheduler leaves one copy), in one transaction, so that many writers at once lose
// nothing and duplicate nothing. docs/STORE.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "check/result.h"
#include "store/bench_record.h"
#include "store/connection.h"

namespace pbrcheck::store {

struct RunSummary {
  std::string run_id, tool, date, commit, machine, gpu, driver, shard;
  bool pass = true;
};

struct StoredCheck {  // one check of one stored run (check::CheckSummary with its stage)
  std::string run_id, stage, group, name, where;
  bool pass = true;
  double closeness = 0, value = 0, threshold = 0;  // threshold NaN where there is none
};

class ResultsStore {
 public:
  enum class Open { create, existing };
  // InputError naming the store (its password hidden): a bad URL, a server that cannot be reached
  // or refuses the credentials, a file or database that is not a pbrcheck store, a newer schema.
  // An older store is migrated. Open::existing refuses a missing SQLite file or an empty database
  // (a reader does not make a store).
  static ResultsStore open(const std::string& url, Open mode = Open::create);

  // A run of validate, bake or render. InputError where `run_id` is a run of another tool.
  void writeRun(const std::string& run_id, const std::string& shard,
                const check::ResultDocument& document);
  // A run of bench (`tool` "pbrcheck bench" or "pbrcheck bench --ab") on this machine: its rows
  // replace any the run had. Every record carries `run_id`; the first's date, commit, GPU and
  // driver are the run's.
  void writeBench(const std::string& run_id, const std::string& tool, const std::string& shard,
                  bool pass, const std::vector<BenchRecord>& records);

  // The runs in date order, then id; those of `tool` where given.
  std::vector<RunSummary> runs(const std::string& tool = "") const;
  // A stored run's document, read back by the strict reader (InputError for an unknown id).
  check::ResultDocument document(const std::string& run_id) const;
  std::vector<StoredCheck> checks(const std::string& run_id) const;

  // The benchmarks stored, sorted; those matching `filter_regex` (POSIX ERE, searched as bench
  // --filter is) where given.
  std::vector<std::string> benchmarks(const std::string& filter_regex = "") const;
  // The runs of one benchmark in date order, then run_id.
  std::vector<BenchRecord> series(const std::string& benchmark) const;
  // The benchmarks of one bench run, by name.
  std::vector<BenchRecord> benchRun(const std::string& run_id) const;

  const std::string& shown() const { return db_->shown(); }

 private:
  explicit ResultsStore(std::unique_ptr<Connection> db) : db_(std::move(db)) {}
  void writeRunRow(const RunSummary& run, const std::string& document);
  std::vector<BenchRecord> benchRows(const std::string& column, const std::string& value) const;
  std::unique_ptr<Connection> db_;
};

}  // namespace pbrcheck::store
