// The bias statistic (check/term_stats.h, docs/TOLERANCES.md "Bias"): a systematic error of a few
// ULP, which no single value shows, fails its row; a correct shader does not, over many seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "check/brdf_check.h"
#include "check/sweep.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;

// n values near 1 with a bias bound of `beta` each and rounding-like errors of +-0.5 ULP, all
// shifted by `shift` (relative).
TermStats biasOf(double shift, double beta, int n = 100000) {
  TermAccumulator acc("t", {"x"}, true);
  for (int i = 0; i < n; ++i) {
    const double ref = 1.0 + 0.5 * (i % 1000) / 1000.0;
    const double noise = ((i * 7919) % 1001 - 500) / 1000.0 * 0x1p-24;
    const float gpu = static_cast<float>(ref * (1.0 + shift + noise));
    acc.add(i, 0, gpu, G::withBound(ref, 8.0 * beta * ref, beta * ref));
  }
  return acc.finish();
}

TEST(BiasStatistic, UnbiasedRoundingPasses) {
  const TermStats s = biasOf(0.0, 3e-7);
  EXPECT_TRUE(s.bias.checked);
  EXPECT_EQ(s.bias.values, 100000);
  EXPECT_TRUE(s.pass()) << s.bias.ratio;
  EXPECT_LT(s.bias.ratio, 0.2);
}

// A shift of 2.5 bias bounds is within every value's tolerance (8 bounds) but fails the row.
TEST(BiasStatistic, AShiftBeyondTheBiasBoundFailsWhereNoValueDoes) {
  const TermStats s = biasOf(7.5e-7, 3e-7);
  EXPECT_EQ(s.failures, 0);
  EXPECT_FALSE(s.bias.pass());
  EXPECT_FALSE(s.pass());
  EXPECT_NEAR(s.bias.mean, 7.5e-7, 5e-8);
  EXPECT_GT(s.bias.ratio, 2.0);
}

TEST(BiasStatistic, IsNotCheckedUnlessTheStageAsks) {
  TermAccumulator acc("t", {"x"});
  for (int i = 0; i < 1000; ++i) acc.add(i, 0, 1.000001f, G::withBound(1.0, 1e-5, 1e-9));
  const TermStats s = acc.finish();
  EXPECT_FALSE(s.bias.checked);
  EXPECT_TRUE(s.pass());
}

// Ill-conditioned values (bias bound over 2^-16 of themselves) are left out, so that a few of them
// do not hide a shift of the others.
TEST(BiasStatistic, IllConditionedValuesAreLeftOut) {
  TermAccumulator acc("t", {"x"}, true);
  for (int i = 0; i < 1000; ++i) acc.add(i, 0, 1.0f, G::withBound(1.0 + 1e-3, 1.0, 1.0));
  for (int i = 1000; i < 2000; ++i) acc.add(i, 0, 1.000001f, G::withBound(1.0, 1e-5, 1e-7));
  const TermStats s = acc.finish();
  EXPECT_EQ(s.bias.values, 1000);
  EXPECT_FALSE(s.bias.pass());
}

// Merging partial accumulators in order gives the statistic of one serial pass.
TEST(BiasStatistic, MergesLikeASerialPass) {
  TermAccumulator serial("t", {"x"}, true), a("t", {"x"}, true), b("t", {"x"}, true);
  for (int i = 0; i < 2000; ++i) {
    const float gpu = 1.0f + 1e-7f * static_cast<float>(i % 7);
    const G ref = G::withBound(1.0 + 1e-8 * (i % 5), 1e-6, 1e-7 * (1 + i % 3));
    serial.add(i, 0, gpu, ref);
    (i < 700 ? a : b).add(i, 0, gpu, ref);
  }
  a.merge(b);
  const BiasStats x = serial.finish().bias, y = a.finish().bias;
  EXPECT_EQ(x.values, y.values);
  EXPECT_NEAR(x.mean, y.mean, 1e-15);
  EXPECT_NEAR(x.standard_error, y.standard_error, 1e-15);
  EXPECT_NEAR(x.bound, y.bound, 1e-15);
}

// False alarms: correct shaders over 20 seeds pass every row's bias check (and every value). The
// largest bias ratio per shader is printed, so that the margin is seen.
class BiasFalseAlarms : public test::GpuSuite {};

void expectNoFalseAlarm(const BrdfUnderTest& brdf, const ref::BrdfModel& model) {
  BrdfKernel kernel(brdf);
  double worst = 0.0;
  std::string worst_at;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    SweepSpec sweep = defaultSweep();
    sweep.seed = seed;
    sweep.count = 50000;
    for (const auto& row : checkBrdf(kernel, sweep, model)) {
      EXPECT_TRUE(row.stats.bias.pass())
          << brdf.display_name << ", seed " << seed << ": " << row.name() << " bias "
          << row.stats.bias.mean << " over threshold " << row.stats.bias.threshold;
      EXPECT_EQ(row.stats.failures, 0) << row.name() << ", seed " << seed;
      if (row.stats.bias.ratio > worst) {
        worst = row.stats.bias.ratio;
        worst_at = row.name() + ", seed " + std::to_string(seed);
      }
    }
  }
  std::printf("%s: largest bias ratio over 20 seeds x 50000 configurations %.3g (%s)\n",
              brdf.display_name.c_str(), worst, worst_at.c_str());
}

TEST_F(BiasFalseAlarms, NoneForTheShippedBrdfOverTwentySeeds) {
  expectNoFalseAlarm(shippedBrdf(), {});
}

TEST_F(BiasFalseAlarms, NoneForAFilamentStyleBrdfOverTwentySeeds) {
  ref::BrdfModel model;
  model.geometry = ref::GeometryModel::kSmithGgxHeightCorrelated;
  expectNoFalseAlarm(
      userBrdf(std::string(PBRCHECK_SOURCE_DIR) + "/tests/data/brdf/filament_style.glsl"), model);
}

}  // namespace
}  // namespace pbrcheck::check
