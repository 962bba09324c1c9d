#include "reports/store_sets.h"

#include <algorithm>
#include <iostream>
#include <map>

#include "bench/calibration.h"
#include "check/merge.h"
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

// A run as the report sees it: one stored run, or the shards of one sharded run (stored as
// ID:KofN, cli/store_options.h), N of N.
struct Run {
  std::string id, tool;
  std::vector<const store::RunSummary*> shards;  // the stored runs, one where unsharded
};

// The id of the run a stored run belongs to: a shard's without its ":KofN".
std::string runOf(const store::RunSummary& r) {
  if (r.shard.empty()) return r.run_id;
  const size_t colon = r.run_id.rfind(':');
  return colon == std::string::npos ? r.run_id : r.run_id.substr(0, colon);
}

// Whether every shard of a sharded run is stored (one of each K of N); says which are missing.
bool complete(const Run& run, const std::string& store) {
  if (run.shards.size() == 1 && run.shards.front()->shard.empty()) return true;
  const check::Shard first = check::parseShard(run.shards.front()->shard, "shard");
  std::vector<bool> seen(static_cast<size_t>(first.count), false);
  for (const auto* r : run.shards) {
    const check::Shard s = check::parseShard(r->shard, "shard");
    if (s.count == first.count) seen[static_cast<size_t>(s.index)] = true;
  }
  const auto have = std::count(seen.begin(), seen.end(), true);
  if (have == first.count) return true;
  std::cerr << "pbrcheck: store " << store << ": run " << run.id << " has " << have << " of its "
            << first.count << " shards; the report leaves it out\n";
  return false;
}

// A sharded run's document: its shards' merged (check/merge.h).
check::ResultDocument documentOf(const store::ResultsStore& results, const Run& run) {
  if (run.shards.size() == 1 && run.shards.front()->shard.empty())
    return results.document(run.shards.front()->run_id);
  std::vector<check::ShardResult> shards;
  for (const auto* r : run.shards)
    shards.push_back(
        {"store " + results.shown() + ", run " + r->run_id, results.document(r->run_id)});
  return check::mergeShards(std::move(shards));
}

// A sharded bench run's benchmarks: every shard's matrix, the first shard's calibration.
std::vector<store::BenchRecord> benchOf(const store::ResultsStore& results, const Run& run) {
  std::vector<store::BenchRecord> out;
  for (const auto* r : run.shards) {
    const bool first = r->shard.empty() || check::parseShard(r->shard, "shard").index == 0;
    for (auto& b : results.benchRun(r->run_id))
      if (first || b.benchmark.rfind(bench::kCalibrationPrefix, 0) != 0)
        out.push_back(std::move(b));
  }
  return out;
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
  // The latest run of each command in each column (runs are in date order; a sharded run's shards
  // are one run, of its latest shard's date), found first so that only those are read whole: a
  // store of 10^4 runs reads 50 documents for 50 columns.
  std::map<std::string, ResultSet> sets;
  std::vector<std::string> order;
  std::map<std::pair<std::string, std::string>, Run> runs_by_id;  // (run, tool)
  // Per column and command, its runs in date order (of their latest shard).
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<std::string, std::string>>>
      latest;
  for (const auto& r : runs) {
    const std::string key = r.gpu + " | " + r.driver;
    if (sets.try_emplace(key).second) {
      order.push_back(key);
      sets[key].label = r.gpu;
      sets[key].from_store = true;
    }
    Run& run = runs_by_id[{runOf(r), r.tool}];
    run.id = runOf(r);
    run.tool = r.tool;
    run.shards.push_back(&r);
    auto& list = latest[{key, r.tool}];
    std::erase(list, std::pair{run.id, r.tool});
    list.emplace_back(run.id, r.tool);
  }
  for (const auto& [key_tool, ids] : latest) {
    // The latest complete run: a sharded run missing a shard gives way to the one before it.
    const Run* chosen = nullptr;
    for (auto it = ids.rbegin(); it != ids.rend() && !chosen; ++it)
      if (complete(runs_by_id.at(*it), results.shown())) chosen = &runs_by_id.at(*it);
    if (!chosen) continue;
    const Run& run = *chosen;
    ResultSet& set = sets[key_tool.first];
    if (auto* slot = slotOf(set, run.tool)) {
      *slot = ResultFile{{}, documentOf(results, run)};
      continue;
    }
    for (auto& b : benchOf(results, run)) set.stored_bench.push_back(std::move(b));  // bench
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
