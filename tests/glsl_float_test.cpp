// GlslFloat's bounds (reference/glsl_float.h): that they bound a real fp32 evaluation.
#include <gtest/gtest.h>

#include <cmath>

#include "check/brdf_sample.h"
#include "check/sweep.h"
#include "check/term_stats.h"
#include "reference/point_light.h"

namespace pbrcheck::ref {
namespace {

using G = GlslFloat;

TEST(GlslFloat, LiteralsCarryTheirRoundingToFloat) {
  EXPECT_EQ(G(0.5).bound, 0.0);                              // a float exactly
  EXPECT_EQ(G(0.04).bound, std::abs(double(0.04f) - 0.04));  // not a float
  EXPECT_EQ(G(kPi).bound, std::abs(double(float(kPi)) - kPi));
}

TEST(GlslFloat, CorrectlyRoundedOperationsAreBoundedByHalfAnUlp) {
  const G a(0.1f), b(0.7f);
  const G p = a * b;
  EXPECT_NEAR(p.value, double(0.1f) * double(0.7f), 0.0);
  EXPECT_LE(std::abs(double(0.1f * 0.7f) - p.value), p.bound);
  EXPECT_LE(p.bound, 0x1p-24 * p.value * 1.0001 + kFltMin);
}

TEST(GlslFloat, DivisionByAnUncertainZeroIsUnbounded) {
  const G zero_ish = G::withBound(1e-9, 1e-8);
  EXPECT_TRUE(std::isinf((G(1.0) / zero_ish).bound));
}

TEST(GlslFloat, PowOfZeroIsFinite) {
  const G p = pow(G(0.0), G(5.0));
  EXPECT_EQ(p.value, 0.0);
  EXPECT_TRUE(std::isfinite(p.bound));
}

TEST(GlslFloat, SqrtNearZeroUsesTheInterval) {
  // sqrt is not Lipschitz at 0: an input error of 1e-10 may move the result by 1e-5.
  const G s = sqrt(G::withBound(0.0, 1e-10));
  EXPECT_GE(s.bound, 1e-5);
}

// dot may be summed in any order by the GPU (llvmpipe sums z + y first): the bound covers both.
TEST(GlslFloat, DotBoundCoversAnySummationOrder) {
  const Vec3<float> a{0.163877279f, 0.804731965f, 0.570570529f};
  const Vec3<float> b{-0.0197851863f, -0.0583940409f, 0.998097539f};
  const G d = dot(fromFloat<G>(a), fromFloat<G>(b));
  const float forward = (a.x * b.x + a.y * b.y) + a.z * b.z;
  const float backward = (a.z * b.z + a.y * b.y) + a.x * b.x;
  EXPECT_LE(std::abs(double(forward) - d.value), d.bound);
  EXPECT_LE(std::abs(double(backward) - d.value), d.bound);
}

// The reference evaluated in actual fp32 on this CPU (IEEE, correctly rounded + - * / sqrt, and
// libm's powf) is a conforming implementation: its results must lie within the bound, without
// the safety factor, for every term over the default sweep.
TEST(GlslFloat, BoundsContainACpuFp32Evaluation) {
  const BrdfModel model;
  const auto spec = check::defaultSweep();
  int checked = 0;
  auto expectWithin = [&](float f, G r, const char* what, int64_t i) {
    if (!std::isfinite(r.value)) return;
    ASSERT_LE(std::abs(double(f) - r.value), r.bound)
        << what << " at sample " << i << ": float " << f << " reference " << r.value;
    ++checked;
  };
  for (int64_t i = 0; i < 20000; ++i) {
    const auto s = check::generateSample(spec, i);
    const auto mf = check::materialOf<float>(s);
    const auto mg = check::materialOf<G>(s);
    const auto lf = check::lightOf<float>(s);
    const auto lg = check::lightOf<G>(s);
    const auto asF = check::vec3Of<float>;
    const auto asG = check::vec3Of<G>;
    const auto svf = computeSceneVectors(asF(s.N), asF(s.V), asF(s.L), model);
    const auto svg = computeSceneVectors(asG(s.N), asG(s.V), asG(s.L), model);
    expectWithin(svf.NoH, svg.NoH, "NoH", i);
    expectWithin(svf.LoH, svg.LoH, "LoH", i);
    expectWithin(D_GGX(svf.NoH, mf.roughness, model), D_GGX(svg.NoH, mg.roughness, model), "D", i);
    expectWithin(G_Smith(svf.NoV, svf.NoL, mf.roughness, model),
                 G_Smith(svg.NoV, svg.NoL, mg.roughness, model), "G", i);
    const auto spf = specularBRDF(svf, mf, model);
    const auto spg = specularBRDF(svg, mg, model);
    const auto rf = shadePointLight(asF(s.P), asF(s.N), asF(s.V), mf, lf, model);
    const auto rg = shadePointLight(asG(s.P), asG(s.N), asG(s.V), mg, lg, model);
    for (int c = 0; c < 3; ++c) {
      expectWithin(spf[c], spg[c], "specular", i);
      expectWithin(rf[c], rg[c], "radiance", i);
    }
  }
  EXPECT_GT(checked, 100000);
}

// The bias bound holds on a conforming implementation: the CPU's correctly rounded fp32 evaluation
// of D, G and the specular lobe passes the bias statistic (check/term_stats.h) over 20000
// configurations, and the same values scaled by (1 + 1e-6), a constant 8 ULP off, fail it.
TEST(GlslFloat, BiasBoundsHoldForACpuFp32EvaluationAndCatchAScaledOne) {
  const BrdfModel model;
  const auto spec = check::defaultSweep();
  check::TermAccumulator D("D", {"D"}, true), spec_r("specular", {"r"}, true);
  check::TermAccumulator D_scaled("D scaled", {"D"}, true);
  const auto asF = check::vec3Of<float>;
  const auto asG = check::vec3Of<G>;
  for (int64_t i = 0; i < 20000; ++i) {
    const auto s = check::generateSample(spec, i);
    const auto mf = check::materialOf<float>(s);
    const auto mg = check::materialOf<G>(s);
    const auto svf = computeSceneVectors(asF(s.N), asF(s.V), asF(s.L), model);
    auto svg = computeSceneVectors(asG(s.N), asG(s.V), asG(s.L), model);
    // Each term on the float evaluation's own inputs, as validate does with the GPU's.
    svg.NoH = G(double(svf.NoH));
    svg.NoV = G(double(svf.NoV));
    svg.NoL = G(double(svf.NoL));
    svg.LoH = G(double(svf.LoH));
    const float d = D_GGX(svf.NoH, mf.roughness, model);
    const G dg = D_GGX(svg.NoH, mg.roughness, model);
    D.add(i, 0, d, dg);
    D_scaled.add(i, 0, static_cast<float>(double(d) * (1.0 + 1e-6)), dg);
    if (svf.NoL > 0.0f)
      spec_r.add(i, 0, specularBRDF(svf, mf, model).x, specularBRDF(svg, mg, model).x);
  }
  for (const auto* acc : {&D, &spec_r}) {
    const auto st = acc->finish();
    EXPECT_TRUE(st.bias.pass()) << st.term << ": mean " << st.bias.mean << ", threshold "
                                << st.bias.threshold;
  }
  const auto scaled = D_scaled.finish();
  EXPECT_EQ(scaled.failures, 0) << "each value of the scaled D is within its tolerance";
  EXPECT_FALSE(scaled.bias.pass())
      << "mean " << scaled.bias.mean << ", threshold " << scaled.bias.threshold;
}

// The bias is a part of the bound: never more.
TEST(GlslFloat, BiasIsAtMostTheBound) {
  const G a(0.1), b = G::withBound(0.7, 1e-7, 1e-8);
  for (const G x :
       {a + b, a * b, a / b, sqrt(b), inversesqrt(b), pow(b, G(5.0)), exp2(b), log2(b), max(a, b)})
    EXPECT_LE(x.bias, x.bound);
  EXPECT_EQ(G(0.04).bias, G(0.04).bound) << "a literal's rounding is the same on every input";
  EXPECT_EQ(G(0.5).bias, 0.0);
}

}  // namespace
}  // namespace pbrcheck::ref
