// validate --shard K/N, bench --shard K/N and pbrcheck merge (docs/FLEET.md, "Shards"): 8 shards
// of a validate run merged equal the run in one piece (the same counts, maxima, worst cases,
// histogram percentiles, bias statistics, mutants and verdicts; only the timings and the command
// line differ), in files and in a store; shards that are not one run's are refused; bench shards
// merged hold the unsharded run's benchmarks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "io/json_reader.h"
#include "reports/result_json.h"
#include "reports/store_sets.h"
#include "store/results_store.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;
using ::testing::HasSubstr;

// The BRDF sweep cut in 8 (10 chunks of 4096: the shards get 1 or 2), the BRDF and frame mutants
// dealt round them, the frame's own check in one.
// With PBRCHECK_SHARD_TEST_FULL=1 (the long-labelled shard_cli_full), every stage: the IBL
// stage's checks and mutants too, over the default sweep.
const bool kFull = std::getenv("PBRCHECK_SHARD_TEST_FULL") != nullptr;
const std::string kOptions = kFull ? " --mutants --quiet" : " --no-ibl --mutants --quiet";
const std::string kValidate =
    std::string("validate --count ") + (kFull ? "100000" : "40000") + kOptions;
constexpr int kShards = 8;

fs::path dir() {
  return fs::temp_directory_path() /
         (std::string("pbrcheck_shard_cli_") + std::to_string(::getpid()));
}
std::string path(const std::string& name) { return (dir() / name).string(); }
std::string storeUrl() { return "sqlite:" + path("store.db"); }
std::string shardFolder(int k) { return path(std::string("shard") + std::to_string(k)); }

// A document as it compares: without the timings and the provenance (the command line and date).
nlohmann::json comparable(check::ResultDocument d) {
  for (auto& s : d.stages) s.timing = {};
  d.provenance = {};
  d.merged_shards = 0;
  return reports::toJson(d);
}

class ShardCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(dir());
    fs::create_directories(dir());
    whole_ = runPbrcheck(kValidate + " --out " + path("whole"));
    for (int k = 1; k <= kShards; ++k)
      shards_.push_back(runPbrcheck(kValidate + " --shard " + std::to_string(k) + "/" +
                                    std::to_string(kShards) + " --out " + shardFolder(k) +
                                    " --store " + storeUrl() + " --run-id nightly.7"));
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
  static std::string allShards() {
    std::string s;
    for (int k = kShards; k >= 1; --k) s += std::string(" ") + shardFolder(k);  // any order
    return s;
  }
  static test::CommandResult whole_;
  static std::vector<test::CommandResult> shards_;
};
test::CommandResult ShardCli::whole_;
std::vector<test::CommandResult> ShardCli::shards_;

TEST_F(ShardCli, EightShardsMergedEqualTheRunInOnePiece) {
  ASSERT_NE(whole_.exit_code, 2) << whole_.err;
  for (const auto& s : shards_) ASSERT_NE(s.exit_code, 2) << s.err;
  const auto merge = runPbrcheck(std::string("merge") + allShards() + " -o " + path("merged"));
  EXPECT_EQ(merge.exit_code, whole_.exit_code) << merge.out << merge.err;
  const check::ResultDocument whole = test::readResult(path("whole") + "/validate.json");
  const check::ResultDocument merged = test::readResult(path("merged") + "/validate.json");
  EXPECT_EQ(merged.merged_shards, kShards);
  // Stated field by field first, so that a difference names what differs.
  ASSERT_EQ(merged.stages.size(), whole.stages.size());
  for (size_t i = 0; i < whole.stages.size(); ++i) {
    const check::StageResult &a = whole.stages[i], &b = merged.stages[i];
    ASSERT_EQ(a.rows.size(), b.rows.size()) << a.id;
    for (size_t r = 0; r < a.rows.size(); ++r) {
      const check::TermStats &x = a.rows[r].stats, &y = b.rows[r].stats;
      EXPECT_EQ(x.values, y.values) << x.term;
      EXPECT_EQ(x.failures, y.failures) << x.term;
      EXPECT_EQ(x.max_bound_ratio, y.max_bound_ratio) << x.term;
      EXPECT_EQ(x.max_ulp, y.max_ulp) << x.term;
      EXPECT_EQ(x.worst.sample, y.worst.sample) << x.term;
      EXPECT_EQ(x.p99_relative, y.p99_relative) << x.term;
      EXPECT_EQ(x.bias.mean, y.bias.mean) << x.term;
      EXPECT_EQ(a.rows[r].where, b.rows[r].where) << x.term;
      EXPECT_EQ(a.rows[r].pass(), b.rows[r].pass()) << x.term;
    }
    EXPECT_EQ(a.mutantsCaught(), b.mutantsCaught()) << a.id;
    ASSERT_EQ(a.mutants.size(), b.mutants.size()) << a.id;
    for (size_t m = 0; m < a.mutants.size(); ++m)
      EXPECT_EQ(a.mutants[m].caught_by, b.mutants[m].caught_by) << a.mutants[m].mutant.id;
    EXPECT_FALSE(a.mutants.empty()) << a.id;
  }
  EXPECT_GT(whole.stage("brdf")->rows.front().stats.values, 0);
  // Then whole: every field of the document, the images' hashes included.
  EXPECT_EQ(comparable(merged), comparable(whole));
  for (const auto& stage : merged.stages)
    for (const auto& image : stage.images)
      EXPECT_TRUE(fs::is_regular_file(path("merged") + "/" + image.file)) << image.file;
}

TEST_F(ShardCli, EachShardRanAPartAndSaysWhich) {
  std::set<int64_t> brdf_mutants;
  int64_t configurations = 0, samples = 0;
  for (int k = 1; k <= kShards; ++k) {
    const auto d = test::readResult(shardFolder(k) + "/validate.json");
    ASSERT_TRUE(d.shard);
    EXPECT_EQ(d.shard->text(), std::to_string(k) + "/8");
    const check::StageResult* brdf = d.stage("brdf");
    ASSERT_TRUE(brdf && brdf->shard && brdf->shard->configurations);
    configurations += brdf->shard->configurations->size();
    samples += brdf->rows.front().stats.samples;
    for (int64_t m : brdf->shard->mutants) EXPECT_TRUE(brdf_mutants.insert(m).second) << m;
  }
  EXPECT_EQ(configurations, kFull ? 100000 : 40000);
  const auto whole = test::readResult(path("whole") + "/validate.json");
  EXPECT_EQ(samples, whole.stage("brdf")->rows.front().stats.samples);
  EXPECT_EQ(brdf_mutants.size(), whole.stage("brdf")->mutants.size());
}

TEST_F(ShardCli, TheStoreHoldsOneRunPerShardAndItsReportMergesThem) {
  const auto store = store::ResultsStore::open(storeUrl(), store::ResultsStore::Open::existing);
  std::vector<std::string> ids;
  for (const auto& r : store.runs()) ids.push_back(r.run_id + " " + r.shard);
  ASSERT_EQ(ids.size(), static_cast<size_t>(kShards));
  EXPECT_THAT(ids, ::testing::Contains("nightly.7:3of8 3/8"));
  const auto sets = reports::loadStoreSets(storeUrl(), "");
  ASSERT_EQ(sets.size(), 1u);
  ASSERT_TRUE(sets[0].validate);
  EXPECT_EQ(comparable(sets[0].validate->doc),
            comparable(test::readResult(path("whole") + "/validate.json")));
  // Without a shard, the report leaves the run out, saying so.
  const auto r = runPbrcheck(std::string("validate --count 4096 --no-frame") + kOptions +
                             " --shard 1/2 --store " + storeUrl() + " --run-id partial");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report =
      runPbrcheck(std::string("report --store ") + storeUrl() + " -o " + path("report"));
  EXPECT_EQ(report.exit_code, whole_.exit_code) << report.err;
  EXPECT_THAT(report.err, HasSubstr("run partial has 1 of its 2 shards; the report leaves it out"));
}

TEST_F(ShardCli, AMappingsApproximationsMergeAsMeasurementsOfTheWholeSweep) {
  const std::string mapped = std::string("validate --count 20000 --no-ibl --quiet --brdf-map ") +
                             PBRCHECK_SOURCE_DIR +
                             "/tests/data/brdf/gallery/threejs_physical_approx.json";
  const auto whole = runPbrcheck(mapped + " --json " + path("mapped.json"));
  ASSERT_NE(whole.exit_code, 2) << whole.err;
  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const std::string out = path(std::string("mapped") + std::to_string(k) + ".json");
    const auto r = runPbrcheck(mapped + " --shard " + std::to_string(k) + "/3 --json " + out);
    ASSERT_NE(r.exit_code, 2) << r.err;
    shards += " " + out;
  }
  const auto merge = runPbrcheck(std::string("merge") + shards + " -o " + path("mapped_merged"));
  EXPECT_EQ(merge.exit_code, whole.exit_code) << merge.err;
  const auto a = test::readResult(path("mapped.json"));
  const auto b = test::readResult(path("mapped_merged/validate.json"));
  ASSERT_FALSE(a.stage("brdf")->measurements.empty());
  EXPECT_EQ(comparable(b), comparable(a));
}

TEST_F(ShardCli, ShardsThatAreNotOneRunsAreRefusedNamingTheInput) {
  std::string seven;
  for (int k = 1; k < kShards; ++k) seven += std::string(" ") + shardFolder(k);
  auto r = runPbrcheck(std::string("merge") + seven + " -o " + path("m1"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("shard 8/8 is missing (7 of 8 given)"));
  r = runPbrcheck(std::string("merge") + allShards() + " " + shardFolder(3) + " -o " + path("m2"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("are both shard 3/8"));
  r = runPbrcheck(std::string("merge") + allShards() + " " + path("whole") + " -o " + path("m3"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("validate.json: not a shard's result"));
  ASSERT_EQ(runPbrcheck(std::string("validate --no-frame --count 4096") + kOptions +
                        " --shard 1/2 --out " + path("other"))
                .exit_code,
            0);
  r = runPbrcheck(std::string("merge ") + shardFolder(1) + " " + path("other") + " -o " +
                  path("m4"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is a shard of 2, but"));
  EXPECT_FALSE(fs::exists(path("m1")) || fs::exists(path("m2")) || fs::exists(path("m3")) ||
               fs::exists(path("m4")));
  r = runPbrcheck(kValidate + " --shard 1/2 --store " + storeUrl());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--shard 1/2 with --store needs --run-id"));
  r = runPbrcheck(kValidate + " --shard 3/2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--shard 3/2: K must be between 1 and N"));
}

TEST_F(ShardCli, BenchShardsMergedHoldTheUnshardedRunsBenchmarks) {
  const std::string bench =
      "bench --filter 'Frame/(none|all|albedo)/r0.50/640x360' --repetitions 2 --min-time 0 "
      "--bake-size 16 --no-lab";
  ASSERT_EQ(runPbrcheck(bench + " --out " + path("bench.json")).exit_code, 0);
  std::string files;
  for (int k = 1; k <= 3; ++k) {
    const std::string f = path(std::string("bench") + std::to_string(k) + ".json");
    const auto r = runPbrcheck(bench + " --shard " + std::to_string(k) + "/3 --out " + f);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    files += std::string(" ") + f;
  }
  const auto r = runPbrcheck(std::string("merge") + files + " -o " + path("bench_merged"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto names = [](const fs::path& file) {
    std::multiset<std::string> out;
    const nlohmann::json run = parseJsonFile(file);
    for (const auto& b : run["benchmarks"])
      out.insert(b["name"].get<std::string>() + " x" + std::to_string(b.value("repetitions", 0)));
    return out;
  };
  const auto whole = names(path("bench.json")), merged = names(path("bench_merged/bench.json"));
  EXPECT_EQ(merged, whole);
  EXPECT_EQ(whole.count("Frame/all/r0.50/640x360/manual_time x2"), 2u);  // its 2 repetitions
  const auto too_many = runPbrcheck(bench + " --shard 4/4");
  EXPECT_EQ(too_many.exit_code, 2);
  EXPECT_THAT(too_many.err, HasSubstr("leave this shard none (use at most 3 shards)"));
}

}  // namespace
}  // namespace pbrcheck
