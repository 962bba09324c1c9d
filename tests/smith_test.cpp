// Properties of the reference Smith geometry terms G_Smith (reference/smith.h).
#include <gtest/gtest.h>

#include <cmath>

#include "reference/cook_torrance.h"
#include "reference/glsl_float.h"
#include "reference/scene_vectors.h"
#include "reference/smith.h"

namespace pbrcheck::ref {
namespace {

const GeometryModel kModels[] = {GeometryModel::kSmithSchlickDirect,
                                 GeometryModel::kSmithSchlickIbl,
                                 GeometryModel::kSmithGgxHeightCorrelated};

BrdfModel with(GeometryModel g) {
  BrdfModel m;
  m.geometry = g;
  return m;
}

// G is a fraction of microfacets: within [0, 1] over a dense grid of (NoV, NoL, roughness), and
// 0 for a light on the horizon.
TEST(Smith, GeometryTermIsAFraction) {
  for (auto g : kModels) {
    const BrdfModel m = with(g);
    for (int r = 0; r <= 20; ++r)
      for (int v = 0; v <= 40; ++v)
        for (int l = 0; l <= 40; ++l) {
          const double NoV = std::max(v / 40.0, 1e-4), NoL = l / 40.0;
          const double G = G_Smith(NoV, NoL, r / 20.0, m);
          ASSERT_GE(G, 0.0) << name(g);
          ASSERT_LE(G, 1.0 + 1e-15) << name(g) << " NoV " << NoV << " NoL " << NoL;
        }
    EXPECT_EQ(G_Smith(0.5, 0.0, 0.5, m), 0.0) << name(g) << ": a light on the horizon is shadowed";
  }
}

// Smith's G is symmetric in V and L (the reciprocity of the BRDF needs it).
TEST(Smith, SymmetricInViewAndLight) {
  for (auto g : kModels)
    for (double r : {0.1, 0.5, 0.9})
      for (double a : {0.05, 0.3, 0.8})
        for (double b : {0.01, 0.5, 1.0})
          EXPECT_NEAR(G_Smith(a, b, r, with(g)), G_Smith(b, a, r, with(g)), 1e-15) << name(g);
}

// The height-correlated form equals 1 / (1 + Lambda(v) + Lambda(l)) with GGX's
// Lambda(theta) = (-1 + sqrt(1 + alpha^2 tan^2 theta)) / 2 (Heitz 2014 eqs. 72 and 99): an
// independent formula for the same function.
TEST(Smith, HeightCorrelatedMatchesHeitzLambda) {
  auto lambda = [](double cos_theta, double alpha) {
    const double tan2 = (1.0 - cos_theta * cos_theta) / (cos_theta * cos_theta);
    return (-1.0 + std::sqrt(1.0 + alpha * alpha * tan2)) / 2.0;
  };
  const BrdfModel m = with(GeometryModel::kSmithGgxHeightCorrelated);
  for (double r : {0.05, 0.2, 0.5, 0.8, 1.0})
    for (double NoV : {0.01, 0.2, 0.6, 1.0})
      for (double NoL : {0.03, 0.4, 0.9, 1.0}) {
        const double alpha = r * r;
        const double heitz = 1.0 / (1.0 + lambda(NoV, alpha) + lambda(NoL, alpha));
        EXPECT_NEAR(G_Smith(NoV, NoL, r, m), heitz, 1e-13);
      }
}

BrdfModel withGeometry(GeometryModel g, double min_roughness = 0.0) {
  BrdfModel m;
  m.geometry = g;
  m.min_roughness = min_roughness;
  return m;
}

// Karis 2013's k for the two uses: (r + 1)^2 / 8 for analytic lights, r^2 / 2 for IBL; the
// roughness clamped inside, as the GLSL twin does.
TEST(Smith, SchlickKRemap) {
  EXPECT_DOUBLE_EQ(schlickK(0.0, withGeometry(GeometryModel::kSmithSchlickDirect)), 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(schlickK(1.0, withGeometry(GeometryModel::kSmithSchlickDirect)), 0.5);
  EXPECT_DOUBLE_EQ(schlickK(0.6, withGeometry(GeometryModel::kSmithSchlickIbl)), 0.18);
  EXPECT_DOUBLE_EQ(schlickK(0.0, withGeometry(GeometryModel::kSmithSchlickIbl, 0.045)),
                   0.045 * 0.045 / 2.0);
}

// Karis 2013: with k = alpha / 2 Schlick's G1 "matches Smith for alpha = 1": there GGX's exact
// G1 = 2 / (1 + sqrt(1 + tan^2)) = 2 NoX / (1 + NoX), which is Schlick's form with k = 1/2.
TEST(Smith, SchlickIblMatchesExactGgxAtAlphaOne) {
  const BrdfModel m;
  for (double NoX : {0.01, 0.1, 0.5, 0.9, 1.0}) {
    const double tan2 = (1.0 - NoX * NoX) / (NoX * NoX);
    const double exact = 2.0 / (1.0 + std::sqrt(1.0 + tan2));
    EXPECT_NEAR(G_SchlickGGX(NoX, schlickK(1.0, withGeometry(GeometryModel::kSmithSchlickIbl)), m),
                exact, 1e-15);
  }
}

// V = G / (4 NoL NoV) in its cancelled form is the visibility: equal to G / (4 NoL NoV) wherever
// that is defined, for every model.
TEST(Smith, VisibilityIsGOverFourNoLNoV) {
  for (auto g : kModels) {
    const BrdfModel m = with(g);
    for (double r : {0.045, 0.3, 0.7, 1.0})
      for (double NoV : {1e-3, 0.2, 0.9})
        for (double NoL : {1e-3, 0.5, 1.0})
          EXPECT_NEAR(V_Smith(NoV, NoL, r, m), G_Smith(NoV, NoL, r, m) / (4.0 * NoL * NoV),
                      1e-12 * V_Smith(NoV, NoL, r, m));
  }
}

// The reference is right at the limit NoV -> 0 (docs/TOLERANCES.md, "Limits"): with --min-nov 0
// the specular lobe at NoV = 0 is the model's finite, non-zero limit, which the G form's 0 / 0
// lost; and the lobe at NoV = eps approaches it continuously, |f(eps) - f(0)| <= C eps with C
// of the order of 1 / alpha (the height-correlated V's slope), so that --min-nov 0 and
// --min-nov 1e-6 differ by O(1e-6 / alpha), not by the whole lobe.
TEST(Smith, SpecularLobeIsContinuousAtGrazingView) {
  for (auto g : kModels) {
    BrdfModel m = with(g);
    m.min_NoV = 0.0;
    MatProps<double> mat;
    mat.metalness = 1.0;
    for (double r : {0.045, 0.5, 1.0}) {
      mat.roughness = r;
      SceneVectors<double> sv{};
      sv.NoL = 0.6;
      sv.NoH = 0.8;
      sv.LoH = 0.5;
      sv.NoV = 0.0;
      const double f0 = specularBRDF(sv, mat, m).x;
      ASSERT_TRUE(std::isfinite(f0) && f0 > 0.0) << name(g) << " r " << r << ": " << f0;
      for (double eps : {1e-3, 1e-6, 1e-9}) {
        sv.NoV = eps;
        const double rel = std::abs(specularBRDF(sv, mat, m).x - f0) / f0;
        EXPECT_LE(rel, eps * (2.0 / (r * r) + 10.0)) << name(g) << " r " << r << " NoV " << eps;
      }
    }
  }
}

// The lobe in the visibility form F (D V), the form whose value at NoV = 0 is the limit (the G
// form's division by 4 NoL NoV has no finite bound once NoV's interval reaches 0).
template <class T>
T visibilityFormLobe(const SceneVectors<T>& sv, const MatProps<T>& mat, const BrdfModel& m) {
  const T F = F_Model(sv.LoH, computeF0(mat, m), m).x;
  return F * (D_GGX(sv.NoH, mat.roughness, m) * V_Smith(sv.NoV, sv.NoL, mat.roughness, m));
}

// docs/TOLERANCES.md, "Limits": the reference at --min-nov 0 agrees with the reference at
// --min-nov 1e-6 to within the latter's tolerance, |f_0 - f_1e-6| <= 2 bound + FLT_MIN, when the
// clamp is counted as what it is, an error of at most 1e-6 in NoV. Without that allowance the
// clamp is a change of the model that the fp32 tolerance alone sees (at alpha ~ 0.002 the lobe
// moves by ~1e-3 relative), so a shader clamping at 1e-6 is not mistaken for the limit.
TEST(Smith, GrazingLimitAgreesWithTheClampedReferenceWithinTheClampsTolerance) {
  constexpr double kClamp = 1e-6;
  int beyond_fp32_alone = 0, checked = 0;
  for (auto g : kModels) {
    BrdfModel limit = with(g), clamped = with(g);
    limit.min_NoV = 0.0;
    clamped.min_NoV = kClamp;
    for (double r : {0.045, 0.2, 0.5, 1.0})
      for (double NoV : {0.0, 1e-9, 1e-7, 5e-7, 9.9e-7, 1e-6, 2e-6})
        for (double theta_l : {0.1, 0.7, 1.2, 1.55}) {
          const Vec3<double> N{0.0, 0.0, 1.0}, V{std::sqrt(1.0 - NoV * NoV), 0.0, NoV};
          const Vec3<double> L{-std::sin(theta_l) * 0.8, std::sin(theta_l) * 0.6,
                               std::cos(theta_l)};
          MatProps<double> mat;
          mat.metalness = 0.5;
          mat.roughness = r;
          const double f0 = visibilityFormLobe(computeSceneVectors(N, V, L, limit), mat, limit);

          const auto in = [](const Vec3<double>& v) { return Vec3<GlslFloat>{v.x, v.y, v.z}; };
          SceneVectors<GlslFloat> sv = computeSceneVectors(in(N), in(V), in(L), clamped);
          MatProps<GlslFloat> gmat;
          gmat.metalness = 0.5;
          gmat.roughness = r;
          const GlslFloat plain = visibilityFormLobe(sv, gmat, clamped);
          sv.NoV = GlslFloat::withBound(sv.NoV.value, sv.NoV.bound + kClamp);
          const GlslFloat f = visibilityFormLobe(sv, gmat, clamped);
          // The reference's lobe is this one (its other form agrees wherever it is defined).
          ASSERT_NEAR(specularBRDF(computeSceneVectors(N, V, L, limit), mat, limit).x, f0,
                      1e-12 * f0);

          ASSERT_TRUE(std::isfinite(f.bound)) << name(g) << " r " << r << " NoV " << NoV;
          EXPECT_LE(std::abs(f0 - f.value), 2.0 * f.bound + kFltMin)
              << name(g) << " r " << r << " NoV " << NoV << " theta_l " << theta_l;
          if (std::abs(f0 - plain.value) > 2.0 * plain.bound + kFltMin) ++beyond_fp32_alone;
          ++checked;
        }
  }
  // The clamp is visible to the fp32 tolerance alone on some grazing configurations.
  EXPECT_GT(beyond_fp32_alone, 0) << "of " << checked;
}

}  // namespace
}  // namespace pbrcheck::ref
