// The split-sum DFG integral (reference/dfg.h, reference/environment_integrals.h): the oracles of
// Karis 2013 and Filament, for both the shipped estimator and the converged quadrature.
#include <gtest/gtest.h>

#include <cmath>

#include "ibl/sample_sequence.h"
#include "reference/dfg.h"
#include "reference/environment_integrals.h"

namespace pbrcheck::ref {
namespace {

const BrdfModel kModel;
const DfgGeometry kGeometries[] = {DfgGeometry::kSmithSchlickIbl,
                                   DfgGeometry::kSmithGgxHeightCorrelated};

// At roughness 0, H = N, G = 1 and G_vis = 1: A = 1 - (1 - NoV)^5, B = (1 - NoV)^5 exactly, so
// A + B = 1 and DFG(1, 0) = (1, 0).
TEST(Dfg, SmoothSurfaceIsSchlicksFresnelExactly) {
  const auto seq = ibl::hammersleySequence(1024);
  for (auto g : kGeometries)
    for (double NoV : {0.01, 0.1, 0.37, 0.8, 1.0}) {
      const double Fc = std::pow(1.0 - NoV, 5.0);
      const auto est = integrateDFG(NoV, 0.0, seq, 1024, g, kModel);
      EXPECT_NEAR(est.x, 1.0 - Fc, 1e-12);
      EXPECT_NEAR(est.y, Fc, 1e-12);
      const auto quad = dfgQuadrature(NoV, 0.0, g, kModel);
      EXPECT_NEAR(quad.x, 1.0 - Fc, 1e-12);
      EXPECT_NEAR(quad.y, Fc, 1e-12);
    }
  const auto one = dfgQuadrature(1.0, 0.0, DfgGeometry::kSmithSchlickIbl, kModel);
  EXPECT_DOUBLE_EQ(one.x, 1.0);
  EXPECT_DOUBLE_EQ(one.y, 0.0);
}

// A + B is the directional albedo of a white metal, never above 1 (energy conservation).
TEST(Dfg, AlbedoNeverExceedsOne) {
  const auto seq = ibl::hammersleySequence(1024);
  for (auto g : kGeometries)
    for (int r = 0; r <= 10; ++r)
      for (double NoV : {0.02, 0.2, 0.5, 0.8, 1.0}) {
        const auto quad = dfgQuadrature(NoV, r / 10.0, g, kModel);
        EXPECT_LE(quad.x + quad.y, 1.0 + 1e-9) << r / 10.0 << " " << NoV;
        EXPECT_GE(quad.x, 0.0);
        EXPECT_GE(quad.y, 0.0);
        const auto est = integrateDFG(NoV, r / 10.0, seq, 1024, g, kModel);
        EXPECT_LE(est.x + est.y, 1.0 + 1e-2) << "1024 samples, roughness " << r / 10.0;
      }
}

// The quadrature converges: 8 and 16 panels agree to 2e-5, and the shipped estimator (1024
// Hammersley samples) is within a few 1e-3 of it away from grazing angles.
TEST(Dfg, QuadratureConvergesAndTheEstimatorApproachesIt) {
  const auto seq = ibl::hammersleySequence(1024);
  for (double r : {0.1, 0.4, 0.7, 1.0})
    for (double NoV : {0.1, 0.5, 0.9}) {
      const auto a = dfgQuadrature(NoV, r, DfgGeometry::kSmithSchlickIbl, kModel, 8);
      const auto b = dfgQuadrature(NoV, r, DfgGeometry::kSmithSchlickIbl, kModel, 16);
      EXPECT_NEAR(a.x, b.x, 2e-5);
      EXPECT_NEAR(a.y, b.y, 2e-5);
      const auto est = integrateDFG(NoV, r, seq, 1024, DfgGeometry::kSmithSchlickIbl, kModel);
      EXPECT_NEAR(est.x, b.x, 5e-3) << r << " " << NoV;
      EXPECT_NEAR(est.y, b.y, 5e-3) << r << " " << NoV;
    }
}

// An analytic point: at roughness 1 (D = 1 / pi) with k = 1/2 and V = N, G = 2 NoL / (1 + NoL)
// and the albedo A + B = int_0^1 mu / (1 + mu) dmu = 1 - ln 2.
TEST(Dfg, RoughSurfaceAtNormalIncidenceIsOneMinusLnTwo) {
  const auto q = dfgQuadrature(1.0, 1.0, DfgGeometry::kSmithSchlickIbl, kModel);
  EXPECT_NEAR(q.x + q.y, 1.0 - std::log(2.0), 2e-5);  // the quadrature's own error
}

// Karis 2014's mobile fit is a loose, independent cross-check: it gives about (0.994, 0.006) at
// roughness 0 and NoV = 1 (against the exact (1, 0)) and follows the table at low roughness, but
// it strays by up to 0.18 at high roughness: at (1, 1) it gives 0.452 where the integral is
// 1 - ln 2 = 0.307 (measured over a 6 x 6 grid: mean difference 0.062, largest 0.18).
TEST(Dfg, KarisMobileFitAgreesLoosely) {
  const auto fit = dfgKarisMobileFit(1.0, 0.0);
  EXPECT_NEAR(fit.x, 0.994, 2e-3);
  EXPECT_NEAR(fit.y, 0.006, 2e-3);
  double worst = 0.0, sum = 0.0, worst_smooth = 0.0;
  int n = 0;
  for (double r : {0.0, 0.2, 0.4, 0.6, 0.8, 1.0})
    for (double NoV : {0.05, 0.2, 0.4, 0.6, 0.8, 1.0}) {
      const auto q = dfgQuadrature(NoV, r, DfgGeometry::kSmithSchlickIbl, kModel);
      const auto f = dfgKarisMobileFit(NoV, r);
      const double d = std::max(std::abs(q.x - f.x), std::abs(q.y - f.y));
      worst = std::max(worst, d);
      if (r == 0.0) worst_smooth = std::max(worst_smooth, d);
      sum += d;
      ++n;
    }
  EXPECT_LT(worst_smooth, 0.04) << "at roughness 0";
  EXPECT_LT(sum / n, 0.07) << "mean difference";
  EXPECT_LT(worst, 0.2) << "largest difference";
}

}  // namespace
}  // namespace pbrcheck::ref
