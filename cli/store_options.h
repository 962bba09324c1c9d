// Writing a run into the results store (store/results_store.h) at the end of a command, after its
// files are on disk: a store that cannot be reached is an input error (exit 2) naming it, and the
// files stay written.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "check/result.h"
#include "check/shard.h"
#include "cli/commands.h"
#include "store/bench_record.h"

namespace pbrcheck::cli {

// The run's id: --run-id, else a new one (store/run_id.h).
std::string runIdOf(const StoreOptions& store);
// A shard's stored run id: the run's, then ":KofN" ("42.validate:3of8"). The store's readers put
// the shards of one run id back together (reports/store_sets.h).
std::string shardRunId(const std::string& run_id, const check::Shard& shard);
// --shard with --store needs --run-id (the shards of one run share it): InputError otherwise.
void checkShardStore(const StoreOptions& store, const check::Shard& shard);

// Where --store was given: `document` as run `run_id`; prints "Stored as run ID in STORE".
void storeRun(const StoreOptions& store, const std::string& run_id,
              const check::ResultDocument& document, std::ostream& out);
// A run of bench (its shard's, where `shard` is one).
void storeBench(const StoreOptions& store, const std::string& run_id, const std::string& tool,
                bool pass, const std::vector<store::BenchRecord>& records, std::ostream& out,
                const check::Shard& shard = {});

}  // namespace pbrcheck::cli
