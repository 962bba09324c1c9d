// A mutant's BRDF check reads back the checked shader's reference values where the mutant left a
// row's inputs as they were (check/brdf_reference_cache.h). Two properties make that exact: a row
// that does not declare BrdfTerm::reads_own_values computes the same reference whatever the GPU's
// values of the row are, and a mutant's statistics with the cache are those of a full
// recomputation, row by row, for every shipped mutant; so is its outcome as the stage computes it
// (the cache, the checked shader's rows where the mutant left a row as it was, and only the
// statistics an outcome reads). Nor does a row's reference read an intermediate it does not
// declare (BrdfTerm::reads).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "check/brdf_check.h"
#include "check/brdf_stage.h"
#include "check/robustness.h"
#include "check/sweep.h"
#include "reports/row_json.h"
#include "support/brdf_layout.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;

void storeRow(const BrdfTermLayout& layout, const BrdfTermInputs& in, int t, glm::vec4* record) {
  G values[16];
  const float none[16] = {};
  layout.terms[static_cast<size_t>(t)]->reference(in, none, values);
  for (size_t k = 0; k < layout.terms[static_cast<size_t>(t)]->components.size(); ++k)
    record[layout.first_slot[static_cast<size_t>(t)] + static_cast<int>(k / 4)][k % 4] =
        static_cast<float>(values[k].value);
}

// A record whose intermediates are the reference's own, rounded to float, as a GPU's would be.
std::vector<glm::vec4> recordOf(const BrdfSample& s, const BrdfTermLayout& layout,
                                const ref::BrdfModel& model) {
  std::vector<glm::vec4> record(static_cast<size_t>(layout.slots), glm::vec4(0.0f));
  // pointLightAttenuation twice: its light_in reads its own attenuation.
  for (const char* name :
       {"computeSceneVectors", "computeF0", "pointLightAttenuation", "pointLightAttenuation"})
    storeRow(layout, termInputs(s, record.data(), layout, model), layout.index(name),
             record.data());
  return record;
}

bool sameBits(const G* a, const G* b, size_t n) { return std::memcmp(a, b, n * sizeof(G)) == 0; }

TEST(BrdfReferenceCache, ARowThatDoesNotReadItsOwnValuesIgnoresThem) {
  const BrdfTermLayout layout = test::shippedBrdfLayout();
  const ref::BrdfModel model;
  const auto samples = generateSamples(defaultSweep(), 0, 512);
  std::vector<int> differs(layout.terms.size(), 0);
  for (const auto& s : samples) {
    if (singularityOf(s, model) != Singularity::kNone) continue;
    const auto record = recordOf(s, layout, model);
    const BrdfTermInputs in = termInputs(s, record.data(), layout, model);
    for (size_t t = 0; t < layout.terms.size(); ++t) {
      const size_t n = layout.terms[t]->components.size();
      float zeros[16] = {}, others[16];
      for (size_t k = 0; k < 16; ++k) others[k] = 0.25f + 0.5f * static_cast<float>(k);
      G a[16], b[16];
      layout.terms[t]->reference(in, zeros, a);
      layout.terms[t]->reference(in, others, b);
      if (!sameBits(a, b, n)) ++differs[t];
    }
  }
  for (size_t t = 0; t < layout.terms.size(); ++t) {
    if (layout.terms[t]->reads_own_values)
      EXPECT_GT(differs[t], 0) << layout.terms[t]->name << " says it reads its own values";
    else
      EXPECT_EQ(differs[t], 0) << layout.terms[t]->name
                               << " reads its own GPU values: declare reads_own_values";
  }
  EXPECT_GE(layout.index("F_Schlick(f90)"), 0) << "the shipped shader defines the f90 overload";
}

// A row's reference is the same, bit for bit, whatever the GPU's values of an intermediate it does
// not declare (BrdfTerm::reads), and each declaration is needed: the intermediate changes it
// somewhere. A row compared on the BRDF's domain (NoL > 0, the GPU's) reads the scene vectors.
TEST(BrdfReferenceCache, ARowIgnoresTheIntermediatesItDoesNotDeclare) {
  const BrdfTermLayout layout = test::shippedBrdfLayout();
  const ref::BrdfModel model;
  const auto samples = generateSamples(defaultSweep(), 0, 512);
  const char* intermediates[] = {"computeSceneVectors", "computeF0", "pointLightAttenuation"};
  auto declares = [](const BrdfTerm& term, int x) {
    return x == 0 ? term.reads.vectors : x == 1 ? term.reads.f0 : term.reads.light;
  };
  std::vector<std::array<int, 3>> differs(layout.terms.size(), {0, 0, 0});
  for (const auto& s : samples) {
    if (singularityOf(s, model) != Singularity::kNone) continue;
    const auto record = recordOf(s, layout, model);
    const BrdfTermInputs in = termInputs(s, record.data(), layout, model);
    for (int x = 0; x < 3; ++x) {
      // The intermediate's slots scaled and shifted, as a mutant of its function would.
      auto other = record;
      const auto t = static_cast<size_t>(layout.index(intermediates[x]));
      for (int slot = 0; slot < layout.terms[t]->slots(); ++slot)
        other[static_cast<size_t>(layout.first_slot[t] + slot)] *= 0.75f;
      const BrdfTermInputs changed = termInputs(s, other.data(), layout, model);
      for (size_t r = 0; r < layout.terms.size(); ++r) {
        const size_t n = layout.terms[r]->components.size();
        float gpu[16];
        for (size_t k = 0; k < n; ++k)
          gpu[k] = record[static_cast<size_t>(layout.first_slot[r]) + k / 4][k % 4];
        G a[16], b[16];
        layout.terms[r]->reference(in, gpu, a);
        layout.terms[r]->reference(changed, gpu, b);
        if (!sameBits(a, b, n)) ++differs[r][static_cast<size_t>(x)];
      }
    }
  }
  for (size_t r = 0; r < layout.terms.size(); ++r) {
    const BrdfTerm& term = *layout.terms[r];
    if (term.brdf_domain) {
      EXPECT_TRUE(term.reads.vectors) << term.name;
    }
    for (int x = 0; x < 3; ++x) {
      const int n = differs[r][static_cast<size_t>(x)];
      // The domain alone may be why a row reads the scene vectors (Lambert's diffuseBRDF).
      if (declares(term, x) && !(x == 0 && term.brdf_domain)) {
        EXPECT_GT(n, 0) << term.name << " declares that it reads " << intermediates[x];
      } else if (!declares(term, x)) {
        EXPECT_EQ(n, 0) << term.name << " reads " << intermediates[x]
                        << ": declare it in BrdfTerm::reads";
      }
    }
  }
}

class BrdfReferenceReuse : public test::GpuSuite {};

TEST_F(BrdfReferenceReuse, EveryMutantHasTheStatisticsOfAFullRecomputation) {
  SweepSpec sweep = defaultSweep();
  sweep.count = 3 * kBrdfChunk + 123;
  const ref::BrdfModel model;
  BrdfKernel base(shippedBrdf());
  BrdfReferenceCache cache(base.layout(), {0, sweep.count});
  BrdfCheckOptions recording;
  recording.reference.record_into = &cache;
  const BrdfCheck checked = checkBrdf(base, sweep, model, recording, util::silentProgress());
  const BrdfCheck plain = checkBrdf(base, sweep, model, BrdfCheckOptions{}, util::silentProgress());
  ASSERT_EQ(checked.rows.size(), plain.rows.size());
  for (size_t r = 0; r < plain.rows.size(); ++r)
    EXPECT_EQ(reports::toJson(checked.rows[r]), reports::toJson(plain.rows[r]));

  int reused_rows_differ = 0;
  int64_t unchanged_rows = 0;
  for (const auto& m : loadMutants(shippedMutantsFile()).mutants) {
    BrdfKernel kernel(applyMutant(shippedBrdf(), m));
    BrdfCheckOptions reusing;
    reusing.reference.reuse = &cache;
    // The rows left as they were are taken whole from the checked shader's.
    reusing.reference.unchanged = unchangedRows(kernel, sweep, model, cache, kBrdfChunk);
    unchanged_rows +=
        std::count(reusing.reference.unchanged.begin(), reusing.reference.unchanged.end(), true);
    const BrdfCheck fast = checkBrdf(kernel, sweep, model, reusing, util::silentProgress());
    const BrdfCheck full =
        checkBrdf(kernel, sweep, model, BrdfCheckOptions{}, util::silentProgress());
    ASSERT_EQ(fast.rows.size(), full.rows.size()) << m.id;
    for (size_t r = 0; r < full.rows.size(); ++r) {
      EXPECT_EQ(reports::toJson(fast.rows[r]), reports::toJson(full.rows[r]))
          << m.id << ": " << full.rows[r].name();
      reused_rows_differ += reports::toJson(full.rows[r]) != reports::toJson(plain.rows[r]);
    }
    // What the stage runs (the cache, and only the statistics an outcome reads) gives the outcome
    // of the full statistics.
    const MutantOutcome staged = runMutant(shippedBrdf(), m, sweep, model, {}, &cache);
    const MutantOutcome whole = mutantOutcome(m, full.rows);
    EXPECT_EQ(staged.caught_by, whole.caught_by) << m.id;
    EXPECT_EQ(staged.failures, whole.failures) << m.id;
    EXPECT_EQ(staged.max_bound_ratio, whole.max_bound_ratio) << m.id;
    EXPECT_EQ(staged.max_bias_ratio, whole.max_bias_ratio) << m.id;
  }
  // The mutants change rows (so the cache is read for configurations whose inputs did change).
  EXPECT_GT(reused_rows_differ, 36);
  // Most mutants leave most rows as they were (a mutant of D_GGX, every row but four).
  EXPECT_GT(unchanged_rows, 36 * 4);
}

}  // namespace
}  // namespace pbrcheck::check
