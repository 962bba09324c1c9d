// The reference around a shader's approximated terms (reference/deviations.h): with a term's
// deviation given, every function that evaluates that term uses model + deviation, so that the
// lobes built on an approximation are the lobes of the shader's own values of it; without one,
// nothing changes.
#include <gtest/gtest.h>

#include "reference/cook_torrance.h"
#include "reference/point_light.h"

namespace pbrcheck::ref {
namespace {

SceneVectors<double> vectors() {
  const Vec3<double> N{0.0, 0.0, 1.0}, V = normalize(Vec3<double>{0.3, 0.1, 0.9}),
                                       L = normalize(Vec3<double>{-0.4, 0.2, 0.8});
  return computeSceneVectors(N, V, L, BrdfModel{});
}

MatProps<double> material() {
  MatProps<double> m;
  m.color = {0.8, 0.5, 0.2};
  m.metalness = 0.3;
  m.roughness = 0.4;
  return m;
}

TEST(Deviations, EachTermIsTheModelPlusItsDeviation) {
  const auto sv = vectors();
  const BrdfModel exact;
  TermDeviations d;
  d.D = 0.01;
  d.V = -0.002;
  d.G = 0.003;
  d.F = {1e-3, 2e-3, 3e-3};
  d.attenuation = 0.5;
  BrdfModel around = exact;
  around.deviations = &d;
  const double r = material().roughness;
  EXPECT_DOUBLE_EQ(D_GGX(sv.NoH, r, around), D_GGX(sv.NoH, r, exact) + d.D);
  EXPECT_DOUBLE_EQ(V_Smith(sv.NoV, sv.NoL, r, around), V_Smith(sv.NoV, sv.NoL, r, exact) + d.V);
  EXPECT_DOUBLE_EQ(G_Smith(sv.NoV, sv.NoL, r, around), G_Smith(sv.NoV, sv.NoL, r, exact) + d.G);
  const Vec3<double> f0 = computeF0(material(), exact);
  EXPECT_DOUBLE_EQ(F_Model(sv.LoH, f0, around).y, F_Model(sv.LoH, f0, exact).y + d.F[1]);
  EXPECT_DOUBLE_EQ(pointLightAttenuation(2.0, 10.0, around),
                   pointLightAttenuation(2.0, 10.0, exact) + d.attenuation);
}

TEST(Deviations, TheSpecularLobeIsBuiltOnTheShadersOwnFresnelAndVisibility) {
  const auto sv = vectors();
  const auto mat = material();
  TermDeviations d;
  d.F = {0.01, -0.02, 0.005};
  d.V = 0.05;
  BrdfModel around;
  around.deviations = &d;
  const BrdfModel exact;
  const Vec3<double> F = F_Model(sv.LoH, computeF0(mat, exact), exact);
  const double D = D_GGX(sv.NoH, mat.roughness, exact);
  const double V = V_Smith(sv.NoV, sv.NoL, mat.roughness, exact) + d.V;
  const Vec3<double> fs = specularBRDF(sv, mat, around);
  EXPECT_DOUBLE_EQ(fs.x, (F.x + d.F[0]) * D * V);
  EXPECT_DOUBLE_EQ(fs.z, (F.z + d.F[2]) * D * V);
  // The Fresnel-weighted diffuse weighs by the shader's own F too.
  around.diffuse = DiffuseModel::kLambertFresnelWeighted;
  const Vec3<double> kd = computeDiffuseColor(mat);
  EXPECT_NEAR(diffuseBRDF(sv, mat, around).y, kd.y * (1.0 - (F.y + d.F[1])) / kPi, 1e-15);
}

TEST(Deviations, WithoutDeviationsTheModelIsUnchanged) {
  const auto sv = vectors();
  TermDeviations zero;
  BrdfModel around;
  around.deviations = &zero;
  const Vec3<double> a = specularBRDF(sv, material(), around), b = specularBRDF(sv, material(), {});
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
}

}  // namespace
}  // namespace pbrcheck::ref
