// The reference values of one BRDF check, kept for the mutants of the same sweep.
//
// A row's reference reads the configuration, the model and, from the GPU's record, the slots of
// the intermediates it declares (BrdfTerm::reads, of the rows computeSceneVectors, computeF0 and
// pointLightAttenuation; see termInputs in check/brdf_terms.h) and, for a row that says so
// (BrdfTerm::reads_own_values), of its own components. Where a mutant's record holds the same bits
// in those slots as the checked shader's, the row's reference values are the checked shader's, bit
// for bit, and are read back here instead of recomputed: a mutant of D_GGX recomputes D_GGX's
// reference only where it changed the inputs, and shadePointLight's (from the configuration alone)
// never. The statistics are then the ones a full recomputation gives.
//
// It also keeps the GPU's values of each row and the checked shader's finished rows: a mutant's
// row whose inputs and GPU values are the checked shader's in every configuration has the
// checked shader's statistics, and is not compared again (sameRow, row).
#pragma once

#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "check/brdf_sample.h"
#include "check/brdf_terms.h"
#include "check/shard.h"
#include "check/stage.h"
#include "reference/glsl_float.h"

namespace pbrcheck::check {

class BrdfReferenceCache {
 public:
  // Bytes a cache of `configurations` takes for `layout`; a run keeps one only below kMaxBytes.
  static int64_t bytesFor(const BrdfTermLayout& layout, int64_t configurations);
  static constexpr int64_t kMaxBytes = int64_t{192} << 20;

  BrdfReferenceCache(const BrdfTermLayout& layout, IndexRange configurations);

  // Whether `layout` has this cache's rows in this order (a mutant that drops an optional row
  // does not).
  bool sameLayout(const BrdfTermLayout& layout) const;
  bool holds(int64_t i) const { return i >= range_.begin && i < range_.end; }

  // Recording, by the checked shader's run (each configuration by one thread).
  void storeRecord(int64_t i, const glm::vec4* record);
  void storeRow(int64_t i, size_t t, bool compared, const float* gpu, const ref::GlslFloat* values);
  // The sweep's samples, a batch at a time (a pure function of the sweep and the index, kept so
  // that each mutant does not generate them again).
  void storeSamples(int64_t first, const std::vector<BrdfSample>& samples);
  // The checked shader's finished rows, one per term in the layout's order.
  void storeRows(std::vector<Row> rows) { rows_ = std::move(rows); }

  // Reading: whether row t of configuration i reads the same bits in `record` as recorded, and
  // then whether it was compared (inside its domain) and its values.
  bool sameInputs(int64_t i, size_t t, const glm::vec4* record) const;
  bool compared(int64_t i, size_t t) const;
  const ref::GlslFloat* values(int64_t i, size_t t) const;
  // Whether row t of configuration i is the checked shader's: the same inputs and, where it was
  // compared, the same GPU values, bit for bit. A row that is so in every configuration of a
  // check has the statistics of row(t).
  bool sameRow(int64_t i, size_t t, const glm::vec4* record) const;
  // Samples [first, first + count) into `out`; false (and `out` untouched) unless all were stored.
  bool samples(int64_t first, int64_t count, std::vector<BrdfSample>& out) const;
  bool holdsRows() const { return rows_.size() >= terms_.size(); }
  const Row& row(size_t t) const { return rows_.at(t); }
  IndexRange range() const { return range_; }

 private:
  size_t at(int64_t i) const { return static_cast<size_t>(i - range_.begin); }
  std::vector<const BrdfTerm*> terms_;
  IndexRange range_;
  int slots_ = 0;
  std::vector<int> first_slot_;
  // The record's slots kept, [first, end) each: the intermediates', then the own slots of each
  // row that reads them; `own_` is each row's index into `kept_` (0: none, only intermediates).
  std::vector<std::pair<int, int>> kept_;
  std::vector<size_t> own_;
  std::vector<std::array<bool, 3>> reads_;  // per row, BrdfTerm::reads in keptSlots' order
  size_t kept_slots_ = 0;
  std::vector<size_t> first_value_;  // per row, its first value in a configuration
  size_t values_per_configuration_ = 0;
  std::vector<glm::vec4> records_;  // the kept slots of each configuration
  std::vector<ref::GlslFloat> values_;
  std::vector<float> gpu_;  // the GPU's values, laid out as values_
  std::vector<uint8_t> compared_;
  std::vector<BrdfSample> samples_;
  int64_t samples_end_ = 0;  // samples [range_.begin, samples_end_) are stored
  std::vector<Row> rows_;
};

}  // namespace pbrcheck::check
