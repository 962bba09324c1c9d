// The median's order-statistic interval (bench/median_interval.h) that every median of bench
// carries: its cut is the binomial one, it covers the true median at its confidence whatever the
// distribution, and it says when there are too few values for a bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bench/median_interval.h"

namespace pbrcheck::bench {
namespace {

TEST(MedianInterval, SixValuesAreTheFewestFor95PercentAndSpanTheirRange) {
  const auto five = medianInterval({5, 1, 4, 2, 3});
  EXPECT_DOUBLE_EQ(five.median, 3.0);
  EXPECT_FALSE(five.bounded()) << "2 / 2^5 = 0.0625 > 0.05: no bounded 95% interval";
  const auto six = medianInterval({6, 1, 5, 2, 4, 3});
  ASSERT_TRUE(six.bounded());
  EXPECT_DOUBLE_EQ(six.median, 3.5);
  EXPECT_DOUBLE_EQ(six.low, 1.0);
  EXPECT_DOUBLE_EQ(six.high, 6.0);
  EXPECT_DOUBLE_EQ(six.confidence, 1.0 - 2.0 / 64.0);
}

// n = 100 at 95%: P(B <= 39) = 0.0176 <= 0.025 < P(B <= 40) = 0.0284 (Binomial(100, 1/2)), so
// 40 values are cut from each end: [x_(40), x_(61)].
TEST(MedianInterval, TheCutIsTheBinomialQuantile) {
  std::vector<double> x(100);
  for (int i = 0; i < 100; ++i) x[static_cast<size_t>(i)] = 100 - i;  // 100 .. 1
  const auto m = medianInterval(x);
  EXPECT_DOUBLE_EQ(m.low, 40.0);
  EXPECT_DOUBLE_EQ(m.high, 61.0);
  EXPECT_NEAR(m.confidence, 1.0 - 2.0 * 0.0176, 0.001);
}

// Over 4000 simulated samples of 30 skewed times (a log-normal, as frame times are), the
// interval covers the true median at least 95% of the time, less three standard errors.
TEST(MedianInterval, CoversTheTrueMedianAtItsConfidence) {
  std::mt19937_64 rng(12);
  std::lognormal_distribution<double> time(std::log(20.0), 0.3);  // median 20
  int covered = 0;
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(30);
    for (double& v : x) v = time(rng);
    const auto m = medianInterval(x);
    ASSERT_GE(m.confidence, 0.95);
    covered += m.low <= 20.0 && 20.0 <= m.high;
  }
  const double se = std::sqrt(0.95 * 0.05 / trials);
  EXPECT_GE(static_cast<double>(covered) / trials, 0.95 - 3.0 * se) << covered;
}

TEST(MedianInterval, ItsRelativeHalfWidthIsTheLargerSide) {
  const auto m = medianInterval({8, 9, 10, 10, 10, 13});
  EXPECT_DOUBLE_EQ(m.median, 10.0);
  EXPECT_DOUBLE_EQ(m.relativeHalfWidth(), 0.3);
}

}  // namespace
}  // namespace pbrcheck::bench
