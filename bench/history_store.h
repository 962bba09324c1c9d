// The history of benchmark results (issue 12, `bench --store`, `pbrcheck history`): one row per
// benchmark per run with its provenance, in an embedded SQLite database (https://sqlite.org),
// named by a URL `sqlite:PATH`. The schema is versioned by PRAGMA user_version
// (https://sqlite.org/pragma.html#pragma_user_version) and migrated in one transaction; writers
// take the write lock up front (BEGIN IMMEDIATE, https://sqlite.org/lang_transaction.html) and
// wait for each other through SQLite's busy timeout, so that several processes writing one store
// lose nothing.
#pragma once

#include <memory>
#include <string>
#include <vector>

struct sqlite3;

namespace pbrcheck::bench {

struct BenchRecord {      // one benchmark in one run
  std::string run_id;     // unique per run (the caller makes it: e.g. time + pid + random)
  std::string benchmark;  // "Frame/all/r0.50/640x360" or "ab:Frame/all/r0.50/640x360"
  std::string commit, date /* ISO 8601 UTC */, gpu, driver, clock /* "cpu" | "wall" | "gl_timer" */;
  double estimate_ms = 0, low_ms = 0, high_ms = 0;  // the median and its confidence interval
  int samples = 0;
  std::string statistics_json;  // free-form extra statistics (e.g. the A/B ratio interval)
};

// The schema version this build writes and reads.
inline constexpr int kHistorySchemaVersion = 1;

class HistoryStore {
 public:
  // InputError (io/error.h) naming the store for a bad URL, an unopenable file, a file that is not
  // a pbrcheck store, or a store of a newer schema version. A missing file is created.
  static HistoryStore open(const std::string& url);

  // One transaction; the same (run_id, benchmark) written again replaces its row.
  void write(const std::vector<BenchRecord>& run);
  // The benchmarks stored, sorted; those matching `filter_regex` (POSIX ERE, searched as bench
  // --filter is) where given.
  std::vector<std::string> benchmarks(const std::string& filter_regex = "") const;
  // The runs of one benchmark in date order, then run_id.
  std::vector<BenchRecord> series(const std::string& benchmark) const;

  const std::string& path() const { return path_; }

 private:
  struct Close {
    void operator()(sqlite3* db) const;
  };
  HistoryStore(std::string path, std::unique_ptr<sqlite3, Close> db);
  std::string path_;
  std::unique_ptr<sqlite3, Close> db_;
};

}  // namespace pbrcheck::bench
