// The BRDF equivalence check: the GLSL BRDF under test (brdf/brdf.glsl, a user's file, or a
// mutant) evaluated on the GPU over a sweep, and every row of check/brdf_terms.h compared with
// the double reference on identical float inputs.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "check/approximations.h"
#include "check/brdf_reference_cache.h"
#include "check/brdf_terms.h"
#include "check/reference_block.h"
#include "check/shard.h"
#include "check/stage.h"
#include "check/sweep.h"
#include "check/term_stats.h"
#include "gpu/buffer.h"
#include "gpu/program.h"
#include "reference/brdf_model.h"
#include "util/progress.h"

namespace pbrcheck::check {

// The GLSL that stands in for `#include "brdf/brdf.glsl"` in the kernel.
using BrdfUnderTest = gpu::SourceOverride;

BrdfUnderTest shippedBrdf();
// A user's file; InputError where it cannot be read or lacks an entry point (named).
BrdfUnderTest userBrdf(const std::filesystem::path& file);

// The compute kernel with `brdf` in place, and the buffers it runs on, kept from one batch to the
// next (allocating them afresh costs more than the dispatch).
class BrdfKernel {
 public:
  // ShaderError (exit 2) if the kernel does not compile with `brdf`.
  explicit BrdfKernel(const BrdfUnderTest& brdf);
  // Every row of every sample: layout().slots vec4s per sample; valid until the next call.
  const std::vector<glm::vec4>& run(const std::vector<BrdfSample>& samples);
  const BrdfTermLayout& layout() const { return layout_; }
  const gpu::Program& program() const { return program_; }

 private:
  std::string name_;  // the BRDF under test, as the watchdog names it
  BrdfTermLayout layout_;
  gpu::Program program_;
  gpu::StorageBuffer in_, out_;
  size_t capacity_ = 0;
  std::vector<glm::vec4> records_;
};

// The reference values a check keeps for later checks of the same sweep and model, or reads back
// (check/brdf_reference_cache.h); neither where the check has approximations.
struct ReferenceReuse {
  BrdfReferenceCache* record_into = nullptr;  // filled by this check, its rows too
  const BrdfReferenceCache* reuse = nullptr;  // a check of another shader on the same sweep
  // Per term, whether it is reuse's in every configuration (unchangedRows): not compared, its row
  // is reuse->row(t).
  std::vector<bool> unchanged;
};

// Accumulates the comparison over batches of a sweep. The reference evaluation is
// multi-threaded; statistics merge in sample order, so they do not depend on the thread count.
class BrdfComparer {
 public:
  BrdfComparer(const BrdfTermLayout& layout, const ref::BrdfModel& model,
               std::vector<Approximation> approximations = {}, ReferenceReuse cache = {});
  BrdfComparer(const BrdfComparer&) = delete;  // approximated_ points into approximations_
  BrdfComparer& operator=(const BrdfComparer&) = delete;
  void add(int64_t first_index, const std::vector<BrdfSample>& samples,
           const std::vector<glm::vec4>& records);
  std::vector<TermStats> finish() const;
  std::vector<AccumulatorState> states() const;
  void keepOutcomeOnly();  // TermAccumulator::keepOutcomeOnly for every row

 private:
  BrdfTermLayout layout_;
  ref::BrdfModel model_;
  std::vector<Approximation> approximations_;
  ApproximatedRows approximated_;  // points into approximations_
  ReferenceReuse cache_;
  std::vector<TermAccumulator> total_;
  BlockValueLayout values_;
};

struct BrdfCheckOptions {
  int64_t batch = 1 << 18;                    // samples per dispatch
  bool strict = false;                        // robustness findings are checks, not warnings
  std::vector<Approximation> approximations;  // the mapping's (check/approximations.h)
  // The configurations [begin, end) of the sweep to check, a shard's (check/shard.h), beginning at
  // a multiple of the chunk the statistics merge in (kBrdfChunk); the whole sweep where absent.
  std::optional<IndexRange> configurations;
  bool keep_partials = false;  // BrdfCheck::partials too, for check/merge.h
  ReferenceReuse reference;    // the same sweep and model's reference values, kept or reused
  // Only the statistics a verdict and a mutant's outcome read (TermAccumulator::keepOutcomeOnly):
  // for a mutant, whose rows are not kept.
  bool outcome_only = false;
};

// The configurations one thread compares before its statistics merge in order with the others'.
inline constexpr int64_t kBrdfChunk = 4096;

// The equivalence rows, and the accuracy measurements of the approximated terms.
struct BrdfCheck {
  std::vector<Row> rows;
  std::vector<Measurement> approximations;
  std::vector<PartialTerm> partials;  // where keep_partials: every term's, in the layout's order
};

// The rows and measurements of finished statistics, one per term in the layout's order: term t is
// an accuracy measurement of approximation_of[t] where it is not null, otherwise a row (the
// robustness row a check only where `strict`); place(row) gives a row its worst value's `where` and
// `inputs`. checkBrdf's last step, and a merge's (check/merge.h).
BrdfCheck brdfCheckOf(std::vector<TermStats> all,
                      const std::vector<const Approximation*>& approximation_of, bool strict,
                      const std::function<void(Row&)>& place);

// The whole check with approximated terms: their rows become measurements against the exact
// model, and every other row is evaluated around the shader's own values of them.
BrdfCheck checkBrdf(BrdfKernel& kernel, const SweepSpec& sweep, const ref::BrdfModel& model,
                    const BrdfCheckOptions& options, util::Progress& progress);

// The whole check: the sweep in batches of `batch` samples through the kernel and the reference,
// one row per term, each with the place and inputs of its worst value, and last the robustness
// row (check/robustness.h; a check only where `strict`). `progress` advances by the samples of
// each batch.
std::vector<Row> checkBrdf(BrdfKernel& kernel, const SweepSpec& sweep, const ref::BrdfModel& model,
                           int64_t batch = 1 << 18,
                           util::Progress& progress = util::silentProgress(), bool strict = false);

// Per term of `kernel`'s layout, whether its inputs and GPU values over the configurations
// [0, sweep.count) are those `reference` recorded (BrdfReferenceCache::sameRow): a pass of the
// GPU alone. None where the cache lacks a configuration, its rows or the layout.
std::vector<bool> unchangedRows(BrdfKernel& kernel, const SweepSpec& sweep,
                                const ref::BrdfModel& model, const BrdfReferenceCache& reference,
                                int64_t batch);

// The inputs of one configuration, printed in full ("N = (x, y, z) ..."), for the worst cases.
std::string describeSample(const BrdfSample& s);

}  // namespace pbrcheck::check
