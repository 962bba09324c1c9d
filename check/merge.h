// The merge of a sharded run (check/shard.h): the N results of `validate --shard K/N`, K = 1..N,
// joined into the result of the run in one piece. Each stage's mutants go back to their places,
// the stage's own checks come from the shard that ran them, and the split BRDF sweep's statistics
// are merged accumulator by accumulator in shard order (check/term_stats.h), so that the counts,
// the maxima and the worst cases, the histogram's percentiles, the bias statistic and so every
// verdict are those of the unsharded run, bit for bit. Only the timings and the provenance's
// command line differ. `pbrcheck merge` writes it; the report reads a store's shards through it.
#pragma once

#include <string>
#include <vector>

#include "check/result.h"

namespace pbrcheck::check {

struct ShardResult {
  std::string name;  // the file or stored run it came from, for messages
  ResultDocument document;
};

// InputError naming the input for shards that are not one run's: a result that is no shard's, a
// shard missing or twice, shards of different counts, commands, commits, GPUs or drivers, or of
// different inputs (a stage's parameters), or parts that do not tile the run.
ResultDocument mergeShards(std::vector<ShardResult> shards);

}  // namespace pbrcheck::check
