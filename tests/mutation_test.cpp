// The validator proves it catches bugs: the shipped shader passes (brdf_equivalence_test) and each
// seeded bug of brdf/mutants.json fails, one test per mutant.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "check/brdf_stage.h"
#include "check/brdf_terms.h"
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
  EXPECT_GE(std::count_if(set.mutants.begin(), set.mutants.end(),
                          [](const auto& m) { return m.kind == "systematic"; }),
            8);
  const BrdfUnderTest base = shippedBrdf();
  for (const auto& m : set.mutants) {
    const BrdfUnderTest mutated = applyMutant(base, m);  // throws unless the text occurs once
    EXPECT_NE(mutated.text, base.text) << m.id;
  }
}

// Each mutant's outcome over the default sweep, computed once for the suite, as `validate
// --mutants` computes it: with the shipped shader's reference values where the mutant leaves a
// row's inputs alone (brdf_reference_cache_test shows the outcome is the full recomputation's).
class Mutant : public test::GpuSuite, public ::testing::WithParamInterface<size_t> {
 protected:
  static const BrdfReferenceCache& shippedReference() {
    static const BrdfReferenceCache cache = [] {
      BrdfKernel kernel(shippedBrdf());
      BrdfReferenceCache c(kernel.layout(), {0, defaultSweep().count});
      BrdfCheckOptions options;
      options.reference.record_into = &c;
      checkBrdf(kernel, defaultSweep(), {}, options, util::silentProgress());
      return c;
    }();
    return cache;
  }
  static const MutantOutcome& outcome(size_t k) {
    static std::map<size_t, MutantOutcome> outcomes;
    auto it = outcomes.find(k);
    if (it == outcomes.end())
      it = outcomes
               .emplace(k, runMutant(shippedBrdf(), shippedMutants().mutants.at(k), defaultSweep(),
                                     {}, {}, &shippedReference()))
               .first;
    return it->second;
  }
};

// Every row of the table catches a bug of its own: forgetting a new row's mutants fails here.
TEST_F(Mutant, EveryRowCatchesAMutant) {
  std::set<std::string> caught;
  for (size_t k = 0; k < shippedMutants().mutants.size(); ++k)
    for (const auto& row : outcome(k).caught_by) caught.insert(row);
  for (const auto& t : brdfTerms())
    EXPECT_TRUE(caught.count(t.name)) << t.name << " catches no mutant";
}

TEST_P(Mutant, IsCaught) {
  const auto& m = shippedMutants().mutants.at(GetParam());
  const MutantOutcome& out = outcome(GetParam());
  EXPECT_TRUE(out.compiled) << out.compile_log;
  EXPECT_TRUE(out.caught) << m.id << " (" << m.description << ") survived the default sweep";
  // A gross bug far past its tolerance; a systematic one (a constant a few ULP off) past the bias
  // threshold with a margin.
  if (m.kind == "systematic")
    EXPECT_GT(out.margin(), 1.25) << m.id << " is caught only narrowly";
  else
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
