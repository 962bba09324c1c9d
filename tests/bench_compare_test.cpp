// Benchmark regression tracking (bench/compare.h): the Mann-Whitney U p-values against scipy and
// against values counted or derived by hand, the decision rule on shifted and unshifted noise,
// Google Benchmark's own JSON, malformed files, and the table.
#include "bench/compare.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/error.h"
#include "io/json_reader.h"

namespace pbrcheck::bench {
namespace {

using Sample = std::vector<double>;

// --- Noise, the same on every standard library -------------------------------------------------

// Uniform in (0, 1] from the top 53 bits (std::uniform_real_distribution and
// std::normal_distribution differ between standard libraries; std::mt19937_64 does not).
double uniform01(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 1) * 0x1p-53; }

// Box and Muller 1958.
double normal(std::mt19937_64& rng, double mean, double sd) {
  const double r = std::sqrt(-2.0 * std::log(uniform01(rng)));
  return mean + sd * r * std::cos(2.0 * std::numbers::pi * uniform01(rng));
}

Sample normalSample(std::mt19937_64& rng, int n, double mean, double sd) {
  Sample x(static_cast<size_t>(n));
  for (double& v : x) v = normal(rng, mean, sd);
  return x;
}

Sample scaled(Sample x, double factor) {
  for (double& v : x) v *= factor;
  return x;
}

std::map<std::string, BenchmarkRuns> runsOf(const std::string& name, const Sample& real_ns) {
  return {{name, BenchmarkRuns{name, real_ns, real_ns}}};
}

BenchmarkDelta compareOne(const Sample& baseline, const Sample& current) {
  const auto deltas = compareRuns(runsOf("BM", baseline), runsOf("BM", current));
  EXPECT_EQ(deltas.size(), 1u);
  return deltas.at(0);
}

// --- Mann-Whitney U: exact distribution ---------------------------------------------------------
// scipy values below are scipy.stats.mannwhitneyu(a, b, alternative="two-sided").pvalue of
// scipy 1.10.1 (method "auto" chooses "exact" for these: no ties, both samples of 8 or fewer).

// Complete separation of 5 and 5: only 1 of the C(10, 5) = 252 orderings is as extreme on each
// side, so p = 2/252.
TEST(MannWhitney, SeparatedSamplesOfFiveGiveTwoOutOf252) {
  const double p = mannWhitneyPValue({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_DOUBLE_EQ(p, 2.0 / 252.0);
  EXPECT_NEAR(p, 0.007936507936507936, 1e-15);  // scipy
}

// The largest exact case: 8 and 8 separated, p = 2 / C(16, 8) = 2/12870.
TEST(MannWhitney, SeparatedSamplesOfEightGiveTwoOutOf12870) {
  EXPECT_DOUBLE_EQ(mannWhitneyPValue({1, 2, 3, 4, 5, 6, 7, 8}, {9, 10, 11, 12, 13, 14, 15, 16}),
                   2.0 / 12870.0);
}

// Counted by hand: a = {1, 2, 3, 5} against b = {4, 6, 7, 8} has U1 = 1 (only 5 > 4). Of the
// C(8, 4) = 70 orderings, U1 = 0 for one and U1 = 1 for one (swap the largest a with the smallest
// b), so P(U1 <= 1) = 2/70 and the two-sided p = 4/70 (scipy: 0.05714285714285714).
TEST(MannWhitney, PartialOverlapCountedByHand) {
  EXPECT_DOUBLE_EQ(mannWhitneyPValue({1, 2, 3, 5}, {4, 6, 7, 8}), 4.0 / 70.0);
}

TEST(MannWhitney, ExactMatchesScipyOnSevenAgainstEight) {
  const Sample a = {0.83, 1.27, 0.41, 1.95, 0.12, 1.64, 0.77};
  const Sample b = {1.31, 2.08, 0.96, 1.72, 2.44, 1.18, 1.59, 2.91};
  EXPECT_NEAR(mannWhitneyPValue(a, b), 0.054079254079254076, 1e-15);  // scipy
}

// U at its mean m n / 2: 2 P(U >= m n / 2) exceeds 1 and is clipped, as in scipy.
TEST(MannWhitney, StatisticAtItsMeanGivesOne) {
  EXPECT_EQ(mannWhitneyPValue({1, 4}, {2, 3}), 1.0);
  EXPECT_EQ(mannWhitneyPValue({1}, {2}), 1.0);
}

// --- Mann-Whitney U: normal approximation -------------------------------------------------------

// Identical samples tie everywhere (so the asymptotic branch), U1 = U2 = m n / 2, and the
// continuity correction puts z below 0: p = 1 (scipy: 1.0).
TEST(MannWhitney, IdenticalSamplesGiveOne) {
  EXPECT_EQ(mannWhitneyPValue({1, 2, 3, 4, 5}, {1, 2, 3, 4, 5}), 1.0);
  EXPECT_EQ(mannWhitneyPValue({7, 7, 7}, {7, 7, 7, 7}), 1.0) << "zero variance";
}

// Derived by hand: a = {1, 2, 2, 3}, b = {2, 3, 4, 5}. Pooled mid-ranks: 1 -> 1, the three 2s ->
// 3, the two 3s -> 5.5, 4 -> 7, 5 -> 8. R1 = 1 + 3 + 3 + 5.5 = 12.5, U1 = 12.5 - 10 = 2.5,
// U2 = 16 - 2.5 = 13.5. Ties (t = 3, 2): sum(t^3 - t) = 24 + 6 = 30, so
// sigma^2 = 16/12 (9 - 30/56) = 79/7 and z = (13.5 - 8 - 0.5) / sqrt(79/7) = 5 sqrt(7/79);
// p = 2 (1 - Phi(z)) = erfc(z / sqrt 2) = erfc(5 sqrt(7/158)) (scipy: 0.1366582477381475).
TEST(MannWhitney, TiesUseTheTieCorrectedNormalApproximationDerivedByHand) {
  const double p = mannWhitneyPValue({1, 2, 2, 3}, {2, 3, 4, 5});
  EXPECT_NEAR(p, std::erfc(5.0 * std::sqrt(7.0 / 158.0)), 1e-15);
  EXPECT_NEAR(p, 0.1366582477381475, 1e-14);  // scipy
}

TEST(MannWhitney, LargerSamplesWithTiesMatchScipy) {
  const Sample a = {3.1, 2.7, 4.4, 3.9, 3.1, 5.0, 2.2, 3.9, 4.1, 3.6, 2.9, 4.4};
  const Sample b = {4.0, 4.4, 5.1, 3.9, 4.8, 5.5, 3.1, 4.6, 5.2, 4.9, 4.4, 6.0, 3.7, 5.0, 4.3};
  EXPECT_NEAR(mannWhitneyPValue(a, b), 0.006134973694800603, 1e-14);  // scipy
}

// Both samples larger than 8: scipy's "auto" is asymptotic too (its exact p would be 0.00288).
TEST(MannWhitney, LargerSamplesWithoutTiesMatchScipy) {
  const Sample a = {10.5, 11.2, 9.8, 10.1, 12.0, 10.9, 11.5, 9.9, 10.3, 11.8};
  const Sample b = {11.9, 12.4, 10.7, 12.8, 11.1, 13.0, 12.2, 11.6, 13.4, 12.6};
  EXPECT_NEAR(mannWhitneyPValue(a, b), 0.004586392080253494, 1e-14);  // scipy
}

// compare.h asks for the exact distribution only when BOTH samples have 8 or fewer values; scipy's
// "auto" also takes it when only one does (it gives 2/3003 = 0.000666 here). The value is scipy's
// method="asymptotic": U2 = 50, sigma^2 = 50 * 16 / 12, z = 24.5 / sigma.
TEST(MannWhitney, OnlyOneSmallSampleUsesTheNormalApproximation) {
  const Sample a = {1, 2, 3, 4, 5}, b = {6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  EXPECT_NEAR(mannWhitneyPValue(a, b), 0.002694262019295913, 1e-14);  // scipy, asymptotic
  EXPECT_NEAR(mannWhitneyPValue(a, b),
              std::erfc(24.5 / std::sqrt(50.0 * 16.0 / 12.0) / std::sqrt(2.0)), 1e-15);
}

// Two-sided: swapping the samples swaps U1 and U2 and leaves max(U1, U2), so p is the same bit for
// bit, in the exact branch, the asymptotic one, and with ties.
TEST(MannWhitney, SymmetricInItsSamples) {
  std::mt19937_64 rng(20261213);
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 1 + trial % 12, n = 1 + (trial / 12) % 15;
    Sample a = normalSample(rng, m, 100.0, 2.0), b = normalSample(rng, n, 101.0, 2.0);
    if (trial % 3 == 0) {  // round to make ties
      for (double& v : a) v = std::round(v);
      for (double& v : b) v = std::round(v);
    }
    EXPECT_EQ(mannWhitneyPValue(a, b), mannWhitneyPValue(b, a)) << "m " << m << ", n " << n;
  }
}

// A rank test sees only the order: a monotone map of both samples keeps p.
TEST(MannWhitney, InvariantUnderAMonotoneMap) {
  std::mt19937_64 rng(7);
  const Sample a = normalSample(rng, 6, 100.0, 2.0), b = normalSample(rng, 20, 102.0, 2.0);
  Sample log_a = a, log_b = b;
  for (double& v : log_a) v = std::log(v);
  for (double& v : log_b) v = std::log(v);
  EXPECT_EQ(mannWhitneyPValue(a, b), mannWhitneyPValue(log_a, log_b));
}

TEST(MannWhitney, EmptySampleGivesOneAndNonFiniteValuesThrow) {
  EXPECT_EQ(mannWhitneyPValue({}, {1, 2, 3}), 1.0);
  EXPECT_THROW(mannWhitneyPValue({1, NAN}, {1, 2, 3}), std::invalid_argument);
}

// --- The decision rule on noise -----------------------------------------------------------------

constexpr int kRepetitions = 20;

// 20 repetitions of N(100, 2) against 20 fresh ones of the same times 1.10: p far below alpha
// and +10% is beyond the 5% minimum.
TEST(CompareRuns, TenPercentSlowerIsARegression) {
  std::mt19937_64 rng(1);
  const Sample old_ns = normalSample(rng, kRepetitions, 100.0, 2.0);
  const Sample new_ns = scaled(normalSample(rng, kRepetitions, 100.0, 2.0), 1.10);
  const BenchmarkDelta d = compareOne(old_ns, new_ns);
  EXPECT_LT(d.p_value, 1e-6);
  EXPECT_NEAR(d.relative_change, 0.10, 0.02);
  EXPECT_TRUE(d.regression);
  EXPECT_FALSE(d.improvement);
  EXPECT_FALSE(d.missing);
  EXPECT_EQ(d.baseline_n, kRepetitions);
  EXPECT_EQ(d.current_n, kRepetitions);
}

TEST(CompareRuns, TenPercentFasterIsAnImprovement) {
  std::mt19937_64 rng(2);
  const Sample old_ns = normalSample(rng, kRepetitions, 100.0, 2.0);
  const Sample new_ns = scaled(normalSample(rng, kRepetitions, 100.0, 2.0), 0.90);
  const BenchmarkDelta d = compareOne(old_ns, new_ns);
  EXPECT_TRUE(d.improvement);
  EXPECT_FALSE(d.regression);
}

// +2% (one standard deviation) is detected by the test with 20 repetitions, and still is no
// regression: it is below the minimum change. The p-value is checked so that the property is the
// minimum change's, not a lack of significance.
TEST(CompareRuns, TwoPercentSlowerIsNotARegressionEvenWhenSignificant) {
  std::mt19937_64 rng(3);
  const Sample old_ns = normalSample(rng, kRepetitions, 100.0, 2.0);
  const Sample new_ns = scaled(normalSample(rng, kRepetitions, 100.0, 2.0), 1.02);
  const BenchmarkDelta d = compareOne(old_ns, new_ns);
  ASSERT_LT(d.p_value, CompareOptions{}.alpha) << "this seed must give a significant shift";
  EXPECT_GT(d.relative_change, 0.0);
  EXPECT_LT(d.relative_change, CompareOptions{}.min_relative_change);
  EXPECT_FALSE(d.regression);
  EXPECT_FALSE(d.improvement);
  // And with a smaller minimum change it is one: the rule, not the data, keeps it out.
  const auto strict = compareRuns(runsOf("BM", old_ns), runsOf("BM", new_ns),
                                  {.alpha = 0.05, .min_relative_change = 0.01});
  EXPECT_TRUE(strict.at(0).regression);
}

// Two samples of the same distribution (fixed seed) are neither.
TEST(CompareRuns, PureNoiseIsNotARegression) {
  std::mt19937_64 rng(4);
  const Sample old_ns = normalSample(rng, kRepetitions, 100.0, 2.0);
  const Sample new_ns = normalSample(rng, kRepetitions, 100.0, 2.0);
  const BenchmarkDelta d = compareOne(old_ns, new_ns);
  EXPECT_GT(d.p_value, CompareOptions{}.alpha);
  EXPECT_FALSE(d.regression);
  EXPECT_FALSE(d.improvement);
}

// Over 2000 pairs of pure noise the test rejects at about its level alpha (the continuity
// correction makes it slightly conservative), and the minimum change turns every rejection away:
// the median of 20 draws of N(100, 2) moves by about 0.8% between runs, far below 5%.
TEST(CompareRuns, PureNoiseRejectsAtAboutAlphaAndNeverRegresses) {
  std::mt19937_64 rng(5);
  int rejected = 0, flagged = 0;
  constexpr int kPairs = 2000;
  for (int i = 0; i < kPairs; ++i) {
    const BenchmarkDelta d = compareOne(normalSample(rng, kRepetitions, 100.0, 2.0),
                                        normalSample(rng, kRepetitions, 100.0, 2.0));
    rejected += d.p_value < 0.05;
    flagged += d.regression || d.improvement;
  }
  const double rate = static_cast<double>(rejected) / kPairs;
  EXPECT_GT(rate, 0.03);
  EXPECT_LT(rate, 0.07);
  EXPECT_EQ(flagged, 0);
}

// The change is that of the medians: one wild repetition does not move it.
TEST(CompareRuns, ChangeIsOfTheMedians) {
  const BenchmarkDelta d = compareOne({10, 10, 11, 12, 1000}, {11, 12, 12, 13, 12});
  EXPECT_EQ(d.baseline_median_ns, 11.0);
  EXPECT_EQ(d.current_median_ns, 12.0);
  EXPECT_DOUBLE_EQ(d.relative_change, 1.0 / 11.0);
  const BenchmarkDelta even = compareOne({1, 2, 3, 4}, {2, 3, 4, 5});
  EXPECT_EQ(even.baseline_median_ns, 2.5);
  EXPECT_DOUBLE_EQ(even.relative_change, 0.4);
}

// Three repetitions against three cannot be significant at 0.05 (the extreme ordering has
// p = 2 / C(6, 3) = 0.1), however far apart: they are marked too few, never a regression; four
// against four can (2 / 70 = 0.029).
TEST(CompareRuns, TooFewRepetitionsCannotRegress) {
  EXPECT_DOUBLE_EQ(smallestPValue(3, 3), 0.1);
  EXPECT_DOUBLE_EQ(smallestPValue(4, 4), 2.0 / 70.0);
  EXPECT_DOUBLE_EQ(smallestPValue(5, 5), 2.0 / 252.0);
  EXPECT_DOUBLE_EQ(smallestPValue(1, 1), 1.0);
  const BenchmarkDelta three = compareOne({1, 2, 3}, {100, 200, 300});
  EXPECT_DOUBLE_EQ(three.p_value, smallestPValue(3, 3));
  EXPECT_TRUE(three.too_few);
  EXPECT_FALSE(three.regression);
  const BenchmarkDelta four = compareOne({1, 2, 3, 4}, {100, 200, 300, 400});
  EXPECT_FALSE(four.too_few);
  EXPECT_TRUE(four.regression);
  std::ostringstream table;
  printDeltas(table, {three}, false);
  EXPECT_NE(table.str().find("too few repetitions"), std::string::npos) << table.str();
}

// A benchmark on one side only is listed as missing, with the median of the side that has it, and
// is never a regression or an improvement, however different the others are.
TEST(CompareRuns, BenchmarksOnOneSideOnlyAreMissing) {
  std::map<std::string, BenchmarkRuns> old_runs = runsOf("BM_Gone", {5, 5, 5});
  std::map<std::string, BenchmarkRuns> new_runs = runsOf("BM_New", {900, 901, 902});
  old_runs["BM_Both"] = {"BM_Both", {1, 2, 3, 4, 5}, {1, 2, 3, 4, 5}};
  new_runs["BM_Both"] = {"BM_Both", {6, 7, 8, 9, 10}, {6, 7, 8, 9, 10}};
  const auto deltas = compareRuns(old_runs, new_runs);
  ASSERT_EQ(deltas.size(), 3u);
  EXPECT_EQ(deltas[0].name, "BM_Both");
  EXPECT_FALSE(deltas[0].missing);
  EXPECT_TRUE(deltas[0].regression);
  EXPECT_EQ(deltas[1].name, "BM_Gone");
  EXPECT_TRUE(deltas[1].missing);
  EXPECT_EQ(deltas[1].baseline_n, 3);
  EXPECT_EQ(deltas[1].current_n, 0);
  EXPECT_EQ(deltas[1].baseline_median_ns, 5.0);
  EXPECT_EQ(deltas[2].name, "BM_New");
  EXPECT_TRUE(deltas[2].missing);
  EXPECT_EQ(deltas[2].baseline_n, 0);
  EXPECT_EQ(deltas[2].current_n, 3);
  EXPECT_EQ(deltas[2].current_median_ns, 901.0);
  for (size_t i = 1; i < 3; ++i) {
    EXPECT_FALSE(deltas[i].regression);
    EXPECT_FALSE(deltas[i].improvement);
    EXPECT_EQ(deltas[i].p_value, 1.0);
    EXPECT_EQ(deltas[i].relative_change, 0.0);
  }
}

// --- Google Benchmark JSON ----------------------------------------------------------------------

double nanosecondsPer(const std::string& unit) {
  return unit == "ns" ? 1.0 : unit == "us" ? 1e3 : unit == "ms" ? 1e6 : 1e9;
}

// Checks what readBenchmarkJson made of a Google Benchmark file against the file itself: every
// "iteration" entry is a repetition of its run_name in order, times in nanoseconds, no aggregate
// is a benchmark or a repetition, and each median is the file's own _median aggregate.
void expectFaithfulTo(const std::filesystem::path& file, int repetitions) {
  const auto runs = readBenchmarkJson(file);
  const nlohmann::json json = parseJsonFile(file);
  std::map<std::string, size_t> seen;
  int aggregates = 0;
  for (const auto& b : json["benchmarks"]) {
    const std::string run_name = b["run_name"];
    const double scale = nanosecondsPer(b["time_unit"]);
    ASSERT_TRUE(runs.count(run_name)) << run_name;
    const BenchmarkRuns& r = runs.at(run_name);
    if (b["run_type"] == "aggregate") {
      ++aggregates;
      EXPECT_FALSE(runs.count(b["name"].get<std::string>()))
          << "an aggregate is not a benchmark: " << b["name"];
      if (b["aggregate_name"] == "median") {
        const auto d = compareRuns(runs, runs);
        for (const auto& delta : d) {
          if (delta.name != run_name) continue;
          EXPECT_NEAR(delta.baseline_median_ns, b["real_time"].get<double>() * scale,
                      1e-9 * delta.baseline_median_ns)
              << run_name;
        }
      }
      continue;
    }
    const size_t i = seen[run_name]++;
    ASSERT_LT(i, r.real_ns.size());
    EXPECT_DOUBLE_EQ(r.real_ns[i], b["real_time"].get<double>() * scale);
    EXPECT_DOUBLE_EQ(r.cpu_ns[i], b["cpu_time"].get<double>() * scale);
  }
  EXPECT_GT(aggregates, 0) << "the file should have aggregates to skip";
  EXPECT_EQ(runs.size(), seen.size());
  for (const auto& [name, r] : runs) {
    EXPECT_EQ(r.name, name);
    EXPECT_EQ(r.real_ns.size(), static_cast<size_t>(repetitions)) << name;
    EXPECT_EQ(r.cpu_ns.size(), static_cast<size_t>(repetitions)) << name;
  }
}

// tests/data/bench/tiny_benchmark_1.7.1.json is the output of tests/support/tiny_benchmark.cpp,
// run by Google Benchmark 1.7.1 with --benchmark_repetitions=5 --benchmark_out_format=json: five
// benchmarks (in ns, us and ms, one on two threads), 25 repetitions and 20 aggregates.
TEST(BenchmarkJson, ReadsRealGoogleBenchmarkOutput) {
  const std::filesystem::path file =
      std::filesystem::path(PBRCHECK_SOURCE_DIR) / "tests/data/bench/tiny_benchmark_1.7.1.json";
  expectFaithfulTo(file, 5);
  const auto runs = readBenchmarkJson(file);
  EXPECT_EQ(runs.size(), 5u);
  ASSERT_TRUE(runs.count("BM_SumMilliseconds/1048576/min_time:0.005"));
  // 0.3 ms a repetition in the file's unit: 3e5 ns here.
  const double ms = runs.at("BM_SumMilliseconds/1048576/min_time:0.005").real_ns[0];
  EXPECT_GT(ms, 1e4);
  EXPECT_LT(ms, 1e7);
  EXPECT_TRUE(runs.count("BM_Threads/min_time:0.005/threads:2"));
}

// The same on what the installed Google Benchmark writes now, when the build gives the program.
TEST(BenchmarkJson, ReadsAFreshRunOfTheInstalledGoogleBenchmark) {
#ifndef PBRCHECK_TINY_BENCHMARK
  GTEST_SKIP() << "built without PBRCHECK_TINY_BENCHMARK (the tiny_benchmark program)";
#else
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pbrcheck_bench_compare_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / "x.json";
  const std::string cmd = std::string(PBRCHECK_TINY_BENCHMARK) +
                          " --benchmark_repetitions=5 --benchmark_out=" + out.string() +
                          " --benchmark_out_format=json >" + (dir / "stdout").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  expectFaithfulTo(out, 5);
  std::filesystem::remove_all(dir);
#endif
}

// Files of versions without run_name or run_type: every entry is a repetition of its name.
TEST(BenchmarkJson, WithoutRunNameTheNameGroups) {
  const auto runs = parseBenchmarkJson(R"({"benchmarks": [
      {"name": "BM_A", "real_time": 1, "cpu_time": 2, "time_unit": "us"},
      {"name": "BM_A", "real_time": 3, "cpu_time": 4, "time_unit": "s"}]})",
                                       "old.json");
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs.at("BM_A").real_ns, (Sample{1e3, 3e9}));
  EXPECT_EQ(runs.at("BM_A").cpu_ns, (Sample{2e3, 4e9}));
}

// A repetition stopped by SkipWithError measured nothing; aggregates need no times at all (BigO
// and RMS entries have none).
TEST(BenchmarkJson, SkipsFailedRepetitionsAndAggregates) {
  const auto runs = parseBenchmarkJson(R"({"context": {}, "benchmarks": [
      {"name": "BM_A", "run_name": "BM_A", "run_type": "iteration", "real_time": 5,
       "cpu_time": 5, "time_unit": "ns"},
      {"name": "BM_A", "run_name": "BM_A", "run_type": "iteration", "error_occurred": true,
       "error_message": "boom", "real_time": 0, "cpu_time": 0, "time_unit": "ns"},
      {"name": "BM_A_BigO", "run_name": "BM_A", "run_type": "aggregate",
       "aggregate_name": "BigO", "cpu_coefficient": 1, "real_coefficient": 1, "big_o": "N"}]})",
                                       "x.json");
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs.at("BM_A").real_ns, Sample{5});
}

std::string errorOf(const std::string& text) {
  try {
    parseBenchmarkJson(text, "x.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kEntry =
    R"("name": "BM_A", "run_name": "BM_A", "run_type": "iteration", "cpu_time": 1)";

// Each error names the file, the JSON path and the problem.
TEST(BenchmarkJson, MalformedFilesNameTheFileAndTheJsonPath) {
  EXPECT_EQ(errorOf("[1, 2]"), "x.json: /: expected an object, got an array");
  EXPECT_EQ(errorOf(R"({"context": {}})"), "x.json: /: missing key \"benchmarks\"");
  EXPECT_EQ(errorOf(R"({"benchmarks": {}})"),
            "x.json: /benchmarks: expected an array, got an object");
  EXPECT_EQ(errorOf(R"({"benchmarks": [7]})"),
            "x.json: /benchmarks/0: expected an object, got a number");
  EXPECT_EQ(errorOf(std::string(R"({"benchmarks": [{)") + kEntry + R"(, "time_unit": "ns"}]})"),
            "x.json: /benchmarks/0: missing key \"real_time\"");
  EXPECT_EQ(errorOf(std::string(R"({"benchmarks": [{)") + kEntry +
                    R"(, "real_time": 1, "time_unit": "ns"}, {)" + kEntry +
                    R"(, "real_time": 1, "time_unit": "fortnights"}]})"),
            "x.json: /benchmarks/1/time_unit: unknown time unit \"fortnights\" (expected ns, us, "
            "ms or s)");
  EXPECT_EQ(errorOf(std::string(R"({"benchmarks": [{)") + kEntry +
                    R"(, "real_time": "fast", "time_unit": "ns"}]})"),
            "x.json: /benchmarks/0/real_time: expected a number, got a string");
  EXPECT_NE(errorOf(std::string(R"({"benchmarks": [{)") + kEntry +
                    R"(, "real_time": -1, "time_unit": "ns"}]})")
                .find("x.json: /benchmarks/0/real_time: value -1 is out of range"),
            std::string::npos);
  EXPECT_EQ(errorOf(R"({"benchmarks": [{"name": "BM_A", "run_type": "repetition"}]})"),
            "x.json: /benchmarks/0/run_type: expected \"iteration\" or \"aggregate\", got "
            "\"repetition\"");
  EXPECT_EQ(errorOf("{\"benchmarks\": [\n  {\"name\": }]}").rfind("x.json:2:", 0), 0u)
      << "a syntax error gives its line";
}

TEST(BenchmarkJson, UnreadableFileNamesIt) {
  try {
    readBenchmarkJson("/nonexistent/baseline.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/baseline.json: cannot read", 0), 0u)
        << e.what();
  }
}

// --- The table ----------------------------------------------------------------------------------

std::vector<BenchmarkDelta> tableDeltas() {
  std::map<std::string, BenchmarkRuns> old_runs, new_runs;
  auto add = [](auto& runs, const std::string& name, const Sample& x) {
    runs[name] = {name, x, x};
  };
  add(old_runs, "BM_Slower", {1500, 1501, 1502, 1503, 1504});
  add(new_runs, "BM_Slower", {2000, 2001, 2002, 2003, 2004});
  add(old_runs, "BM_Faster", {2e6, 2.001e6, 2.002e6, 2.003e6, 2.004e6});
  add(new_runs, "BM_Faster", {1e6, 1.001e6, 1.002e6, 1.003e6, 1.004e6});
  add(old_runs, "BM_Same", {0.385, 0.386, 0.387});
  add(new_runs, "BM_Same", {0.385, 0.386, 0.387});
  add(old_runs, "BM_Removed", {3e9});
  return compareRuns(old_runs, new_runs);
}

// One line per benchmark with readable units, the change in percent, the p-value and the verdict;
// no escape codes without colour.
TEST(PrintDeltas, TableWithoutColour) {
  std::ostringstream out;
  printDeltas(out, tableDeltas(), false);
  const std::string s = out.str();
  EXPECT_EQ(s.find('\033'), std::string::npos);
  EXPECT_NE(s.find("Benchmark"), std::string::npos);
  EXPECT_NE(s.find("p-value"), std::string::npos);
  std::istringstream lines(s);
  std::string header, rule, faster, removed, same, slower;
  std::getline(lines, header);
  std::getline(lines, rule);
  std::getline(lines, faster);
  std::getline(lines, removed);
  std::getline(lines, same);
  std::getline(lines, slower);
  EXPECT_EQ(rule.find_first_not_of('-'), std::string::npos);
  auto expectFields = [](const std::string& line, std::vector<std::string> fields) {
    std::istringstream words(line);
    std::vector<std::string> got;
    for (std::string w; words >> w;) got.push_back(w);
    EXPECT_EQ(got, fields) << line;
  };
  expectFields(faster,
               {"BM_Faster", "2.00", "ms", "1.00", "ms", "-49.95%", "0.0079", "improvement"});
  expectFields(removed, {"BM_Removed", "3.00", "s", "-", "missing"});
  expectFields(same, {"BM_Same", "0.386", "ns", "0.386", "ns", "+0.00%", "1.0000", "too", "few",
                      "repetitions"});
  expectFields(slower,
               {"BM_Slower", "1.50", "us", "2.00", "us", "+33.29%", "0.0079", "REGRESSION"});
  // Columns line up: every "%" of the change column ends at the same place.
  EXPECT_EQ(faster.find('%'), slower.find('%'));
  EXPECT_EQ(faster.find('%'), same.find('%'));
}

// With colour, compare.py's codes: a regression's line red (\033[91m), an improvement's cyan
// (\033[96m), each closed by \033[0m; other lines plain.
TEST(PrintDeltas, RegressionsRedImprovementsCyan) {
  std::ostringstream out;
  printDeltas(out, tableDeltas(), true);
  std::istringstream lines(out.str());
  std::vector<std::string> all;
  for (std::string line; std::getline(lines, line);) all.push_back(line);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[2].rfind("\033[96mBM_Faster", 0), 0u) << all[2];
  EXPECT_EQ(all[5].rfind("\033[91mBM_Slower", 0), 0u) << all[5];
  EXPECT_EQ(all[2].substr(all[2].size() - 4), "\033[0m");
  EXPECT_EQ(all[5].substr(all[5].size() - 4), "\033[0m");
  for (size_t i : {0, 1, 3, 4}) EXPECT_EQ(all[i].find('\033'), std::string::npos) << all[i];
}

}  // namespace
}  // namespace pbrcheck::bench
