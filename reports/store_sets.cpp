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
  // The latest run of each command in each column (runs are in date order), found first so that
  // only those are read whole: a store of 10^4 runs reads 50 documents for 50 columns.
  std::map<std::string, ResultSet> sets;
  std::vector<std::string> order;
  std::map<std::pair<std::string, std::string>, const store::RunSummary*> latest;
  for (const auto& r : runs) {
    const std::string key = r.gpu + " | " + r.driver;
    if (sets.try_emplace(key).second) {
      order.push_back(key);
      sets[key].label = r.gpu;
      sets[key].from_store = true;
    }
    latest[{key, r.tool}] = &r;
  }
  for (const auto& [key_tool, r] : latest) {
    ResultSet& set = sets[key_tool.first];
    if (auto* slot = slotOf(set, r->tool)) {
      *slot = ResultFile{{}, results.document(r->run_id)};
      continue;
    }
    for (const auto& b : results.benchRun(r->run_id)) set.stored_bench.push_back(b);  // bench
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
