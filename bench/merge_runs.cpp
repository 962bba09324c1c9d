#include "bench/merge_runs.h"

#include <algorithm>
#include <cstdio>

#include "bench/calibration.h"
#include "io/error.h"
#include "io/json_reader.h"

namespace pbrcheck::bench {
namespace {

struct Indexed {
  int index = 0, count = 0;
  ShardRun* run = nullptr;
};

std::string contextOf(const ShardRun& r, const char* key) {
  const auto& c = r.json.at("context");
  return c.contains(key) && c[key].is_string() ? c[key].get<std::string>() : "";
}

}  // namespace

nlohmann::json readBenchmarkFile(const std::filesystem::path& file) { return parseJsonFile(file); }

ShardRun mergeShardRuns(std::vector<ShardRun> shards) {
  std::vector<Indexed> order;
  for (auto& s : shards) {
    if (!s.json.is_object() || !s.json.contains("context") || !s.json["context"].is_object() ||
        !s.json.contains("benchmarks") || !s.json["benchmarks"].is_array())
      throw InputError(s.name + ": not a run of pbrcheck bench (Google Benchmark JSON)");
    const std::string shard = contextOf(s, "shard");
    int k = 0, n = 0;
    if (shard.empty() || std::sscanf(shard.c_str(), "%d/%d", &k, &n) != 2 || k < 1 || k > n)
      throw InputError(s.name +
                       ": not a shard's run (its context has no \"shard\"; bench --shard " +
                       "K/N writes one)");
    order.push_back({k - 1, n, &s});
  }
  std::sort(order.begin(), order.end(),
            [](const Indexed& a, const Indexed& b) { return a.index < b.index; });
  const ShardRun& first = *order.front().run;
  const int n = order.front().count;
  for (size_t i = 0; i < order.size(); ++i) {
    const ShardRun& s = *order[i].run;
    if (order[i].count != n)
      throw InputError(s.name + ": a shard of " + std::to_string(order[i].count) + ", but " +
                       first.name + " of " + std::to_string(n));
    if (i > 0 && order[i].index == order[i - 1].index)
      throw InputError(s.name + " and " + order[i - 1].run->name + " are both shard " +
                       contextOf(s, "shard"));
    for (const char* key : {"gl_renderer", "egl_driver", "gl_version", "bake_size", "pbrcheck"})
      if (contextOf(s, key) != contextOf(first, key))
        throw InputError(s.name + ": its " + key + " is " + contextOf(s, key) + ", " + first.name +
                         "'s " + contextOf(first, key) +
                         ": shards of one run come from one build, GPU, driver and bake size");
  }
  for (int k = 0; k < n; ++k)
    if (static_cast<int>(order.size()) <= k || order[static_cast<size_t>(k)].index != k)
      throw InputError("merge: bench shard " + std::to_string(k + 1) + "/" + std::to_string(n) +
                       " is missing (" + std::to_string(order.size()) + " of " + std::to_string(n) +
                       " given)");
  ShardRun out;
  out.name = "merge";
  out.json = {{"context", first.json["context"]}, {"benchmarks", nlohmann::json::array()}};
  out.json["context"].erase("shard");
  out.json["context"]["merged_shards"] = std::to_string(n);
  std::vector<std::string> names;
  for (const auto& o : order)
    for (const auto& b : o.run->json["benchmarks"]) {
      const std::string name = b.value("run_name", b.value("name", ""));
      if (isCalibration(name) && o.index != 0) continue;  // the first shard's calibration
      out.json["benchmarks"].push_back(b);
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  out.benchmarks = static_cast<int>(names.size());
  out.shards = n;
  return out;
}

}  // namespace pbrcheck::bench
