// The merge of a sharded bench run (bench --shard K/N): the N files of Google Benchmark JSON, each
// with the shard in its context, joined into one: the matrix's benchmarks of every shard, in shard
// order, and the calibration (bench/calibration.h) of the first shard, so that the merged file
// holds each benchmark of the unsharded run once, with its repetitions. The context is the first
// shard's, its "shard" replaced by "merged_shards".
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace pbrcheck::bench {

struct ShardRun {
  std::string name;  // the file, for messages
  nlohmann::json json;
  int benchmarks = 0;  // of a merge: the benchmarks it holds
  int shards = 0;      // of a merge: how many shards it joined
};

// The file's JSON; InputError naming it where it does not parse.
nlohmann::json readBenchmarkFile(const std::filesystem::path& file);

// InputError naming the file for runs that are not one sharded run's: a run with no "shard" in
// its context, a shard missing or twice, or shards of other counts, GPUs, drivers or bake sizes.
ShardRun mergeShardRuns(std::vector<ShardRun> shards);

}  // namespace pbrcheck::bench
