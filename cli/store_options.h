// Writing a run into the results store (store/results_store.h) at the end of a command, after its
// files are on disk: a store that cannot be reached is an input error (exit 2) naming it, and the
// files stay written.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "check/result.h"
#include "cli/commands.h"
#include "store/bench_record.h"

namespace pbrcheck::cli {

// The run's id: --run-id, else a new one (store/run_id.h).
std::string runIdOf(const StoreOptions& store);

// Where --store was given: `document` as run `run_id`; prints "Stored as run ID in STORE".
void storeRun(const StoreOptions& store, const std::string& run_id,
              const check::ResultDocument& document, std::ostream& out);
void storeBench(const StoreOptions& store, const std::string& run_id, const std::string& tool,
                bool pass, const std::vector<store::BenchRecord>& records, std::ostream& out);

}  // namespace pbrcheck::cli
