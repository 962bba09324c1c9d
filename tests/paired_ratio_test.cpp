// The paired ratio of bench --ab (bench/paired_ratio.h): the signed-rank distribution is the
// exact null distribution; the interval is the inversion of the signed-rank test; it covers the
// true ratio at its confidence; and a drift of the machine common to both sides of a pair cancels.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bench/paired_ratio.h"

namespace pbrcheck::bench {
namespace {

// T+ of x - theta: the sum of the ranks of |x_i - theta| over the positive differences.
double signedRank(const std::vector<double>& x, double theta) {
  std::vector<std::pair<double, bool>> d;
  for (double v : x) d.push_back({std::abs(v - theta), v - theta > 0.0});
  std::sort(d.begin(), d.end());
  double t = 0.0;
  for (size_t i = 0; i < d.size(); ++i)
    if (d[i].second) t += static_cast<double>(i + 1);
  return t;
}

TEST(PairedRatio, TheSignedRankDistributionIsExact) {
  // n = 3: the 8 sign patterns give T+ = 0, 1, 2, 3, 3, 4, 5, 6.
  const auto cdf = signedRankCdf(3);
  const std::vector<double> expected = {1, 2, 3, 5, 6, 7, 8};
  ASSERT_EQ(cdf.size(), expected.size());
  for (size_t t = 0; t < cdf.size(); ++t) EXPECT_DOUBLE_EQ(cdf[t], expected[t] / 8.0) << t;
  // Symmetric about n(n+1)/4, and a distribution: P(T+ <= M) = 1.
  const auto c20 = signedRankCdf(20);
  EXPECT_DOUBLE_EQ(c20.back(), 1.0);
  for (size_t t = 0; t + 1 < c20.size(); ++t)
    EXPECT_NEAR(c20[t], 1.0 - c20[c20.size() - 2 - t], 1e-15) << t;
}

TEST(PairedRatio, ConstantRatiosGiveThatRatioExactly) {
  const std::vector<double> a(12, 10.0), b(12, 11.0);
  const auto r = pairedRatio(a, b);
  EXPECT_NEAR(r.estimate, 1.1, 1e-12);
  EXPECT_NEAR(r.low, 1.1, 1e-12);
  EXPECT_NEAR(r.high, 1.1, 1e-12);
  EXPECT_EQ(changeOf(r, 0.05), Change::kRegression);
  EXPECT_EQ(changeOf(r, 0.2), Change::kNone);
}

TEST(PairedRatio, TheIntervalIsWhereTheSignedRankTestDoesNotReject) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.02, 0.1);
  std::vector<double> x(15);
  for (auto& v : x) v = noise(rng);
  const auto r = logRatioInterval(x, 0.95);
  ASSERT_TRUE(r.bounded());
  EXPECT_GE(r.confidence, 0.95);
  const auto cdf = signedRankCdf(15);
  const double M = 15 * 16 / 2;
  // Accepted: T+ within [k, M - k] where k is the cut; just inside the interval the statistic is
  // inside, just outside it is not.
  long long k = 0;
  while (cdf[static_cast<size_t>(k)] <= 0.025) ++k;
  const double lo = std::log(r.low), hi = std::log(r.high), eps = 1e-9;
  for (double theta : {lo + eps, 0.5 * (lo + hi), hi - eps}) {
    const double t = signedRank(x, theta);
    EXPECT_GE(t, k) << theta;
    EXPECT_LE(t, M - k) << theta;
  }
  EXPECT_GT(signedRank(x, lo - 1e-6), M - k);
  EXPECT_LT(signedRank(x, hi + 1e-6), k);
}

TEST(PairedRatio, TooFewPairsGiveAnUnboundedIntervalAndNoVerdict) {
  const auto r = pairedRatio({1, 1, 1, 1, 1}, {2, 2, 2, 2, 2});
  EXPECT_FALSE(r.bounded()) << "5 pairs: the smallest two-sided level is 1/16 > 0.05";
  EXPECT_EQ(changeOf(r, 0.05), Change::kNone);
  EXPECT_TRUE(pairedRatio(std::vector<double>(6, 1.0), std::vector<double>(6, 2.0)).bounded());
}

// Over 2000 simulated runs of 30 pairs (log-normal noise of 10% around a true ratio 1.07), the 95%
// interval covers 1.07 in 95% of them, within the binomial spread (3 standard errors); the exact
// and the normal interval (above kExactPairs) both.
TEST(PairedRatio, CoversTheTrueRatioAtItsConfidence) {
  for (const int n : {30, 150}) {
    std::mt19937_64 rng(20261217);
    std::normal_distribution<double> noise(0.0, 0.1);
    const int runs = n > kExactPairs ? 400 : 2000;
    int covered = 0;
    for (int k = 0; k < runs; ++k) {
      std::vector<double> x(static_cast<size_t>(n));
      for (auto& v : x) v = std::log(1.07) + noise(rng);
      const auto r = logRatioInterval(x, 0.95);
      covered += r.low <= 1.07 && 1.07 <= r.high;
    }
    const double rate = static_cast<double>(covered) / runs;
    EXPECT_NEAR(rate, 0.95, 3.0 * std::sqrt(0.95 * 0.05 / runs)) << n << " pairs";
  }
}

// A machine whose speed drifts by 3x over the run (the 94 to 274 ms of DEVELOPERS.md) multiplies
// both frames of a pair alike: the paired interval still finds B 10% slower, and excludes 1.
TEST(PairedRatio, ADriftCommonToBothSidesOfAPairCancels) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> jitter(0.0, 0.03);
  std::vector<double> a, b;
  for (int i = 0; i < 40; ++i) {
    const double load = 1.0 + 2.0 * i / 39.0;  // 1x to 3x
    a.push_back(100.0 * load * std::exp(jitter(rng)));
    b.push_back(110.0 * load * std::exp(jitter(rng)));
  }
  const auto r = pairedRatio(a, b);
  EXPECT_LT(r.low, 1.1);
  EXPECT_GT(r.high, 1.1);
  EXPECT_GT(r.low, 1.05);
  EXPECT_EQ(changeOf(r, 0.02), Change::kRegression);
}

}  // namespace
}  // namespace pbrcheck::bench
