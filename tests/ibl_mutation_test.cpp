// The IBL checks prove they catch bugs: each seeded bug of ibl/mutants.json fails them.
#include <gtest/gtest.h>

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
