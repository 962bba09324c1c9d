#include "reports/history_input.h"

#include <filesystem>

#include "io/error.h"

namespace pbrcheck::reports {

HistoryInput loadHistory(const std::string& url, const std::string& filter) {
  // Open::existing: a reader given a misspelt path would show an empty history instead of saying
  // so.
  const auto results = store::ResultsStore::open(url, store::ResultsStore::Open::existing);
  HistoryInput in{.store = results.shown(), .filter = filter, .series = {}};
  for (const auto& name : results.benchmarks(filter))
    in.series.push_back({.benchmark = name, .runs = results.series(name)});
  return in;
}

}  // namespace pbrcheck::reports
