// The point light's falloff models (reference/point_light.h, validate --light): each against its
// mathematics, and on the GPU a shader written with each falloff passes against the model it
// claims and fails against the default in the pointLightAttenuation row.
#include <gtest/gtest.h>

#include <cmath>

#include "check/brdf_check.h"
#include "check/mutant.h"
#include "check/robustness.h"
#include "check/sweep.h"
#include "reference/point_light.h"
#include "support/fixtures.h"

namespace pbrcheck {
namespace {

ref::BrdfModel withFalloff(ref::LightFalloff f, double floor = 1e-4) {
  ref::BrdfModel m;
  m.falloff = f;
  m.light_distance_floor = floor;
  return m;
}

using ref::LightFalloff;

TEST(LightFalloff, InverseSquareIsOneOverDSquaredAboveItsFloor) {
  const auto m = withFalloff(LightFalloff::kInverseSquare, 0.0);
  for (double d : {0.001, 0.5, 1.0, 7.0, 100.0})
    EXPECT_DOUBLE_EQ(ref::pointLightAttenuation(d, 1.0, m), 1.0 / (d * d)) << d;
  EXPECT_DOUBLE_EQ(ref::pointLightAttenuation(1e-3, 1.0, withFalloff(LightFalloff::kInverseSquare)),
                   1e4)
      << "max(d^2, 1e-4) keeps a light at d -> 0 finite";
}

// Karis 2013 eq. 9: 1/d^2 near the light, exactly 0 at and beyond the range, continuous.
TEST(LightFalloff, WindowedReachesZeroAtTheRangeAndIsInverseSquareNearTheLight) {
  const auto m = withFalloff(LightFalloff::kWindowedInverseSquare);
  EXPECT_EQ(ref::pointLightAttenuation(10.0, 10.0, m), 0.0);
  EXPECT_EQ(ref::pointLightAttenuation(12.0, 10.0, m), 0.0);
  // At d = range / 20 the window is (1 - 20^-4)^2: within 2 x 20^-4 of the inverse square.
  EXPECT_NEAR(ref::pointLightAttenuation(0.5, 10.0, m) * 0.25, 1.0, 2.0 * std::pow(20.0, -4.0));
  EXPECT_DOUBLE_EQ(ref::pointLightAttenuation(0.5, 10.0, m),
                   std::pow(1.0 - std::pow(0.05, 4.0), 2.0) / 0.25);
  const double below = ref::pointLightAttenuation(10.0 - 1e-6, 10.0, m);
  EXPECT_LT(below, 1e-10);
}

// KHR_lights_punctual's window is not squared: it lets more light reach the same distance.
TEST(LightFalloff, KhrRangeIsTheUnsquaredWindow) {
  const auto khr = withFalloff(LightFalloff::kKhrRange);
  const auto karis = withFalloff(LightFalloff::kWindowedInverseSquare);
  for (double d = 0.5; d < 10.0; d += 0.5) {
    const double window = 1.0 - std::pow(d / 10.0, 4.0);
    EXPECT_NEAR(ref::pointLightAttenuation(d, 10.0, khr), window / (d * d), 1e-12 / (d * d));
    EXPECT_GT(ref::pointLightAttenuation(d, 10.0, khr), ref::pointLightAttenuation(d, 10.0, karis));
  }
  EXPECT_EQ(ref::pointLightAttenuation(10.0, 10.0, khr), 0.0);
}

// A directional light has no falloff: its intensity arrives whole at every distance and range.
TEST(LightFalloff, DirectionalIsOneAtEveryDistance) {
  const auto m = withFalloff(LightFalloff::kDirectional);
  for (double d : {0.0, 1e-3, 1.0, 30.0, 1e6})
    EXPECT_EQ(ref::pointLightAttenuation(d, 5.0, m), 1.0) << d;
  EXPECT_EQ(ref::parseLightFalloff("directional"), LightFalloff::kDirectional);
}

// A hard cutoff at the range: the falloff below it, exactly 0 from it on; the windowed falloffs
// reach 0 there anyway.
TEST(LightFalloff, TheCutoffIsZeroFromTheRangeOnAndTheFalloffBelowIt) {
  auto m = withFalloff(LightFalloff::kInverseSquare, 0.0);
  m.light_cutoff = true;
  for (double d : {0.5, 1.0, 4.999})
    EXPECT_DOUBLE_EQ(ref::pointLightAttenuation(d, 5.0, m), 1.0 / (d * d)) << d;
  for (double d : {5.0, 5.001, 100.0}) EXPECT_EQ(ref::pointLightAttenuation(d, 5.0, m), 0.0) << d;
  auto windowed = withFalloff(LightFalloff::kWindowedInverseSquare);
  for (double d : {0.5, 4.9, 5.0, 6.0}) {
    const double without = ref::pointLightAttenuation(d, 5.0, windowed);
    windowed.light_cutoff = true;
    EXPECT_DOUBLE_EQ(ref::pointLightAttenuation(d, 5.0, windowed), without) << d;
    windowed.light_cutoff = false;
  }
}

// Where the falloff jumps, the side of an fp32 distance is not defined: a robustness class.
TEST(LightFalloff, ADistanceAtTheCutoffIsARobustnessConfiguration) {
  check::BrdfSample s{};
  s.N = {0.0f, 0.0f, 1.0f, 0.0f};
  s.V = {0.0f, 0.6f, 0.8f, 0.0f};
  s.L = {0.0f, 0.0f, 1.0f, 0.0f};
  s.P = {0.0f, 0.0f, 0.0f, 0.0f};
  s.color_roughness = {0.5f, 0.5f, 0.5f, 0.5f};
  s.light_position_range = {0.0f, 0.0f, 2.0f, 2.0f};  // d = range = 2
  auto m = withFalloff(LightFalloff::kInverseSquare, 0.0);
  EXPECT_EQ(check::singularityOf(s, m), check::Singularity::kNone);
  m.light_cutoff = true;
  EXPECT_EQ(check::singularityOf(s, m), check::Singularity::kAtCutoff);
  s.light_position_range.w = 2.1f;
  EXPECT_EQ(check::singularityOf(s, m), check::Singularity::kNone);
}

TEST(LightFalloff, NamesRoundTrip) {
  for (auto f : {LightFalloff::kWindowedInverseSquare, LightFalloff::kInverseSquare,
                 LightFalloff::kKhrRange})
    EXPECT_EQ(ref::parseLightFalloff(ref::name(f)), f);
  EXPECT_FALSE(ref::parseLightFalloff("quadratic"));
}

// The shipped shader with its falloff written as a tutorial (1 / (d * d)) or as KHR_lights_punctual
// recommends, each checked against its own model and against the default.
class LightFalloffOnGpu : public test::GpuSuite {
 protected:
  static check::BrdfUnderTest withFalloffGlsl(const std::string& body) {
    check::Mutant m;
    m.id = "falloff";
    m.find = "  return window * window / max(distance * distance, 1e-4);";
    m.replace = body;
    return check::applyMutant(check::shippedBrdf(), m);
  }
  static void expectClaimedModelOnly(const check::BrdfUnderTest& brdf,
                                     const ref::BrdfModel& claimed) {
    check::SweepSpec sweep = check::defaultSweep();
    sweep.count = 20000;
    check::BrdfKernel kernel(brdf);
    check::StageResult own, other;
    own.rows = check::checkBrdf(kernel, sweep, claimed);
    other.rows = check::checkBrdf(kernel, sweep, {});
    for (const auto& r : own.rows) EXPECT_TRUE(r.pass()) << r.name() << " against its own model";
    EXPECT_FALSE(other.row("pointLightAttenuation")->pass());
  }
};

TEST_F(LightFalloffOnGpu, PlainInverseSquarePassesItsModelOnly) {
  expectClaimedModelOnly(withFalloffGlsl("  return 1.0 / (distance * distance);"),
                         withFalloff(LightFalloff::kInverseSquare, 0.0));
}

TEST_F(LightFalloffOnGpu, KhrRangeWindowPassesItsModelOnly) {
  expectClaimedModelOnly(withFalloffGlsl("  return window / max(distance * distance, 1e-4);"),
                         withFalloff(LightFalloff::kKhrRange));
}

TEST_F(LightFalloffOnGpu, AHardCutoffPassesItsModelAndACutoffInTheWrongPlaceFails) {
  auto claimed = withFalloff(LightFalloff::kInverseSquare, 0.0);
  claimed.light_cutoff = true;
  expectClaimedModelOnly(withFalloffGlsl("  if (distance >= range) return 0.0;\n"
                                         "  return 1.0 / (distance * distance);"),
                         claimed);
  check::SweepSpec sweep = check::defaultSweep();
  sweep.count = 20000;
  for (const char* body : {"  return 1.0 / (distance * distance);",  // no cutoff
                           "  if (distance >= 0.9 * range) return 0.0;\n"
                           "  return 1.0 / (distance * distance);"}) {
    check::BrdfKernel kernel(withFalloffGlsl(body));
    check::StageResult r;
    r.rows = check::checkBrdf(kernel, sweep, claimed);
    EXPECT_FALSE(r.row("pointLightAttenuation")->pass()) << body;
  }
}

}  // namespace
}  // namespace pbrcheck
