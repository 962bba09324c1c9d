// Error statistics of a term (check/term_stats.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "check/term_stats.h"

namespace pbrcheck::check {
namespace {

using ref::GlslFloat;

TEST(UlpDistance, CountsRepresentableFloatsBetween) {
  EXPECT_EQ(ulpDistance(1.0f, 1.0f), 0);
  EXPECT_EQ(ulpDistance(1.0f, std::nextafter(1.0f, 2.0f)), 1);
  EXPECT_EQ(ulpDistance(-0.0f, 0.0f), 0);
  EXPECT_EQ(ulpDistance(-std::numeric_limits<float>::denorm_min(),
                        std::numeric_limits<float>::denorm_min()),
            2);
}

TEST(TermAccumulator, WithinTheBoundPassesBeyondItFails) {
  TermAccumulator acc("D", {"D"});
  acc.add(0, 0, 1.0f, GlslFloat::withBound(1.0 + 1e-7, 1e-7));  // 0.5 of the tolerance
  TermStats s = acc.finish();
  EXPECT_TRUE(s.pass());
  EXPECT_NEAR(s.max_bound_ratio, 0.5, 1e-6);
  acc.add(1, 0, 1.0f, GlslFloat::withBound(1.0 + 3e-7, 1e-7));  // 1.5 of the tolerance
  s = acc.finish();
  EXPECT_FALSE(s.pass());
  EXPECT_EQ(s.failures, 1);
  EXPECT_EQ(s.worst.sample, 1);
  EXPECT_EQ(s.samples, 2);
}

TEST(TermAccumulator, GpuNanWhereTheReferenceIsFiniteFails) {
  TermAccumulator acc("G", {"G"});
  acc.add(0, 0, std::nanf(""), GlslFloat::withBound(0.5, 1e-7));
  const TermStats s = acc.finish();
  EXPECT_EQ(s.gpu_nan, 1);
  EXPECT_FALSE(s.pass());
}

TEST(TermAccumulator, MatchingNonFiniteValuesAgree) {
  TermAccumulator acc("x", {"x"});
  acc.add(0, 0, std::nanf(""), GlslFloat::withBound(std::nan(""), 0.0));
  acc.add(1, 0, INFINITY, GlslFloat::withBound(INFINITY, 0.0));
  const TermStats s = acc.finish();
  EXPECT_EQ(s.ref_nan, 1);
  EXPECT_EQ(s.ref_inf, 1);
  EXPECT_TRUE(s.pass());
}

TEST(TermAccumulator, UnboundedValuesAreCountedNotFailed) {
  TermAccumulator acc("radiance", {"r"});
  acc.add(0, 0, 2.0f, GlslFloat::withBound(1.0, INFINITY));
  const TermStats s = acc.finish();
  EXPECT_EQ(s.unbounded, 1);
  EXPECT_TRUE(s.pass());
}

TEST(TermAccumulator, RelativeErrorUsesTheFloor) {
  TermAccumulator acc("x", {"x"});
  acc.add(0, 0, 1e-9f, GlslFloat::withBound(0.0, 1.0));
  EXPECT_NEAR(acc.finish().max_relative, 1e-9 / kRelativeErrorFloor, 1e-6);
}

// Partial accumulators merged in order give the statistics of one serial pass.
TEST(TermAccumulator, MergeEqualsSerial) {
  TermAccumulator serial("x", {"x"}), a("x", {"x"}), b("x", {"x"});
  for (int i = 0; i < 200; ++i) {
    const float gpu = 1.0f + static_cast<float>(i) * 1e-7f;
    const auto r = GlslFloat::withBound(1.0 + i * 1.1e-7, 1e-6);
    serial.add(i, 0, gpu, r);
    (i < 100 ? a : b).add(i, 0, gpu, r);
  }
  a.merge(b);
  const TermStats s = serial.finish(), m = a.finish();
  EXPECT_EQ(s.max_relative, m.max_relative);
  EXPECT_EQ(s.p99_relative, m.p99_relative);
  EXPECT_EQ(s.worst.sample, m.worst.sample);
  EXPECT_EQ(s.samples, m.samples);
  EXPECT_EQ(s.values, m.values);
}

}  // namespace
}  // namespace pbrcheck::check
