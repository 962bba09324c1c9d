// A mutant's BRDF check reads back the checked shader's reference values where the mutant left a
// row's inputs as they were (check/brdf_reference_cache.h). Two properties make that exact: a row
// that does not declare BrdfTerm::reads_own_values computes the same reference whatever the GPU's
// values of the row are, and a mutant's statistics with the cache are those of a full
// recomputation, row by row, for every shipped mutant; so is its outcome as the stage computes it
// (the cache, and only the statistics an outcome reads).
#include <gtest/gtest.h>

#include <cstring>

#include "check/brdf_check.h"
#include "check/brdf_stage.h"
#include "check/robustness.h"
#include "check/sweep.h"
#include "gpu/shader_library.h"
#include "reports/row_json.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;

BrdfTermLayout shippedLayout() {
  gpu::IncludeOptions options;
  options.include_dirs = {gpu::shaderRoot()};
  return brdfTermLayout(gpu::loadShaderSourceText(shippedBrdf(), options).text);
}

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
  for (const char* name : {"computeSceneVectors", "computeF0", "pointLightAttenuation"})
    storeRow(layout, termInputs(s, record.data(), layout, model), layout.index(name),
             record.data());
  return record;
}

bool sameBits(const G* a, const G* b, size_t n) { return std::memcmp(a, b, n * sizeof(G)) == 0; }

TEST(BrdfReferenceCache, ARowThatDoesNotReadItsOwnValuesIgnoresThem) {
  const BrdfTermLayout layout = shippedLayout();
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
  for (const auto& m : loadMutants(shippedMutantsFile()).mutants) {
    BrdfKernel kernel(applyMutant(shippedBrdf(), m));
    BrdfCheckOptions reusing;
    reusing.reference.reuse = &cache;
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
}

}  // namespace
}  // namespace pbrcheck::check
