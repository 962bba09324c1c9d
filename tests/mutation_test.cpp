// The validator proves it catches bugs: the shipped shader passes (brdf_equivalence_test) and each
// seeded bug of brdf/mutants.json fails, one test per mutant.
#include <gtest/gtest.h>

#include "check/mutation.h"
#include "check/sweep.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

const MutantSet& shippedMutants() {
  static const MutantSet set = loadMutants(shippedMutantsFile());
  return set;
}

TEST(MutantSet, AtLeastTwelveMutantsEachApplyingExactlyOnce) {
  const auto& set = shippedMutants();
  EXPECT_GE(set.mutants.size(), 12u);
  const BrdfUnderTest base = shippedBrdf();
  for (const auto& m : set.mutants) {
    const BrdfUnderTest mutated = applyMutant(base, m);  // throws unless the text occurs once
    EXPECT_NE(mutated.text, base.text) << m.id;
  }
}

class Mutant : public test::GpuSuite, public ::testing::WithParamInterface<size_t> {};

TEST_P(Mutant, IsCaught) {
  const auto& m = shippedMutants().mutants.at(GetParam());
  const MutantOutcome out = runMutant(shippedBrdf(), m, defaultSweep(), {});
  EXPECT_TRUE(out.compiled) << out.compile_log;
  EXPECT_TRUE(out.caught) << m.id << " (" << m.description << ") survived the default sweep";
  EXPECT_GT(out.max_bound_ratio, 10.0) << m.id << " is caught only narrowly";
}

INSTANTIATE_TEST_SUITE_P(Shipped, Mutant,
                         ::testing::Range(size_t{0}, shippedMutants().mutants.size()),
                         [](const auto& p) {
                           std::string n = shippedMutants().mutants[p.param].id;
                           for (auto& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace pbrcheck::check
