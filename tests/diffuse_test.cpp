// Burley's diffuse lobe (reference/burley.h, validate --diffuse burley|burley-alpha) against its
// mathematics, Burley 2012 §5.3: f_d = (kd / pi) F_S(NoL) F_S(NoV),
// F_S(x) = 1 + (fd90 - 1)(1 - x)^5, fd90 = 0.5 + 2 r LoH^2, r the perceptual roughness (burley)
// or alpha = r^2 (burley-alpha), clamped below to min_roughness.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference/cook_torrance.h"
#include "reference/glsl_float.h"

namespace pbrcheck::ref {
namespace {

BrdfModel withDiffuse(DiffuseModel d) {
  BrdfModel m;
  m.diffuse = d;
  return m;
}

template <class T>
SceneVectors<T> cosines(double NoL, double NoV, double LoH) {
  SceneVectors<T> sv{};
  sv.NoL = T(NoL);
  sv.NoV = T(NoV);
  sv.LoH = T(LoH);
  sv.NoH = T(1.0);
  return sv;
}

template <class T>
MatProps<T> material(double roughness, const Vec3<double>& color = {0.8, 0.5, 0.2}) {
  MatProps<T> m;
  m.roughness = T(roughness);
  m.metalness = T(0.0);
  m.color = {T(color.x), T(color.y), T(color.z)};
  return m;
}

Vec3<double> fd(DiffuseModel d, double NoL, double NoV, double LoH, double roughness) {
  return diffuseBRDF(cosines<double>(NoL, NoV, LoH), material<double>(roughness), withDiffuse(d));
}

const Vec3<double> kLambert = Vec3<double>{0.8, 0.5, 0.2} / kPi;

void expectScaledLambert(const Vec3<double>& f, double scale, const std::string& where) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(f[c], scale * kLambert[c], 1e-14) << where << " c" << c;
}

TEST(BurleyDiffuse, NamesRoundTripAndTheParserKnowsThem) {
  for (auto d : {DiffuseModel::kBurley, DiffuseModel::kBurleyAlpha})
    EXPECT_EQ(parseDiffuseModel(name(d)), d);
  EXPECT_EQ(name(DiffuseModel::kBurley), "burley");
  EXPECT_EQ(name(DiffuseModel::kBurleyAlpha), "burley-alpha");
  EXPECT_FALSE(parseDiffuseModel("disney"));
}

// F_S(1) = 1 whatever fd90: light and view along the normal see Lambert.
TEST(BurleyDiffuse, EqualsLambertWhereLightAndViewAreAlongTheNormal) {
  for (auto d : {DiffuseModel::kBurley, DiffuseModel::kBurleyAlpha})
    for (double r : {0.0, 0.3, 0.5, 1.0})
      for (double LoH : {0.0, 0.4, 1.0})
        expectScaledLambert(fd(d, 1.0, 1.0, LoH, r), 1.0, "r " + std::to_string(r));
}

// fd90 = 1 where 2 r LoH^2 = 0.5: F_S = 1 at every angle.
TEST(BurleyDiffuse, EqualsLambertWhereFd90IsOne) {
  for (const auto& [r, LoH] :
       {std::pair{0.5, std::sqrt(0.5)}, std::pair{1.0, 0.5}, std::pair{0.25, 1.0}})
    for (double NoL : {0.0, 0.2, 0.7, 1.0})
      for (double NoV : {1e-4, 0.3, 0.9})
        expectScaledLambert(fd(DiffuseModel::kBurley, NoL, NoV, LoH, r), 1.0,
                            "NoL " + std::to_string(NoL) + " NoV " + std::to_string(NoV));
  // burley-alpha: alpha = 0.5, so r = sqrt(0.5), LoH = sqrt(0.5).
  expectScaledLambert(fd(DiffuseModel::kBurleyAlpha, 0.3, 0.6, std::sqrt(0.5), std::sqrt(0.5)), 1.0,
                      "burley-alpha");
}

// Helmholtz reciprocity: F_S(NoL) F_S(NoV) is symmetric in its two cosines.
TEST(BurleyDiffuse, IsSymmetricInNoLAndNoV) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto d : {DiffuseModel::kBurley, DiffuseModel::kBurleyAlpha})
    for (int i = 0; i < 10000; ++i) {
      const double a = u(rng), b = u(rng), LoH = u(rng), r = u(rng);
      const auto f = fd(d, a, b, LoH, r), g = fd(d, b, a, LoH, r);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(f[c], g[c], 1e-15 * std::abs(f[c])) << i;
    }
}

// At NoL = NoV = 0 each scatter is fd90: f_d = fd90^2 kd / pi.
TEST(BurleyDiffuse, IsFd90SquaredTimesLambertWithLightAndViewOnTheHorizon) {
  for (double r : {0.1, 0.5, 1.0})
    for (double LoH : {0.0, 0.5, std::sqrt(0.5), 1.0}) {
      const double fd90 = 0.5 + 2.0 * r * LoH * LoH;
      expectScaledLambert(fd(DiffuseModel::kBurley, 0.0, 0.0, LoH, r), fd90 * fd90,
                          "r " + std::to_string(r) + " LoH " + std::to_string(LoH));
    }
}

// One fd90 from r, the other from alpha = r^2: the same at r = 1, and at r = 0.5 the
// retro-reflection 2 r LoH^2 is halved (0.5 LoH^2 against LoH^2).
TEST(BurleyDiffuse, PerceptualAndAlphaAgreeAtRoughnessOneAndDifferAtHalfAsTheFormulaSays) {
  const double NoL = 0.3, NoV = 0.6, LoH = 0.8;
  const auto scatter = [&](double fd90) {
    return (1.0 + (fd90 - 1.0) * std::pow(1.0 - NoL, 5.0)) *
           (1.0 + (fd90 - 1.0) * std::pow(1.0 - NoV, 5.0));
  };
  const auto p1 = fd(DiffuseModel::kBurley, NoL, NoV, LoH, 1.0);
  const auto a1 = fd(DiffuseModel::kBurleyAlpha, NoL, NoV, LoH, 1.0);
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(p1[c], a1[c]);
  expectScaledLambert(fd(DiffuseModel::kBurley, NoL, NoV, LoH, 0.5),
                      scatter(0.5 + 2.0 * 0.5 * LoH * LoH), "burley r 0.5");
  expectScaledLambert(fd(DiffuseModel::kBurleyAlpha, NoL, NoV, LoH, 0.5),
                      scatter(0.5 + 2.0 * 0.25 * LoH * LoH), "burley-alpha r 0.5");
  const double gap = scatter(0.5 + LoH * LoH) - scatter(0.5 + 0.5 * LoH * LoH);
  EXPECT_GT(gap, 0.05) << "the two models are told apart at r = 0.5";
}

// The roughness of fd90 is clamped as D_GGX clamps it: r = 0 is r = min_roughness.
TEST(BurleyDiffuse, ClampsRoughnessBelowAsDGgxDoes) {
  for (auto d : {DiffuseModel::kBurley, DiffuseModel::kBurleyAlpha}) {
    const auto at0 = fd(d, 0.2, 0.4, 0.9, 0.0);
    const auto atMin = fd(d, 0.2, 0.4, 0.9, BrdfModel{}.min_roughness);
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(at0[c], atMin[c]);
  }
}

// With GlslFloat the bound (the envelope of the forms) is finite and a few ULP relative, and a
// correctly rounded fp32 evaluation on this CPU, a conforming implementation, lies within it.
TEST(BurleyDiffuse, GlslFloatBoundIsFiniteSmallAndContainsACpuFp32Evaluation) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (auto d : {DiffuseModel::kBurley, DiffuseModel::kBurleyAlpha})
    for (int i = 0; i < 20000; ++i) {
      // Float inputs, exact in GlslFloat (bound 0), as validate gives the GPU's own cosines.
      const auto f32 = [&](double x) { return double(float(x)); };
      const double NoL = f32(u(rng)), NoV = f32(std::max(u(rng), 1e-4)), LoH = f32(u(rng));
      const double r = f32(u(rng));
      const Vec3<double> color{f32(u(rng)), f32(u(rng)), f32(u(rng))};
      const auto g = diffuseBRDF(cosines<GlslFloat>(NoL, NoV, LoH), material<GlslFloat>(r, color),
                                 withDiffuse(d));
      const auto f =
          diffuseBRDF(cosines<float>(NoL, NoV, LoH), material<float>(r, color), withDiffuse(d));
      for (int c = 0; c < 3; ++c) {
        ASSERT_TRUE(std::isfinite(g[c].bound)) << i;
        ASSERT_LE(g[c].bias, g[c].bound) << i;
        ASSERT_LE(std::abs(double(f[c]) - g[c].value), g[c].bound)
            << name(d) << " sample " << i << ": float " << f[c] << ", reference " << g[c].value;
        if (g[c].value > 1e-6) worst = std::max(worst, g[c].bound / g[c].value);
      }
    }
  // Dominated by pow near x = 1 (log2's 2^-21 absolute allowance, times the exponent 5: a
  // relative 1.7e-6 on p), which mix(1, fd90, p) takes through both of its ends, in each scatter.
  EXPECT_LT(worst, 3e-5) << "largest relative bound";
  EXPECT_GT(worst, 1e-7) << "a bound that is not vacuous";
}

}  // namespace
}  // namespace pbrcheck::ref
