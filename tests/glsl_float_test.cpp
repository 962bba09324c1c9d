// GlslFloat's bounds (reference/glsl_float.h): that they bound a real fp32 evaluation.
#include <gtest/gtest.h>

#include <cmath>

#include "check/sweep.h"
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
    auto asF = [](const glm::vec4& v) { return Vec3<float>{v.x, v.y, v.z}; };
    auto asG = [](const glm::vec4& v) { return fromFloat<G>(glm::vec3(v)); };
    MatProps<float> mf;
    MatProps<G> mg;
    mf.roughness = s.color_roughness.w;
    mg.roughness = G(s.color_roughness.w);
    mf.metalness = s.material.x;
    mg.metalness = G(s.material.x);
    mf.color = asF(s.color_roughness);
    mg.color = asG(s.color_roughness);
    PointLight<float> lf;
    PointLight<G> lg;
    lf.position = asF(s.light_position_range);
    lg.position = asG(s.light_position_range);
    lf.range = s.light_position_range.w;
    lg.range = G(s.light_position_range.w);
    lf.color = asF(s.light_color_intensity);
    lg.color = asG(s.light_color_intensity);
    lf.intensity = s.light_color_intensity.w;
    lg.intensity = G(s.light_color_intensity.w);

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

}  // namespace
}  // namespace pbrcheck::ref
