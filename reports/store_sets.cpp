#include "reports/store_sets.h"

#include <map>

#include "io/error.h"
#include "store/results_store.h"
#include "store/run_select.h"

namespace pbrcheck::reports {
namespace {

std::optional<ResultFile>* slotOf(ResultSet& set, const std::string& tool) {
  if (tool == "pbrcheck validate") return &set.validate;
  if (tool == "pbrcheck render") return &set.render;
  if (tool == "pbrcheck render --check") return &set.render_check;
  if (tool == "pbrcheck bake") return &set.bake;
  return nullptr;
}

}  // namespace

std::vector<ResultSet> loadStoreSets(const std::string& url, const std::string& select) {
  const store::RunSelect selected(select);
  const auto results = store::ResultsStore::open(url, store::ResultsStore::Open::existing);
  std::vector<store::RunSummary> runs;
  for (const auto& r : results.runs())
    if (selected(r)) runs.push_back(r);
  if (runs.empty() && !select.empty())
    throw InputError("store " + results.shown() + ": no run matches --select " + select);
  // Runs in date order: a later run of a command replaces an earlier one in its set.
  std::map<std::string, ResultSet> sets;
  std::vector<std::string> order;
  for (const auto& r : runs) {
    const std::string key = r.gpu + " | " + r.driver;
    auto [it, fresh] = sets.try_emplace(key);
    ResultSet& set = it->second;
    if (fresh) {
      order.push_back(key);
      set.label = r.gpu;
      set.from_store = true;
    }
    if (auto* slot = slotOf(set, r.tool))
      *slot = ResultFile{{}, results.document(r.run_id)};
    else  // bench, bench --ab: its rows, a later run's replacing an earlier's
      for (const auto& b : results.benchRun(r.run_id)) {
        std::erase_if(set.stored_bench,
                      [&](const store::BenchRecord& x) { return x.benchmark == b.benchmark; });
        set.stored_bench.push_back(b);
      }
  }
  std::vector<ResultSet> out;
  std::map<std::string, int> labels;
  for (const auto& key : order) labels[sets[key].label]++;
  for (const auto& key : order) {
    out.push_back(std::move(sets[key]));
    if (labels[out.back().label] > 1) out.back().label = key;  // the driver tells them apart
  }
  return out;
}

}  // namespace pbrcheck::reports
