// `bench --store sqlite:PATH`: each run's figures as rows of the history store
// (store/results_store.h), with their provenance, for `pbrcheck history` and the report's trends.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/ab_compare.h"
#include "bench/compare.h"
#include "gpu/context.h"
#include "store/results_store.h"

namespace pbrcheck::cli {

// The provenance every row of one run shares: its id, the commit (--commit, else the build's),
// the date, the GPU and driver.
struct RunProvenance {
  std::string run_id, commit, date, gpu, driver;
};
RunProvenance runProvenance(const std::string& run_id, const std::string& commit,
                            const gpu::GpuInfo& gpu);

// The matrix run: one row per benchmark, its median frame time (wall, after glFinish) with the
// median's interval over the repetitions.
std::vector<store::BenchRecord> matrixRecords(
    const std::map<std::string, bench::BenchmarkRuns>& runs, const RunProvenance& p);
// An --ab run: one row per case, "ab:" + its name: B's median frame time with its interval by
// the deciding clock, and the ratio B/A with its interval in the statistics.
std::vector<store::BenchRecord> abRecords(const bench::AbResult& r, const RunProvenance& p);

}  // namespace pbrcheck::cli
