// Change points of a benchmark history (bench/change_points.h): a +5% step in 40 points is found
// where it is, a flat series has none at about the rate alpha, two steps are both found, the
// answer is deterministic, and a series too short to split has none.
//
// "10% noise" is the noise of one frame: each point of a bench series is the median of many
// frames, here 25 (the point's own noise is then about 1.2533 * 10% / 5 = 2.5%). With 10% noise
// on the points themselves a 5% step over 20 + 20 points is t = 0.05 / (0.1 sqrt(2 / 20)) = 1.6
// standard errors: no test at alpha 0.01 sees it (measured: 1.6% of 4000 series), and none is
// claimed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "bench/change_points.h"

namespace pbrcheck::bench {
namespace {

constexpr int kFrames = 25;  // frames per point

struct Step {
  int at;
  double size;  // relative
};

// `n` points of 10 ms, each the median of kFrames frames of 10% normal noise, with `steps`.
std::vector<double> series(unsigned seed, int n, const std::vector<Step>& steps = {}) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<double> s;
  for (int i = 0; i < n; ++i) {
    double level = 10.0;
    for (const Step& st : steps)
      if (i >= st.at) level *= 1.0 + st.size;
    std::vector<double> frames(kFrames);
    for (double& f : frames) f = level * (1.0 + noise(rng));
    std::nth_element(frames.begin(), frames.begin() + kFrames / 2, frames.end());
    s.push_back(frames[kFrames / 2]);
  }
  return s;
}

bool foundNear(const std::vector<ChangePoint>& cps, int at) {
  return cps.size() == 1 && std::abs(cps[0].index - at) <= 2;
}

TEST(ChangePoints, ANoiselessStepIsSplitExactlyThere) {
  std::vector<double> x(30, 1.0);
  std::fill(x.begin() + 17, x.end(), 2.0);
  EXPECT_EQ(bestSplit(x, 0, 30, 4).index, 17);
  EXPECT_EQ(welchPValue(x, 0, 17, 30), 0.0) << "two constant segments that differ";
  const auto cps = changePoints(x);
  ASSERT_EQ(cps.size(), 1u);
  EXPECT_EQ(cps[0].index, 17);
  EXPECT_DOUBLE_EQ(cps[0].step, 1.0);
}

TEST(ChangePoints, OneFivePercentStepIsFoundWhereItIsWithItsSize) {
  const auto cps = changePoints(series(1, 40, {{20, 0.05}}));
  ASSERT_TRUE(foundNear(cps, 20)) << cps.size() << " change points";
  EXPECT_NEAR(cps[0].step, 0.05, 0.02);
  EXPECT_LT(cps[0].p_value, 0.01);
  EXPECT_NEAR(cps[0].mean_before, 10.0, 0.2);
}

// Over 4000 seeds (alpha 0.01): exactly one change within 2 points of the step in 88.9% of the
// series with a +5% step, and a false alarm in 1.5% of the flat ones (alpha times about 1.5:
// Welch's approximation is liberal in the far tail when one side has 4 points). Here 50 seeds of
// each, with room for the binomial spread.
TEST(ChangePoints, DetectionAndFalseAlarmRatesOverFiftySeries) {
  int detected = 0, false_alarms = 0;
  for (unsigned seed = 0; seed < 50; ++seed) {
    detected += foundNear(changePoints(series(1000 + seed, 40, {{20, 0.05}})), 20);
    false_alarms += !changePoints(series(2000 + seed, 40)).empty();
  }
  EXPECT_GE(detected, 40) << "of 50 series with a +5% step";
  EXPECT_LE(false_alarms, 3) << "of 50 flat series";
}

// Two steps of +8% at 20 and 40 of 60 points: over 2000 seeds both are found, each within 2
// points and nothing else, in 91.5% of the series (3.9% have a third change, a false alarm inside
// a segment). An up-then-down pair (+5% at 20, -5% at 40) is found in only 37%: binary
// segmentation with kappa at the segment's end sees little difference either side of any one
// split (M&J's search over kappa is what finds such a pair; not done here).
TEST(ChangePoints, TwoStepsAreBothFound) {
  int both = 0;
  for (unsigned seed = 0; seed < 20; ++seed) {
    const auto cps = changePoints(series(3000 + seed, 60, {{20, 0.08}, {40, 0.08}}));
    if (cps.size() != 2) continue;
    EXPECT_LT(cps[0].index, cps[1].index) << "sorted by index";
    both += std::abs(cps[0].index - 20) <= 2 && std::abs(cps[1].index - 40) <= 2;
    EXPECT_NEAR(cps[0].step, 0.08, 0.03);
    EXPECT_NEAR(cps[1].step, 0.08, 0.03);
  }
  EXPECT_GE(both, 16) << "of 20 series with two steps";
}

TEST(ChangePoints, TheSameSeriesGivesTheSameAnswer) {
  const auto x = series(4, 50, {{25, 0.1}});
  const auto a = changePoints(x), b = changePoints(x);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, b[i].index);
    EXPECT_EQ(a[i].p_value, b[i].p_value);
    EXPECT_EQ(a[i].step, b[i].step);
  }
}

TEST(ChangePoints, ASeriesTooShortToSplitHasNone) {
  // 7 points cannot hold two segments of 4, however large the step.
  EXPECT_TRUE(changePoints({1, 1, 1, 1, 9, 9, 9}).empty());
  EXPECT_TRUE(changePoints({}).empty());
  EXPECT_TRUE(changePoints({1, 1, 1, 9, 9, 9}, {.alpha = 0.01, .min_segment = 3}).size() == 1);
}

}  // namespace
}  // namespace pbrcheck::bench
