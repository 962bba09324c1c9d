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
// The model's f90 (--f90): 1; Filament's saturate(dot(f0, 50 * 0.33)), which is 1 for every
// f0 of 2% or more in each channel and darkens the grazing reflection below; Unreal's
// saturate(50 f0.g). F_Model is Schlick with that f90: f0 at normal incidence, f90 at grazing.
TEST(Fresnel, GrazingReflectanceOfEachModel) {
  using ref::GrazingReflectance;
  const ref::Vec3<double> dielectric{0.04, 0.04, 0.04}, dark{0.004, 0.01, 0.002};
  EXPECT_EQ(ref::grazingReflectance(dark, GrazingReflectance::kOne), 1.0);
  EXPECT_EQ(ref::grazingReflectance(dielectric, GrazingReflectance::kFilament), 1.0);
  EXPECT_NEAR(ref::grazingReflectance(dark, GrazingReflectance::kFilament), 16.5 * 0.016, 1e-12);
  EXPECT_NEAR(ref::grazingReflectance(dark, GrazingReflectance::kUnreal), 0.5, 1e-12);
  for (auto g :
       {GrazingReflectance::kOne, GrazingReflectance::kFilament, GrazingReflectance::kUnreal}) {
    ref::BrdfModel m;
    m.f90 = g;
    const double f90 = ref::grazingReflectance(dark, g);
    EXPECT_NEAR(ref::F_Model(1.0, dark, m).y, dark.y, 1e-15) << ref::name(g);
    EXPECT_NEAR(ref::F_Model(0.0, dark, m).y, f90, 1e-15) << ref::name(g);
    EXPECT_EQ(ref::parseGrazingReflectance(ref::name(g)), g);
  }
}

}  // namespace pbrcheck::ref
