// `pbrcheck history`: one line per series of the store (runs, the last estimate with its interval,
// the clock), then one per change point (the commits and dates either side, the step, its p).
#include "cli/history_command.h"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "bench/change_points.h"
#include "io/error.h"
#include "store/results_store.h"

namespace pbrcheck::cli {
namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

std::string shortCommit(const std::string& commit) {
  return commit.empty() ? "?" : commit.substr(0, 12);
}

void printSeries(std::ostream& out, const std::string& name,
                 const std::vector<store::BenchRecord>& runs,
                 const bench::ChangePointOptions& options) {
  const store::BenchRecord& last = runs.back();
  out << name << ": " << runs.size() << (runs.size() == 1 ? " run" : " runs") << ", last "
      << format("%.3f ms [%.3f, %.3f]", last.estimate_ms, last.low_ms, last.high_ms) << " ("
      << last.clock << ", " << last.date << ")\n";
  std::vector<double> series;
  for (const auto& r : runs) series.push_back(r.estimate_ms);
  const auto changes = bench::changePoints(series, options);
  for (const bench::ChangePoint& c : changes) {
    const auto& before = runs[static_cast<size_t>(c.index - 1)];
    const auto& after = runs[static_cast<size_t>(c.index)];
    out << "  change at run " << c.index + 1 << ": " << shortCommit(before.commit) << " ("
        << before.date << ") -> " << shortCommit(after.commit) << " (" << after.date << "): "
        << format("%+.1f%% (%.3f -> %.3f ms), p ", 100.0 * c.step, c.mean_before, c.mean_after)
        << format("%.2g", c.p_value) << "\n";
  }
  if (changes.empty() && static_cast<int>(runs.size()) < 2 * options.min_segment)
    out << "  (too few runs to look for a change: " << 2 * options.min_segment << " needed)\n";
}

}  // namespace

void addHistoryCommand(CLI::App& app, HistoryOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "history",
      "List the series of a history store and their change points (E-divisive means with "
      "Welch's t-test; docs/BENCHMARKS.md, \"History and change points\")");
  sub->add_option("--store", o.store, "The history store: sqlite:PATH (bench --store)")->required();
  sub->add_option("--filter", o.filter,
                  "Series to list (a POSIX extended regular expression, as bench --filter)");
  sub->add_option("--alpha", o.alpha,
                  "Significance level of a change point (Welch's p times the splits searched; "
                  "default 0.01)")
      ->check(CLI::Range(1e-12, 0.5));
  sub->add_option("--min-segment", o.min_segment,
                  "Fewest runs on either side of a change point (default 4)")
      ->check(CLI::Range(2, 1000));
}

int runHistory(const HistoryOptions& o) {
  const auto results = store::ResultsStore::open(o.store, store::ResultsStore::Open::existing);
  const auto names = results.benchmarks(o.filter);
  if (names.empty()) {
    std::cout << "history " << results.shown() << ": no series"
              << (o.filter.empty() ? "" : " matches --filter " + o.filter) << "\n";
    return kExitPass;
  }
  const bench::ChangePointOptions options{.alpha = o.alpha, .min_segment = o.min_segment};
  for (const auto& name : names) printSeries(std::cout, name, results.series(name), options);
  return kExitPass;
}

}  // namespace pbrcheck::cli
