// The fleet on a real distributed engine (issue 14; docs/FLEET.md): a single-node Slurm cluster
// (tests/support/slurm_cluster.h) whose two "GPUs" are this machine's two drivers, and a real
// PostgreSQL server (tests/support/postgres_server.h). deploy/slurm/submit.sh submits the job
// array (one task per GPU: validate and bench into the store) and the report after it
// (--dependency=afterok). One task is stopped mid-run and run again by Slurm (scontrol requeue):
// the store then holds each task's runs once, under the array's id, and the report shows both
// drivers side by side. Every daemon is stopped by pid when the test ends; where
// one cannot start, the test says why and is skipped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include "io/child_process.h"
#include "reports/store_sets.h"
#include "store/results_store.h"
#include "support/postgres_server.h"
#include "support/run_command.h"
#include "support/slurm_cluster.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(SlurmFleet, AJobArrayOverTwoDriversFillsOneStoreAndItsReport) {
  std::string why_not;
  const auto postgres = test::PostgresServer::start(why_not);
  if (!postgres) GTEST_SKIP() << "PostgreSQL: " << why_not;
  ASSERT_FALSE(postgres->createDatabase("fleet", why_not).empty()) << why_not;
  const auto slurm = test::SlurmCluster::start(2, why_not);
  if (!slurm) GTEST_SKIP() << "Slurm: " << why_not;

  const fs::path out = slurm->folder() / "fleet";  // removed with the cluster
  const std::string url = postgres->url("fleet");
  const std::pair<const char*, std::string> env[] = {
      {"PBRCHECK", PBRCHECK_BINARY},
      {"PBRCHECK_STORE", url},
      {"PBRCHECK_OUT", out.string()},
      {"PBRCHECK_TASK_ARGS", "--driver llvmpipe;--driver zink"},
      {"PBRCHECK_SHARDS", "2"},
      {"PBRCHECK_VALIDATE_ARGS", "--count 8192 --no-ibl"},
      {"PBRCHECK_BENCH_ARGS",
       "--filter Frame/(none|all)/r0.50/640x360 --repetitions 6 --min-time 0.01 --no-lab "
       "--bake-size 32"}};
  for (const auto& [name, value] : env) ::setenv(name, value.c_str(), 1);  // sbatch exports them
  const ChildOutcome submit = runCapturingOutput(
      {std::string(PBRCHECK_SOURCE_DIR) + "/deploy/slurm/submit.sh", "2"});  // members
  for (const auto& [name, value] : env) ::unsetenv(name);
  ASSERT_EQ(submit.status, 0) << submit.output;
  std::istringstream ids(submit.output);
  std::string array, report;
  ASSERT_TRUE(ids >> array >> report) << submit.output;

  // Two members (the drivers) of two shards each: task T is shard T % 2 + 1 of member T / 2.
  // Task 1 (llvmpipe's shard 2) stopped mid-run (after its validate is stored, during its bench)
  // and run again by Slurm under the same job id: its runs must be replaced, not doubled.
  const auto stored = [&](const std::string& run_id) {
    for (const auto& r : store::ResultsStore::open(url).runs())
      if (r.run_id == run_id) return true;
    return false;
  };
  for (int i = 0; i < 3000 && !stored(array + ".0.validate:2of2"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(stored(array + ".0.validate:2of2")) << test::slurp(out / "task-1.log");
  const ChildOutcome requeue = runCapturingOutput({"scontrol", "requeue", array + "_1"});
  ASSERT_EQ(requeue.status, 0) << requeue.output;

  const std::string state = slurm->waitForJob(report, 900);
  const auto log = [&](const std::string& name) { return test::slurp(out / name); };
  ASSERT_EQ(state, "COMPLETED") << "task 0:\n"
                                << log("task-0.log") << "\ntask 1:\n"
                                << log("task-1.log") << "\nreport:\n"
                                << log("report.log");
  for (const std::string task : {"0", "1", "2", "3"})
    EXPECT_EQ(slurm->waitForJob(array + "_" + task, 10), "COMPLETED") << task;

  const auto store = store::ResultsStore::open(url, store::ResultsStore::Open::existing);
  std::vector<std::string> runs, gpus;
  for (const auto& r : store.runs()) {
    runs.push_back(r.run_id + " " + r.tool);
    if (r.tool == "pbrcheck validate") gpus.push_back(r.gpu);
  }
  // Exactly one complete result per shard.
  std::vector<std::string> expected;
  for (const std::string member : {".0", ".1"})
    for (const std::string shard : {":1of2", ":2of2"}) {
      expected.push_back(array + member + ".validate" + shard + " pbrcheck validate");
      expected.push_back(array + member + ".bench" + shard + " pbrcheck bench");
    }
  EXPECT_THAT(runs, ::testing::UnorderedElementsAreArray(expected));
  EXPECT_THAT(gpus, ::testing::UnorderedElementsAre(HasSubstr("llvmpipe"), HasSubstr("llvmpipe"),
                                                    HasSubstr("zink"), HasSubstr("zink")));
  // The report's columns are the members, each its two shards merged: the whole sweep's checks.
  const auto sets = reports::loadStoreSets(url, "run_id~^" + array + "\\.");
  ASSERT_EQ(sets.size(), 2u);
  for (const auto& set : sets) {
    ASSERT_TRUE(set.validate) << set.label;
    EXPECT_EQ(set.validate->doc.merged_shards, 2) << set.label;
    int64_t samples = 0;
    for (const auto& r : store.runs())
      if (r.tool == "pbrcheck validate" && r.gpu == set.label)
        samples += store.document(r.run_id).stage("brdf")->rows.front().stats.samples;
    EXPECT_EQ(set.validate->doc.stage("brdf")->rows.front().stats.samples, samples) << set.label;
    std::set<std::string> benchmarks;
    for (const auto& b : set.stored_bench) benchmarks.insert(b.benchmark);
    EXPECT_TRUE(benchmarks.count("Frame/none/r0.50/640x360") &&
                benchmarks.count("Frame/all/r0.50/640x360"))
        << set.label;
  }
  const std::string html = test::slurp(out / "report" / "index.html");
  EXPECT_THAT(html, HasSubstr("Fleet: 2 GPUs and drivers"));
  EXPECT_THAT(html, HasSubstr("Frame/none/r0.50/640x360"));
  EXPECT_THAT(log("task-1.log"), HasSubstr("task 1 (shard 2/2)"));
  EXPECT_THAT(log("task-2.log"), HasSubstr("task 2 (shard 1/2) on GPU"));
  EXPECT_THAT(log("task-2.log"), HasSubstr("--driver zink"));
  EXPECT_THAT(log("task-1.log"), HasSubstr("DUE TO JOB REQUEUE"));  // stopped mid-run
  const std::string task1 = log("task-1.log");
  int starts = 0;
  for (size_t at = task1.find("fleet-task: run"); at != std::string::npos;
       at = task1.find("fleet-task: run", at + 1))
    ++starts;
  EXPECT_EQ(starts, 2) << "task 1 ran twice: stopped, then again";
}

}  // namespace
}  // namespace pbrcheck
