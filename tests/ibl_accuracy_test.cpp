// Accuracy of the shipped bake against ground truth (check/ibl_accuracy.h): within the regression
// thresholds of ibl/accuracy_thresholds.json, and the ground truth consistent with itself.
#include <gtest/gtest.h>

#include "check/ibl_accuracy.h"
#include "check/ibl_check.h"
#include "check/ibl_stage.h"
#include "ibl/environments.h"
#include "reference/environment_integrals.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

using IblAccuracy = test::GpuSuite;

// The default bake of the sun sky (the hard case) meets every threshold.
TEST_F(IblAccuracy, DefaultBakeOfTheSunSkyMeetsTheThresholds) {
  const Image env = ibl::builtinEnvironment("sky", 1024, 512);
  ibl::Baker baker(ibl::BakeParams{});
  const auto a = measureBake(baker.bake(env), env, "builtin:sky", {});
  const auto t = loadAccuracyThresholds();
  EXPECT_LE(a.dfg.max, t.dfg_max_abs);
  for (const auto& l : a.prefiltered) EXPECT_LE(l.relative.rms, t.prefiltered_rms_rel) << l.level;
  EXPECT_LE(a.irradiance.rms, t.irradiance_rms_rel);
  EXPECT_LE(a.irradiance.max, t.irradiance_max_rel);
  EXPECT_GT(a.irradiance_sh.max, a.irradiance.max) << "3 SH bands cannot hold a sun";
}

// On a smooth environment the bake is far more accurate: no sun to leak through coarse mips.
TEST_F(IblAccuracy, SmoothEnvironmentIsAccurate) {
  const Image env = ibl::builtinEnvironment("gradient", 1024, 512);
  ibl::Baker baker(ibl::BakeParams{});
  const auto a = measureBake(baker.bake(env), env, "builtin:gradient", {});
  for (const auto& l : a.prefiltered) EXPECT_LT(l.relative.rms, 1e-2) << l.level;
  EXPECT_LT(a.irradiance.max, 2e-4);
}

// Under uniform radiance the split sum is exact: what remains is the truth's own quadrature.
TEST(SplitSum, ExactInTheFurnaceUpToTheQuadrature) {
  const auto s = measureSplitSum(ibl::builtinEnvironment("white", 1024, 512), "white",
                                 ref::DfgGeometry::kSmithSchlickIbl, {});
  for (const auto& e : s)
    EXPECT_LT(std::abs(e.relative_error), 0.02) << e.roughness << " " << e.NoV;
}

// With energy compensation a white metal in the white furnace reflects exactly what it receives;
// without it, the GPU returns the single-scattering albedo E(mu) of the quadrature.
TEST_F(IblAccuracy, FurnaceCompensationRestoresOne) {
  ibl::Baker baker(IblStageOptions::smallBake());
  const auto white = baker.bake(ibl::builtinEnvironment("white", 256, 128));
  IblLookupKernel kernel;
  const auto t = loadAccuracyThresholds();
  for (const auto& f : measureFurnace(kernel, baker, white, {})) {
    EXPECT_NEAR(f.gpu_compensated, 1.0, t.furnace_compensated_max_dev);
    EXPECT_NEAR(f.gpu_single, f.albedo, t.furnace_single_max_abs) << f.roughness << " " << f.NoV;
    EXPECT_LE(f.albedo, 1.0 + 1e-9);
  }
}

}  // namespace
}  // namespace pbrcheck::check
