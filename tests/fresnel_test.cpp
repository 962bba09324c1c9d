// Properties of the reference Schlick Fresnel F_Schlick (reference/fresnel.h).
#include <gtest/gtest.h>

#include "reference/fresnel.h"

namespace pbrcheck::ref {
namespace {

const Vec3<double> kGold{1.0, 0.766, 0.336}, kWater{0.02, 0.02, 0.02};

// F(1) = f0 at normal incidence and F(0) = 1 at grazing, for any f0.
TEST(Fresnel, EndPoints) {
  for (const auto& f0 : {kGold, kWater, Vec3<double>{0.04, 0.5, 1.0}}) {
    const auto normal = F_Schlick(1.0, f0);
    const auto grazing = F_Schlick(0.0, f0);
    for (int c = 0; c < 3; ++c) {
      EXPECT_DOUBLE_EQ(normal[c], f0[c]);
      EXPECT_DOUBLE_EQ(grazing[c], 1.0);
    }
  }
}

// Reflectance rises monotonically from f0 to 1 towards grazing, and stays within [f0, 1].
TEST(Fresnel, MonotoneTowardsGrazing) {
  for (const auto& f0 : {kGold, kWater}) {
    double previous = 2.0;
    for (int i = 0; i <= 200; ++i) {
      const auto F = F_Schlick(i / 200.0, f0);
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(F[c], f0[c]);
        EXPECT_LE(F[c], 1.0);
      }
      EXPECT_LE(F[1], previous);
      previous = F[1];
    }
  }
}

// A perfect reflector (f0 = 1) reflects everything at every angle.
TEST(Fresnel, WhiteReflectorIsOne) {
  for (int i = 0; i <= 10; ++i) EXPECT_DOUBLE_EQ(F_Schlick(i / 10.0, splat(1.0)).x, 1.0);
}

}  // namespace
}  // namespace pbrcheck::ref
