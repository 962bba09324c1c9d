// The stray renderers of bench --ab (bench/stray_renderers.h): a side's renderer that runs more
// than 4% behind its fastest twin is found on its own side only, made again while the case has
// replacements left, then retired while its side has another; and dropping its pairs is what
// keeps a mixture of two ratios out of the verdict.
#include "bench/stray_renderers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "bench/paired_ratio.h"

namespace pbrcheck::bench {
namespace {

// Pairs drawing 3 renderers a side in turn: A at 10 ms, B at 10 ms times `slow_b[ib]`, A's
// renderer ia slowed by `slow_a[ia]`; every frame time with a 1% log-normal noise (fixed seed).
std::vector<Pair> pairsOf(int n, std::array<double, 3> slow_a, std::array<double, 3> slow_b) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Pair> pairs;
  for (int k = 0; k < n; ++k) {
    Pair p{static_cast<size_t>(k % 3), static_cast<size_t>((k / 3) % 3), {}, {}};
    for (int c = 0; c < 3; ++c) {
      p.a.ms[c] = 10.0 * slow_a[p.ia] * std::exp(noise(rng));
      p.b.ms[c] = 10.0 * slow_b[p.ib] * std::exp(noise(rng));
    }
    pairs.push_back(p);
  }
  return pairs;
}

std::vector<double> side(const std::vector<Pair>& pairs, bool b) {
  std::vector<double> x;
  for (const Pair& p : pairs) x.push_back((b ? p.b : p.a)[Clock::kCpu]);
  return x;
}

TEST(StrayRenderers, ASlowRendererIsFoundOnItsOwnSideOnly) {
  const auto slow_b = pairsOf(90, {1, 1, 1}, {1, 1, 1.5});
  EXPECT_EQ(strayInstance(slow_b, 3, Clock::kCpu, true), 2);
  EXPECT_EQ(strayInstance(slow_b, 3, Clock::kCpu, false), -1);
  const auto slow_a = pairsOf(90, {1, 1.3, 1}, {1, 1, 1});
  EXPECT_EQ(strayInstance(slow_a, 3, Clock::kCpu, false), 1);
  EXPECT_EQ(strayInstance(slow_a, 3, Clock::kCpu, true), -1);
}

TEST(StrayRenderers, TwinsWithinFourPercentAreNoStray) {
  EXPECT_EQ(strayInstance(pairsOf(90, {1, 1, 1}, {1, 1, 1.025}), 3, Clock::kCpu, true), -1);
  EXPECT_EQ(strayInstance(pairsOf(90, {1, 1, 1}, {1, 1, 1.06}), 3, Clock::kCpu, true), 2);
}

TEST(StrayRenderers, FewerThanFivePairsARendererAreNotJudged) {
  // 9 pairs: each of B's renderers has 3.
  const auto pairs = pairsOf(9, {1, 1, 1}, {1, 1, 2});
  EXPECT_EQ(strayInstance(pairs, 3, Clock::kCpu, true), -1);
}

TEST(StrayRenderers, MadeAgainWhileReplacementsLastThenRetiredWhileTheSideHasAnother) {
  const auto pairs = pairsOf(90, {1, 1, 1}, {1, 1, 1.5});
  const StrayDecision first = strayDecision(pairs, 3, 3, 0, Clock::kCpu, true);
  EXPECT_EQ(first.action, StrayAction::kReplace);
  EXPECT_EQ(first.instance, 2);
  EXPECT_EQ(strayDecision(pairs, 3, 3, 5, Clock::kCpu, true).action, StrayAction::kReplace);
  const StrayDecision spent = strayDecision(pairs, 3, 3, 6, Clock::kCpu, true);
  EXPECT_EQ(spent.action, StrayAction::kRetire);
  EXPECT_EQ(spent.instance, 2);
  EXPECT_EQ(strayDecision(pairs, 3, 2, 6, Clock::kCpu, true).action, StrayAction::kRetire);
  EXPECT_EQ(strayDecision(pairs, 3, 1, 6, Clock::kCpu, true).action, StrayAction::kNone)
      << "the last renderer of a side is kept";
  EXPECT_EQ(strayDecision(pairsOf(90, {1, 1, 1}, {1, 1, 1}), 3, 3, 6, Clock::kCpu, true).action,
            StrayAction::kNone);
}

// An A/A run with one of B's renderers 50% slow: the Hodges-Lehmann estimate of the mixture is
// about 1.2 (the median of the Walsh averages of 0 and log 1.5, a third of them), the ratio of
// neither renderer, and what made an A/A run a REGRESSION once; without the stray's pairs, 1.
TEST(StrayRenderers, DroppingTheStraysPairsKeepsTheMixtureOutOfTheVerdict) {
  auto pairs = pairsOf(300, {1, 1, 1}, {1, 1, 1.5});
  const RatioInterval mixed = pairedRatio(side(pairs, false), side(pairs, true));
  EXPECT_GT(mixed.estimate, 1.15);
  EXPECT_LT(mixed.estimate, 1.3);
  const auto strays = std::count_if(pairs.begin(), pairs.end(), [](auto& p) { return p.ib == 2; });
  dropPairsOf(pairs, 2, true);
  EXPECT_EQ(pairs.size(), 300u - static_cast<size_t>(strays));
  for (const Pair& p : pairs) EXPECT_NE(p.ib, 2u);
  const RatioInterval kept = pairedRatio(side(pairs, false), side(pairs, true));
  EXPECT_EQ(changeOf(kept, 0.1), Change::kNone);
  EXPECT_NEAR(kept.estimate, 1.0, 0.01);
}

}  // namespace
}  // namespace pbrcheck::bench
