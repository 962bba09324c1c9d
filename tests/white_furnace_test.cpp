// White furnace of the reference specular BRDF: a white metal (f0 = 1) under uniform unit
// radiance reflects its directional albedo E(v) = int f(l, v) NoL dl, which can never exceed 1
// (pbrt-v4 bsdfs_test.cpp's energy conservation; Filament.md 4.7.2).
#include <gtest/gtest.h>

#include <cmath>

#include "reference/cook_torrance.h"
#include "support/quadrature.h"

namespace pbrcheck::ref {
namespace {

// E(v) by deterministic quadrature over the half vector. The GGX inverse CDF
// cos^2 theta_h = (1 - u) / (1 + (alpha^2 - 1) u) maps (u, phi) to h with density D(h) NoH, so
//   E = int f NoL |dl/dh| dh = int_0^1 du int_0^pi dphi/pi  f NoL 4 VoH / (D NoH).
// For each u the inner integral runs only where l = reflect(-v, h) is above the horizon and
// VoH > 0, an interval [0, phi_max(u)] known in closed form, so the integrand is smooth on it.
// u = 1 - w^2 takes the square-root behaviour of cos theta_h at u -> 1 out; both integrals are
// composite Gauss-Legendre with `panels` panels of 16 points.
double directionalAlbedo(double NoV, double roughness, const BrdfModel& model, int panels) {
  MatProps<double> metal;
  metal.metalness = 1.0;
  metal.color = splat(1.0);
  metal.roughness = roughness;
  const double r = std::max(roughness, model.min_roughness);
  const double a2 = r * r * r * r;
  const double sin_v = std::sqrt(1.0 - NoV * NoV);
  const Vec3<double> N{0, 0, 1}, V{sin_v, 0.0, NoV};
  auto over_phi = [&](double w) {
    const double u = 1.0 - w * w;
    const double cos2 = (1.0 - u) / (1.0 + (a2 - 1.0) * u);
    const double cos_h = std::sqrt(cos2), sin_h = std::sqrt(std::max(0.0, 1.0 - cos2));
    // l.z > 0:  cos phi > NoV (1 - 2 cos_h^2) / (2 sin_v sin_h cos_h);
    // VoH > 0:  cos phi > -NoV cos_h / (sin_v sin_h).
    const double s = sin_v * sin_h;
    double c = -1.0;
    if (s > 0.0) {
      c = std::max(NoV * (1.0 - 2.0 * cos2) / (2.0 * s * cos_h), -NoV * cos_h / s);
    } else if (NoV * (2.0 * cos2 - 1.0) <= 0.0) {
      return 0.0;  // h and v both on the axis, l below the horizon
    }
    if (c >= 1.0) return 0.0;
    const double phi_max = std::acos(std::max(c, -1.0));
    return 2.0 * w *
           test::compositeGauss(
               [&](double phi) {
                 const Vec3<double> H{sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h};
                 const double VoH = dot(V, H);
                 const Vec3<double> L = H * (2.0 * VoH) - V;
                 const auto sv = computeSceneVectors(N, V, L, model);
                 const double f = specularBRDF(sv, metal, model).x;
                 return f * sv.NoL * 4.0 * VoH / (D_GGX(cos_h, roughness, model) * cos_h);
               },
               0.0, phi_max, panels) /
           kPi;
  };
  return test::compositeGauss(over_phi, 0.0, 1.0, 2 * panels);
}

class WhiteFurnace : public ::testing::TestWithParam<GeometryModel> {};

TEST_P(WhiteFurnace, DirectionalAlbedoAtMostOne) {
  BrdfModel model;
  model.geometry = GetParam();
  for (double roughness : {0.0, 0.1, 0.25, 0.5, 0.75, 1.0})
    for (double NoV : {0.02, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0}) {
      // The quadrature's error is estimated from two tolerances; E may exceed 1 by no more.
      const double coarse = directionalAlbedo(NoV, roughness, model, 8);
      const double fine = directionalAlbedo(NoV, roughness, model, 16);
      const double error = std::abs(fine - coarse);
      SCOPED_TRACE(::testing::Message() << name(model.geometry) << " roughness " << roughness
                                        << " NoV " << NoV << ": E = " << fine << " +- " << error);
      EXPECT_LT(error, 1e-4) << "quadrature not converged";
      EXPECT_LE(fine, 1.0 + error);
      EXPECT_GT(fine, 0.0);
    }
}

INSTANTIATE_TEST_SUITE_P(Geometry, WhiteFurnace,
                         ::testing::Values(GeometryModel::kSmithSchlickDirect,
                                           GeometryModel::kSmithSchlickIbl,
                                           GeometryModel::kSmithGgxHeightCorrelated),
                         [](const auto& p) {
                           std::string n(name(p.param));
                           for (auto& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

// Single scattering loses energy as roughness grows (the white furnace of Filament.md 4.7.2):
// smooth metals reflect almost all of it, rough ones visibly less.
TEST(WhiteFurnaceEnergyLoss, GrowsWithRoughness) {
  BrdfModel model;
  model.geometry = GeometryModel::kSmithGgxHeightCorrelated;
  const double smooth = directionalAlbedo(1.0, 0.1, model, 16);
  const double rough = directionalAlbedo(1.0, 1.0, model, 16);
  EXPECT_GT(smooth, 0.99);
  EXPECT_LT(rough, 0.95);
  EXPECT_LT(rough, smooth);
}

}  // namespace
}  // namespace pbrcheck::ref
