#include "reports/history_input.h"

#include <filesystem>

#include "io/error.h"

namespace pbrcheck::reports {

HistoryInput loadHistory(const std::string& url, const std::string& filter) {
  // HistoryStore::open creates a missing file (bench --store starts a history so); a reader
  // given a misspelt path would show an empty history instead of saying so.
  const std::string scheme = "sqlite:";
  if (url.rfind(scheme, 0) == 0 && url.size() > scheme.size()) {
    const std::string path = url.substr(scheme.size());
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
      throw InputError("history store " + path + ": no such file (bench --store writes one)");
  }
  const auto store = bench::HistoryStore::open(url);
  HistoryInput in{.store = store.path(), .filter = filter, .series = {}};
  for (const auto& name : store.benchmarks(filter))
    in.series.push_back({.benchmark = name, .runs = store.series(name)});
  return in;
}

}  // namespace pbrcheck::reports
