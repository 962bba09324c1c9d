// Properties of the reference GGX distribution D_GGX (reference/ggx.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/ggx.h"
#include "support/quadrature.h"

namespace pbrcheck::ref {
namespace {

constexpr double kPi = std::numbers::pi;

BrdfModel unclamped() {
  BrdfModel m;
  m.min_roughness = 0.0;
  return m;
}

// The projected microfacet area is the macro-surface: the integral of D(h) (n.h) over the
// hemisphere is 1 (Walter et al. 2007 eq. 4), checked by quadrature over theta_h to 1e-6.
class GgxNormalization : public ::testing::TestWithParam<double> {};

TEST_P(GgxNormalization, ProjectedAreaIntegratesToOne) {
  const double roughness = GetParam();
  const BrdfModel model = unclamped();
  // 2 pi int_0^{pi/2} D(cos t) cos t sin t dt; the peak at t = 0 is resolved by the adaptive rule.
  const double integral =
      2.0 * kPi *
      test::integrate(
          [&](double t) {
            return D_GGX(std::cos(t), roughness, model) * std::cos(t) * std::sin(t);
          },
          0.0, kPi / 2.0, 1e-12);
  EXPECT_NEAR(integral, 1.0, 1e-6) << "roughness " << roughness;
}

INSTANTIATE_TEST_SUITE_P(Roughness, GgxNormalization,
                         ::testing::Values(0.02, 0.045, 0.1, 0.2, 0.3, 0.5, 0.7, 0.85, 1.0));

// Mitsuba 3 test_microfacet: an isotropic GGX of alpha = 0.1 has D(n) = 1 / (pi alpha^2).
TEST(Ggx, PeakValueIsOneOverPiAlphaSquared) {
  const double alpha = 0.1;
  EXPECT_NEAR(D_GGX(1.0, std::sqrt(alpha), unclamped()), 31.8309879, 1e-6);
  for (double r : {0.05, 0.3, 0.9})
    // The double reference loses digits to (a2 - 1) + 1 at the peak: 1e-16 / a2 relative.
    EXPECT_NEAR(D_GGX(1.0, r, unclamped()), 1.0 / (kPi * std::pow(r, 4)),
                1e-10 / (kPi * std::pow(r, 4)));
}

// At roughness 1 (alpha = 1) GGX is the uniform distribution of projected area, 1/pi.
TEST(Ggx, RoughnessOneIsConstant) {
  for (double NoH : {0.0, 0.2, 0.5, 0.9, 1.0})
    EXPECT_DOUBLE_EQ(D_GGX(NoH, 1.0, unclamped()), 1 / kPi);
}

// D decreases away from the normal for every roughness below 1.
TEST(Ggx, MonotoneInNoH) {
  for (double r : {0.05, 0.3, 0.6, 0.95}) {
    double previous = 0.0;
    for (int i = 0; i <= 100; ++i) {
      const double d = D_GGX(i / 100.0, r, unclamped());
      EXPECT_GE(d, previous) << "roughness " << r << " NoH " << i / 100.0;
      previous = d;
    }
  }
}

// The clamp is what keeps roughness 0 finite: 0/0 at NoH = 1 without it.
TEST(Ggx, RoughnessClampKeepsMirrorFinite) {
  const BrdfModel clamped;
  EXPECT_TRUE(std::isnan(D_GGX(1.0, 0.0, unclamped())));
  EXPECT_TRUE(std::isfinite(D_GGX(1.0, 0.0, clamped)));
  EXPECT_DOUBLE_EQ(D_GGX(0.7, 0.0, clamped), D_GGX(0.7, clamped.min_roughness, clamped));
}

}  // namespace
}  // namespace pbrcheck::ref
