// The IBL checks prove they catch bugs: each seeded bug of ibl/mutants.json fails them.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "check/ibl_check.h"
#include "check/ibl_stage.h"
#include "check/sweep.h"
#include "ibl/environments.h"
#include "io/files.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

const MutantSet& iblMutants() {
  static const MutantSet set = loadMutants(shippedIblMutantsFile());
  return set;
}

TEST(IblMutantSet, EachMutantAppliesExactlyOnce) {
  EXPECT_GE(iblMutants().mutants.size(), 7u);
  for (const auto& m : iblMutants().mutants) EXPECT_NO_THROW(mutantOverride(m)) << m.id;
}

class IblMutant : public test::GpuSuite, public ::testing::WithParamInterface<size_t> {
 protected:
  static IblReferenceCache& cache() {
    static IblReferenceCache c;
    return c;
  }
};

TEST_P(IblMutant, IsCaught) {
  static const Image env = ibl::loadEnvironment("builtin:sky");
  static const auto samples = generateSamples(defaultSweep(), 0, 20000);
  const auto& m = iblMutants().mutants.at(GetParam());
  const auto out = runIblMutant(m, env, IblStageOptions::smallBake(), samples, cache(), {});
  EXPECT_TRUE(out.compiled) << out.compile_log;
  EXPECT_TRUE(out.caught) << m.id << " (" << m.description << ") survived";
  EXPECT_GT(out.max_bound_ratio, 10.0) << m.id << " is caught only narrowly";
}

const Mutant& mutantNamed(const std::string& id) {
  for (const auto& m : iblMutants().mutants)
    if (m.id == id) return m;
  throw std::runtime_error("no IBL mutant " + id);
}

void expectSameOutcome(const MutantOutcome& a, const MutantOutcome& b) {
  EXPECT_EQ(a.caught, b.caught);
  EXPECT_EQ(a.caught_by, b.caught_by);
  EXPECT_EQ(a.failures, b.failures);
  EXPECT_EQ(a.max_bound_ratio, b.max_bound_ratio);
  EXPECT_EQ(a.max_bias_ratio, b.max_bias_ratio);
}

class IblBakeReuse : public test::GpuSuite {};

// A mutant of the lookups alone bakes the same input with the checked kernels' sources, so it may
// take their bake; a mutant of a file a bake kernel includes, other parameters or another input
// (one texel's blue) may not.
TEST_F(IblBakeReuse, OnlyTheSameKernelsParametersAndInputTakeTheCheckedBake) {
  const Image env = ibl::loadEnvironment("builtin:sky");
  const ibl::BakeParams p = IblStageOptions::smallBake();
  const ibl::KeyedBake checked{ibl::bakeKey(p), ibl::Baker(p).bake(env)};
  auto takes = [&](const gpu::IncludeOptions& overrides, const ibl::BakeParams& params,
                   const Image& input) {
    return ibl::isBakeOf(checked, ibl::bakeKey(params, overrides), input);
  };
  EXPECT_TRUE(takes({}, p, env));
  EXPECT_TRUE(takes(mutantOverride(mutantNamed("lut-axes-swapped")), p, env));
  EXPECT_TRUE(takes(mutantOverride(mutantNamed("irradiance-at-R")), p, env));
  EXPECT_FALSE(takes(mutantOverride(mutantNamed("prefilter-without-NoL")), p, env));
  EXPECT_FALSE(takes(mutantOverride(mutantNamed("direct-k-in-lut")), p, env));
  ibl::BakeParams larger = p;
  larger.size *= 2;
  EXPECT_FALSE(takes({}, larger, env));
  Image other = env;
  other.pixels[other.pixels.size() - 1] += 1.0f;  // the last texel's blue
  EXPECT_FALSE(takes({}, p, other));
}

// Taking the checked bake decides a mutant exactly as baking it again does; and the bake is taken
// (a cached bake with a corrupted DFG table changes the outcome).
TEST_F(IblBakeReuse, AMutantThatTakesTheCheckedBakeHasTheOutcomeOfBakingItself) {
  const Image env = ibl::loadEnvironment("builtin:sky");
  const auto samples = generateSamples(defaultSweep(), 0, 20000);
  const ibl::BakeParams p = IblStageOptions::smallBake();
  const Mutant& m = mutantNamed("irradiance-at-R");
  IblReferenceCache baking;
  const MutantOutcome baked = runIblMutant(m, env, p, samples, baking, {});
  IblReferenceCache taking;
  taking.bake = std::make_shared<const ibl::KeyedBake>(
      ibl::KeyedBake{ibl::bakeKey(p), ibl::Baker(p).bake(env)});
  const MutantOutcome taken = runIblMutant(m, env, p, samples, taking, {});
  EXPECT_TRUE(taken.caught);
  expectSameOutcome(baked, taken);

  auto bad = std::make_shared<ibl::KeyedBake>(*taking.bake);
  const auto& L = bad->result.layout;
  for (int64_t k = 0; k < int64_t{L.dfg.width} * L.dfg.height; ++k)
    bad->result.env[static_cast<size_t>(L.dfg.offset + k)] = glm::vec4(0.0f);
  IblReferenceCache corrupted;
  corrupted.bake = bad;
  const MutantOutcome from_corrupted = runIblMutant(m, env, p, samples, corrupted, {});
  EXPECT_NE(from_corrupted.failures, baked.failures);
}

INSTANTIATE_TEST_SUITE_P(Shipped, IblMutant,
                         ::testing::Range(size_t{0}, iblMutants().mutants.size()),
                         [](const auto& p) {
                           std::string n = iblMutants().mutants[p.param].id;
                           for (auto& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace pbrcheck::check
