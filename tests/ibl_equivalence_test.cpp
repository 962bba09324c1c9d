// The IBL bake and its shading-time lookups against the reference (check/ibl_check.h), and
// properties of the bake itself: the furnace stays 1, roughness 0 is the source, blur grows.
#include <gtest/gtest.h>

#include "check/ibl_check.h"
#include "check/ibl_stage.h"
#include "check/sweep.h"
#include "ibl/bake.h"
#include "ibl/environments.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

class IblEquivalence : public test::GpuSuite, public ::testing::WithParamInterface<std::string> {};

TEST_P(IblEquivalence, EveryStageAndLookupPasses) {
  const Image env = ibl::loadEnvironment(GetParam());
  ibl::Baker baker(IblStageOptions::smallBake());
  const ibl::BakeResult bake = baker.bake(env);
  IblLookupKernel lookups;
  const auto samples = generateSamples(defaultSweep(), 0, 20000);
  for (bool energy : {false, true}) {
    const auto b = compareBake(bake, {});
    const auto l =
        compareLookups(samples, lookups.run(samples, bake, baker, energy), bake, energy, {});
    for (const auto* rows : {&b.rows, &l})
      for (const auto& row : *rows) {
        EXPECT_TRUE(row.stats.pass())
            << row.stats.term << ": " << row.stats.failures << " failures, worst at " << row.where;
        EXPECT_EQ(row.stats.gpu_nan + row.stats.gpu_inf, 0) << row.stats.term;
        EXPECT_LT(row.stats.unbounded, row.stats.values / 100 + 3) << row.stats.term;
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Builtins, IblEquivalence,
                         ::testing::Values("builtin:sky", "builtin:studio", "builtin:gradient"),
                         [](const auto& p) { return p.param.substr(8); });

using IblBake = test::GpuSuite;

// Under uniform radiance every prefiltered level and the irradiance (E / pi) are 1.
TEST_F(IblBake, WhiteFurnaceStaysOne) {
  ibl::Baker baker(IblStageOptions::smallBake());
  const auto bake = baker.bake(ibl::builtinEnvironment("white", 256, 128));
  const auto& L = bake.layout;
  for (int level = 0; level < L.prefiltered.levels; ++level)
    for (int f = 0; f < 6; ++f)
      for (int j = -1; j <= L.prefiltered.levelSize(level); ++j)
        for (int i = -1; i <= L.prefiltered.levelSize(level); ++i)
          ASSERT_NEAR(bake.env[static_cast<size_t>(L.prefiltered.index(level, f, i, j))].x, 1.0f,
                      2e-6f)
              << "level " << level;
  for (int f = 0; f < 6; ++f)
    for (int i = 0; i < L.irradiance.size; ++i)
      EXPECT_NEAR(bake.env[static_cast<size_t>(L.irradiance.index(0, f, i, i))].y, 1.0f, 1e-3f)
          << "the texel-centre quadrature of a 16^2 source (irradiance_test: below 0.4 / n^2)";
}

// Roughness 0 reads level 0 exactly: it is the source's level 0, bit for bit, and a lookup at
// roughness 0 has lod 0.
TEST_F(IblBake, RoughnessZeroIsTheSourceItself) {
  ibl::Baker baker(IblStageOptions::smallBake());
  const auto bake = baker.bake(ibl::builtinEnvironment("sky", 256, 128));
  const auto& L = bake.layout;
  const int64_t n = L.source.levelOffset(1) - L.source.levelOffset(0);
  for (int64_t k = 0; k < n; ++k)
    ASSERT_EQ(
        std::memcmp(&bake.env[static_cast<size_t>(L.source.offset + k)],
                    &bake.env[static_cast<size_t>(L.prefiltered.offset + k)], sizeof(glm::vec4)),
        0);
  EXPECT_EQ(bake.params.levelRoughness(0), 0.0);
  EXPECT_EQ(ref::roughnessToLod(0.0, bake.params.levels, bake.params.lod_mapping), 0.0);
}

// Blur grows with the level: the sun's peak falls and the darkest texel rises, level by level.
TEST_F(IblBake, BlurGrowsWithLevel) {
  for (auto mapping : {ref::LodMapping::kLinear, ref::LodMapping::kFilament}) {
    auto params = IblStageOptions::smallBake();
    params.lod_mapping = mapping;
    ibl::Baker baker(params);
    const auto bake = baker.bake(ibl::builtinEnvironment("sky", 512, 256));
    const auto& L = bake.layout;
    double last_max = 1e30, last_min = 0.0;
    for (int level = 0; level < L.prefiltered.levels; ++level) {
      double mx = 0.0, mn = 1e30;
      for (int f = 0; f < 6; ++f)
        for (int j = 0; j < L.prefiltered.levelSize(level); ++j)
          for (int i = 0; i < L.prefiltered.levelSize(level); ++i) {
            const double v = bake.env[static_cast<size_t>(L.prefiltered.index(level, f, i, j))].y;
            mx = std::max(mx, v);
            mn = std::min(mn, v);
          }
      EXPECT_LT(mx, last_max) << "level " << level;
      EXPECT_GT(mn, last_min) << "level " << level;
      last_max = mx;
      last_min = mn;
    }
  }
}

// Each level's roughness is the inverse of the runtime lod mapping at that level.
TEST(IblLevels, RoughnessOfEachLevelInvertsTheLodMapping) {
  for (auto mapping : {ref::LodMapping::kLinear, ref::LodMapping::kFilament}) {
    ibl::BakeParams p;
    p.lod_mapping = mapping;
    for (int level = 0; level < p.levels; ++level)
      EXPECT_NEAR(ref::roughnessToLod(p.levelRoughness(level), p.levels, mapping), level, 1e-12);
  }
  ibl::BakeParams filament;
  filament.lod_mapping = ref::LodMapping::kFilament;
  EXPECT_NEAR(filament.levelRoughness(1), 0.134, 1e-3);  // Filament's cmgen: 0, .134, .293, .5, 1
  EXPECT_NEAR(filament.levelRoughness(2), 0.293, 1e-3);
}

}  // namespace
}  // namespace pbrcheck::check
