// Helmholtz reciprocity of the reference BRDF: f(l, v) = f(v, l) (reference/cook_torrance.h).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference/cook_torrance.h"

namespace pbrcheck::ref {
namespace {

Vec3<double> hemisphere(double u1, double u2) {
  const double z = 1e-3 + (1.0 - 1e-3) * u1;  // above the clamps of NoL and NoV
  const double r = std::sqrt(1.0 - z * z), phi = 2.0 * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Vec3<double> f(const Vec3<double>& N, const Vec3<double>& V, const Vec3<double>& L,
               const MatProps<double>& mat, const BrdfModel& model) {
  const auto sv = computeSceneVectors(N, V, L, model);
  return diffuseBRDF(sv, mat, model) + specularBRDF(sv, mat, model);
}

// For every geometry and diffuse model, over random directions and materials.
TEST(Reciprocity, BrdfIsSymmetricInLightAndView) {
  std::mt19937_64 rng(7);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  const Vec3<double> N{0.0, 0.0, 1.0};
  for (auto g : {GeometryModel::kSmithSchlickDirect, GeometryModel::kSmithSchlickIbl,
                 GeometryModel::kSmithGgxHeightCorrelated})
    for (auto d : {DiffuseModel::kLambert, DiffuseModel::kLambertFresnelWeighted,
                   DiffuseModel::kBurley, DiffuseModel::kBurleyAlpha}) {
      BrdfModel model;
      model.geometry = g;
      model.diffuse = d;
      for (int i = 0; i < 20000; ++i) {
        MatProps<double> mat;
        mat.roughness = u();
        mat.metalness = u();
        mat.color = {u(), u(), u()};
        const auto V = hemisphere(u(), u()), L = hemisphere(u(), u());
        const auto a = f(N, V, L, mat, model), b = f(N, L, V, mat, model);
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(a[c], b[c], 1e-12 * std::abs(a[c]))
              << name(g) << ", " << name(d) << ", sample " << i;
      }
    }
}

}  // namespace
}  // namespace pbrcheck::ref
