// The BRDF equivalence check on the shipped shader (brdf/brdf.glsl) over the default sweep:
// llvmpipe on a machine without a GPU.
#include <gtest/gtest.h>

#include "check/brdf_check.h"
#include "check/sweep.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

using BrdfEquivalence = test::GpuSuite;

TEST_F(BrdfEquivalence, ShippedShaderPassesEveryTermOnTheDefaultSweep) {
  const SweepSpec sweep = defaultSweep();
  ASSERT_GE(sweep.count, 100000) << "the issue asks for at least 1e5 configurations a term";
  BrdfKernel kernel(shippedBrdf());
  const std::vector<Row> rows = checkBrdf(kernel, sweep, {});
  ASSERT_EQ(rows.size(), brdfTerms().size() + 1) << "the shipped shader defines every row";
  for (const auto& row : rows) {
    const TermStats& t = row.stats;
    SCOPED_TRACE(t.term);
    EXPECT_TRUE(t.pass()) << t.failures << " values beyond tolerance, worst ratio "
                          << t.max_bound_ratio;
    EXPECT_EQ(t.gpu_nan + t.gpu_inf, 0);
    EXPECT_EQ(t.ref_nan + t.ref_inf, 0) << "the shipped model is finite everywhere";
    EXPECT_GT(t.samples, 0);
    // Where the bound exists, the GPU uses at most its tolerance; the sweep leaves few values
    // unbounded (a light within float error of the horizon, in the end-to-end radiance only).
    EXPECT_LT(t.unbounded, t.values / 10);
  }
  StageResult stage;
  stage.rows = rows;
  // Every configuration is checked by the terms or, where the model is undefined, by the
  // robustness row (the sweep's special configurations: V = -L, a mirror at roughness 0, ...).
  const int64_t singular = stage.row("robustness")->stats.samples;
  EXPECT_GT(singular, 0);
  EXPECT_LT(singular, sweep.count / 50);
  EXPECT_EQ(stage.row("D_GGX")->stats.samples + singular, sweep.count);
  EXPECT_TRUE(stage.pass());
  EXPECT_TRUE(context().takeDebugMessages().size() < 1000);
}

// The same inputs give the same numbers: two runs agree to the bit.
TEST_F(BrdfEquivalence, Deterministic) {
  SweepSpec sweep = defaultSweep();
  sweep.count = 20000;
  BrdfKernel kernel(shippedBrdf());
  const auto a = checkBrdf(kernel, sweep, {}, 4096);
  const auto b = checkBrdf(kernel, sweep, {}, 20000);  // other batches, same statistics
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].stats.max_relative, b[i].stats.max_relative);
    EXPECT_EQ(a[i].stats.p99_relative, b[i].stats.p99_relative);
    EXPECT_EQ(a[i].stats.max_bound_ratio, b[i].stats.max_bound_ratio);
    EXPECT_EQ(a[i].stats.worst.sample, b[i].stats.worst.sample);
    EXPECT_EQ(a[i].where, b[i].where);
  }
}

// A shader that claims another model passes against that model and fails against the default.
TEST_F(BrdfEquivalence, UserShaderIsCheckedAgainstTheModelItClaims) {
  SweepSpec sweep = defaultSweep();
  sweep.count = 20000;
  BrdfKernel kernel(
      userBrdf(std::string(PBRCHECK_SOURCE_DIR) + "/tests/data/brdf/filament_style.glsl"));
  ref::BrdfModel correlated;
  correlated.geometry = ref::GeometryModel::kSmithGgxHeightCorrelated;
  StageResult correlated_result, default_result;
  correlated_result.rows = checkBrdf(kernel, sweep, correlated);
  default_result.rows = checkBrdf(kernel, sweep, {});
  EXPECT_TRUE(correlated_result.pass());
  EXPECT_FALSE(default_result.pass());
  EXPECT_FALSE(default_result.row("G_Smith")->pass());
  EXPECT_EQ(default_result.row("F_Schlick(f90)"), nullptr)
      << "an optional row is left out where the shader does not define it";
}

TEST(BrdfEntryPoints, MissingOnesAreNamed) {
  const auto missing = missingEntryPoints(
      "float D_GGX(float NoH, float r) { return 1.0; }\n"
      "// vec3 F_Schlick(float LoH, vec3 f0) in a comment\n");
  EXPECT_EQ(missing.size(), brdfEntryPoints().size() - 1);
  bool f_missing = false;
  for (const auto& m : missing) f_missing = f_missing || m.find("F_Schlick") != std::string::npos;
  EXPECT_TRUE(f_missing) << "a prototype in a comment does not count";
}

}  // namespace
}  // namespace pbrcheck::check
