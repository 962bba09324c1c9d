// check/shard.h and the accumulator state a shard carries (check/term_stats.h): the N parts of a
// run tile it exactly, each unit of work falls to one shard, and statistics rebuilt from a
// shard's state merge as the accumulators they came from.
#include "check/shard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "check/term_stats.h"
#include "io/error.h"
#include "reports/result_json.h"

namespace pbrcheck::check {
namespace {

using ::testing::HasSubstr;

TEST(Shard, TheRangesOfNShardsTileTheSweepInWholeChunks) {
  for (int64_t count : {1, 4095, 4096, 4097, 20000, 100000})
    for (int n = 1; n <= 9; ++n) {
      int64_t next = 0;
      for (int k = 0; k < n; ++k) {
        const IndexRange r = shardRange(count, 4096, {k, n});
        EXPECT_EQ(r.begin, next) << count << " " << k << "/" << n;
        EXPECT_EQ(r.begin % 4096, 0);
        EXPECT_LE(r.begin, r.end);
        next = r.end;
      }
      EXPECT_EQ(next, count) << count << " in " << n;
    }
}

TEST(Shard, EveryUnitOfAStageFallsToExactlyOneShard) {
  for (int n = 1; n <= 8; ++n)
    for (int rotation = 0; rotation < 3; ++rotation) {
      int checks = 0;
      std::vector<int> mutants(40, 0);
      for (int k = 0; k < n; ++k) {
        const StagePart part{{k, n}, rotation};
        checks += part.checks();
        for (size_t i = 0; i < mutants.size(); ++i) mutants[i] += part.runsMutant(i);
      }
      EXPECT_EQ(checks, 1);
      for (int m : mutants) EXPECT_EQ(m, 1);
    }
}

TEST(Shard, KOfNIsParsedAndAnythingElseIsRefusedNamingTheOption) {
  EXPECT_EQ(parseShard("3/8", "--shard"), (Shard{2, 8}));
  EXPECT_EQ(parseShard("3/8", "--shard").text(), "3/8");
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/5000", "1/3x", "/3", "-1/3"}) {
    try {
      parseShard(bad, "--shard");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--shard " + std::string(bad))) << bad;
    }
  }
}

// Values of one term with errors of every size, some not finite, and a bias.
void addValues(TermAccumulator& acc, int64_t begin, int64_t end) {
  std::mt19937 rng(static_cast<uint32_t>(begin));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int64_t i = begin; i < end; ++i) {
    acc.setProfileContext(u(rng), u(rng));
    const double ref = 0.5 + u(rng);
    const double shift = std::pow(10.0, -12.0 * u(rng)) * (u(rng) < 0.5 ? -1 : 1);
    const float gpu = i % 997 == 0 ? NAN : static_cast<float>(ref * (1.0 + shift + 1e-7));
    acc.add(i, 0, gpu, ref::GlslFloat::withBound(ref, 1e-6, 1e-7));
  }
}

TEST(Shard, StatisticsRebuiltFromAShardsStateMergeAsItsAccumulatorsDo) {
  const int64_t edges[] = {0, 4096, 9000, 20000};
  TermAccumulator direct("t", {"x"}, true), resumed("t", {"x"}, true);
  for (int p = 0; p < 3; ++p) {
    TermAccumulator part("t", {"x"}, true);
    addValues(part, edges[p], edges[p + 1]);
    direct.merge(part);
    // Through the JSON, as a shard's result carries it.
    const TermAccumulator back = TermAccumulator::resumed(part.finish(), part.state());
    EXPECT_EQ(back.state(), part.state());
    resumed.merge(back);
  }
  const TermStats a = direct.finish(), b = resumed.finish();
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.failures, b.failures);
  EXPECT_EQ(a.gpu_nan, b.gpu_nan);
  EXPECT_EQ(a.max_relative, b.max_relative);
  EXPECT_EQ(a.p99_relative, b.p99_relative);
  EXPECT_EQ(a.max_ulp, b.max_ulp);
  EXPECT_EQ(a.worst.sample, b.worst.sample);
  EXPECT_EQ(a.worst_relative.sample, b.worst_relative.sample);
  EXPECT_EQ(a.by_roughness.values, b.by_roughness.values);
  EXPECT_EQ(a.bias.values, b.bias.values);
  EXPECT_EQ(a.bias.mean, b.bias.mean);
  EXPECT_EQ(a.bias.standard_error, b.bias.standard_error);
  EXPECT_EQ(a.bias.ratio, b.bias.ratio);
  EXPECT_GT(a.gpu_nan, 0);
  EXPECT_GT(a.bias.values, 0);
}

TEST(Shard, TheGroupingOfMergesDoesNotChangeTheBiasStatistic) {
  // ((c0 + c1) + c2) + c3 against (c0 + c1) + (c2 + c3): the chunks of one run against two shards.
  std::vector<TermAccumulator> chunks;
  for (int c = 0; c < 4; ++c) {
    chunks.emplace_back("t", std::vector<std::string>{"x"}, true);
    addValues(chunks.back(), c * 4096, (c + 1) * 4096);
  }
  TermAccumulator serial("t", {"x"}, true), first("t", {"x"}, true), second("t", {"x"}, true);
  for (const auto& c : chunks) serial.merge(c);
  first.merge(chunks[0]);
  first.merge(chunks[1]);
  second.merge(chunks[2]);
  second.merge(chunks[3]);
  first.merge(second);
  EXPECT_EQ(serial.state(), first.state());
  EXPECT_EQ(serial.finish().bias.mean, first.finish().bias.mean);
}

}  // namespace
}  // namespace pbrcheck::check
