// Regression tracking of benchmarks: a run against a stored baseline, repetition by repetition,
// in the manner of Google Benchmark's tools/compare.py (which only reports) plus a rule that
// decides: a benchmark regresses when a two-sided Mann-Whitney U test rejects equal distributions
// at alpha AND its median time grew by more than min_relative_change.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace pbrcheck::bench {

// One benchmark's repetitions from a Google Benchmark JSON file: the entries with
// "run_type": "iteration" (aggregates such as _mean are skipped), times in nanoseconds.
struct BenchmarkRuns {
  std::string name;  // run_name (the name without the aggregate suffix)
  std::vector<double> real_ns, cpu_ns;
};

// InputError naming the file and the JSON path for a file that is not Google Benchmark JSON.
std::map<std::string, BenchmarkRuns> readBenchmarkJson(const std::filesystem::path& file);
std::map<std::string, BenchmarkRuns> parseBenchmarkJson(const std::string& text,
                                                        const std::string& file_name);
// The run's "context" (Google Benchmark's, with pbrcheck's own keys such as "bake_size"): the
// string values only.
std::map<std::string, std::string> readBenchmarkContext(const std::filesystem::path& file);

// The median of the values (the mean of the two middle ones for an even count); NaN for none.
double median(std::vector<double> values);

// Two-sided Mann-Whitney U test (normal approximation with tie and continuity corrections, exact
// for samples of 8 or fewer each): the p-value of "a and b come from the same distribution".
double mannWhitneyPValue(const std::vector<double>& a, const std::vector<double>& b);

struct CompareOptions {
  double alpha = 0.05;
  double min_relative_change = 0.05;  // 5%: compare.py colours a change red above +5%
};

struct BenchmarkDelta {
  std::string name;
  int baseline_n = 0, current_n = 0;
  double baseline_median_ns = 0.0, current_median_ns = 0.0;
  double relative_change = 0.0;  // (current - baseline) / baseline, of the medians (real time)
  double p_value = 1.0;
  bool regression = false, improvement = false;  // significant and beyond the minimum change
  bool missing = false;                          // in the baseline only, or in the run only
  // So few repetitions that no outcome reaches p < alpha: the smallest two-sided p-value of
  // m and n repetitions, 2 / C(m + n, m) (every a above every b), is alpha or more.
  bool too_few = false;
};

// 2 / C(m + n, m), at most 1: the smallest p-value mannWhitneyPValue can give for m and n values.
double smallestPValue(int m, int n);

std::vector<BenchmarkDelta> compareRuns(const std::map<std::string, BenchmarkRuns>& baseline,
                                        const std::map<std::string, BenchmarkRuns>& current,
                                        const CompareOptions& options = {});

// A table of the deltas; with `colour`, regressions red and improvements cyan (compare.py's
// convention).
void printDeltas(std::ostream& out, const std::vector<BenchmarkDelta>& deltas, bool colour);

}  // namespace pbrcheck::bench
