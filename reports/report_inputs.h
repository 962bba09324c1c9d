// The results `pbrcheck report` reads: one result set per argument, a folder (searched one level
// deep) or a single file, each JSON file recognised by its content:
//   a result document (reports/result_json.h)   validate.json (validate --out DIR, or --json),
//                                              render.json and check.json (render -o, --check),
//                                              bake.json (bake -o)
//   Google Benchmark JSON (bench --out FILE)   {"context": ..., "benchmarks": [...]}
// Everything is read through the typed readers: the report sees check::ResultDocuments and
// bench::BenchmarkRuns, never raw JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/compare.h"
#include "check/result.h"
#include "store/bench_record.h"

namespace pbrcheck::reports {

struct ResultFile {
  std::filesystem::path file;  // the JSON file; its folder holds the images it names
  check::ResultDocument doc;
  std::filesystem::path imagePath(const check::StageImage& image) const {
    return file.parent_path() / image.file;
  }
};

struct BenchFile {
  std::filesystem::path file;
  std::map<std::string, std::string> context;  // Google Benchmark's context, as strings
  std::map<std::string, bench::BenchmarkRuns> runs;
};

struct ResultSet {
  std::string label;  // the argument as given
  std::optional<ResultFile> validate, render, render_check, bake;
  std::optional<BenchFile> bench;
  // Read from a results store (reports/store_sets.h): the documents have no folder (their images
  // are not at hand), and a bench run is its stored medians with their intervals.
  bool from_store = false;
  std::vector<store::BenchRecord> stored_bench;

  // The result documents of the set, in the order validate, render, render --check, bake.
  std::vector<const ResultFile*> documents() const;
  // Provenance of the first document; for a set of a bench run only, what its context says.
  check::Provenance provenance() const;
};

// InputError naming the path: missing, unreadable, malformed JSON, or holding no result.
ResultSet loadResultSet(const std::filesystem::path& path);

}  // namespace pbrcheck::reports
