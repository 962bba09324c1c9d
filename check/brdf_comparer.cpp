// BrdfComparer (check/brdf_check.h): a batch of configurations' rows against their references,
// each row's values into its accumulator in configuration order. Without approximations a block of
// configurations at a time, the reference in SIMD lanes (check/reference_block.h), each row from
// the checked shader's cache where a mutant left its inputs as they were; around a shader's
// approximations one configuration at a time (check/approximations.h).
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "check/brdf_check.h"
#include "check/reference_block.h"
#include "check/robustness.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;

constexpr int kMaxComponents = 16;
static_assert(kMaxRowValues >= kReferenceBlock * kMaxComponents);
constexpr int kMaxValues = 64;  // of one configuration, every row's components

// One accumulator per row (an approximated row's measures it against the exact model, without
// the bias statistic of an equivalence), and last the robustness row's, whose components are the
// rows.
std::vector<TermAccumulator> accumulatorsOf(const BrdfTermLayout& layout,
                                            const ApproximatedRows& approximated) {
  std::vector<TermAccumulator> out;
  std::vector<std::string> rows;
  for (size_t t = 0; t < layout.terms.size(); ++t) {
    const BrdfTerm* term = layout.terms[t];
    out.emplace_back(term->name, term->components, approximated.of(t) == nullptr);
    rows.push_back(term->name);
  }
  out.emplace_back(std::string(kRobustnessRow), rows);
  return out;
}

// A configuration where the model says nothing: each row's GPU values are only asked to be
// finite, one value per row in the robustness accumulator.
void checkRobustness(int64_t i, const glm::vec4* record, const BrdfTermLayout& layout,
                     TermAccumulator& robustness) {
  for (size_t t = 0; t < layout.terms.size(); ++t) {
    const glm::vec4* slots = record + layout.first_slot[t];
    float bad = 0.0f;
    for (size_t k = 0; k < layout.terms[t]->components.size(); ++k)
      if (!std::isfinite(slots[k / 4][k % 4])) bad = slots[k / 4][k % 4];
    robustness.add(i, static_cast<int>(t), bad, G(0.0));
  }
}

// Row t of one configuration: its GPU values into `gpu` and its reference's into `ref`; false
// where the row is not compared (a BRDF lobe below the horizon).
bool evaluateRow(size_t t, const BrdfTermInputs& in, const glm::vec4* record,
                 const BrdfTermLayout& layout, float* gpu, G* ref) {
  const BrdfTerm& term = *layout.terms[t];
  if (term.brdf_domain && !(in.gpu.sv.NoL.value > 0.0)) return false;
  const size_t n = term.components.size();
  const glm::vec4* slots = record + layout.first_slot[t];
  for (size_t k = 0; k < n; ++k) gpu[k] = slots[k / 4][k % 4];
  term.reference(in, gpu, ref);
  return true;
}

void addRow(int64_t i, size_t t, const BrdfTermLayout& layout, const float* gpu, const G* ref,
            TermAccumulator& acc) {
  const size_t n = layout.terms[t]->components.size();
  for (size_t k = 0; k < n; ++k) acc.add(i, static_cast<int>(k), gpu[k], ref[k]);
}

// Every row of configuration i, each on the GPU's own inputs (its NoH for D_GGX, its f0 for
// F_Schlick, its scene vectors and incident light for computeDirect), so that a row's error is
// its own arithmetic; shadePointLight, end to end, starts from the raw sample. The approximated
// rows first, against the exact model; then the others around the shader's own values of them
// (check/approximations.h).
void compareAround(int64_t i, BrdfTermInputs in, const glm::vec4* record,
                   const BrdfTermLayout& layout, const ref::BrdfModel& model,
                   const ApproximatedRows& approximated, std::vector<TermAccumulator>& acc) {
  float gpu[kMaxComponents];
  G ref[kMaxComponents];
  ref::TermDeviations deviations;
  ref::BrdfModel around = model;
  around.deviations = &deviations;
  BrdfTermInputs in_around = in;
  in_around.model = &around;
  G ref_around[kMaxComponents];
  for (size_t t = 0; t < layout.terms.size(); ++t) {
    if (!approximated.of(t) || !evaluateRow(t, in, record, layout, gpu, ref)) continue;
    addRow(i, t, layout, gpu, ref, acc[t]);
    // Its deviation from the model around the approximations before it (a lobe of an
    // approximated Fresnel that is itself declared an approximation).
    layout.terms[t]->reference(in_around, gpu, ref_around);
    approximated.setDeviation(t, gpu, ref_around, deviations);
  }
  approximated.finish(in.gpu, deviations);
  in.model = &around;
  for (size_t t = 0; t < layout.terms.size(); ++t)
    if (!approximated.of(t) && evaluateRow(t, in, record, layout, gpu, ref))
      addRow(i, t, layout, gpu, ref, acc[t]);
}

double profileNoV(const BrdfSample& s) {
  return std::clamp(glm::dot(glm::dvec3(s.N), glm::dvec3(s.V)), 0.0, 1.0);
}

void setProfileContext(const BrdfSample& s, std::vector<TermAccumulator>& acc) {
  const double NoV = profileNoV(s);
  for (auto& a : acc) a.setProfileContext(s.color_roughness.w, NoV);
}

// The same for one accumulator, with the error profiles' bins of the configuration.
void setProfileContext(const BrdfSample& s, TermAccumulator& acc, int8_t& roughness_bin,
                       int8_t& NoV_bin) {
  const double NoV = profileNoV(s);
  acc.setProfileContext(s.color_roughness.w, NoV);
  roughness_bin = static_cast<int8_t>(profileBin(s.color_roughness.w));
  NoV_bin = static_cast<int8_t>(profileBin(NoV));
}

// Configuration i of a shader with approximated rows, around them (compareAround).
void compareApproximated(int64_t i, const BrdfSample& s, const glm::vec4* record,
                         const BrdfTermLayout& layout, const ref::BrdfModel& model,
                         const ApproximatedRows& approximated, std::vector<TermAccumulator>& acc) {
  if (singularityOf(s, model) != Singularity::kNone) {
    checkRobustness(i, record, layout, acc.back());
    return;
  }
  setProfileContext(s, acc);
  compareAround(i, termInputs(s, record, layout, model), record, layout, model, approximated, acc);
}

// A block of configurations [first, first + n), n <= kReferenceBlock, without approximations:
// which are regular (check/robustness.h), which rows each reads from the cache `reuse` (where its
// inputs are the recorded ones, check/brdf_reference_cache.h), and the reference values of the
// others, evaluated for the whole block at once (check/reference_block.h).
struct ExactBlock {
  int64_t first = 0;
  int n = 0;
  const BrdfSample* samples[kReferenceBlock] = {};
  const glm::vec4* records[kReferenceBlock] = {};
  bool regular[kReferenceBlock] = {};
  BlockNeeds reused{};
  int8_t roughness_bin[kReferenceBlock] = {}, NoV_bin[kReferenceBlock] = {};
  G values[kReferenceBlock * kMaxValues];
};

bool fromTheCache(const ReferenceReuse& cache, size_t t) {
  return t < cache.unchanged.size() && cache.unchanged[t];  // a row the mutant left as it was
}

void evaluateBlock(ExactBlock& b, const BrdfTermLayout& layout, const BlockValueLayout& where,
                   const ref::BrdfModel& model, const ReferenceReuse& cache) {
  BlockNeeds needs{};
  for (int j = 0; j < b.n; ++j) {
    const int64_t i = b.first + j;
    const auto lane = static_cast<size_t>(j);
    b.regular[j] = singularityOf(*b.samples[j], model) == Singularity::kNone;
    if (!b.regular[j]) continue;
    for (size_t t = 0; t < layout.terms.size(); ++t) {
      if (fromTheCache(cache, t)) continue;
      const bool from_cache = cache.reuse && cache.reuse->sameInputs(i, t, b.records[j]);
      b.reused[lane][t] = from_cache;
      needs[lane][t] = !from_cache;
    }
  }
  referenceBlock(b.samples, b.records, b.n, layout, model, needs, where, b.values);
}

// Row t's values of the block's regular configurations, in order, where the row is compared (a
// BRDF lobe on its domain only, where the GPU's NoL > 0); each evaluated one kept in `record_into`.
void rowOfBlock(const ExactBlock& b, size_t t, const BrdfTermLayout& layout,
                const BlockValueLayout& where, const ReferenceReuse& cache, RowValues& row) {
  const BrdfTerm& term = *layout.terms[t];
  const size_t components = term.components.size();
  row.clear();
  for (int j = 0; j < b.n; ++j) {
    if (!b.regular[j]) continue;
    const int64_t i = b.first + j;
    const glm::vec4* slots = b.records[j] + layout.first_slot[t];
    const G* ref = b.values + static_cast<size_t>(j) * where.per_configuration + where.first[t];
    bool compared = !term.brdf_domain || b.records[j][layout.vectors_slot][0] > 0.0f;
    if (b.reused[static_cast<size_t>(j)][t]) {
      compared = cache.reuse->compared(i, t);
      ref = cache.reuse->values(i, t);
    } else if (cache.record_into) {
      float gpu[kMaxComponents];
      for (size_t k = 0; k < components; ++k) gpu[k] = slots[k / 4][k % 4];
      cache.record_into->storeRow(i, t, compared, gpu, ref);
    }
    if (!compared) continue;
    row.push(
        i, static_cast<int>(components), [slots](int k) { return slots[k / 4][k % 4]; }, ref,
        b.roughness_bin[j], b.NoV_bin[j]);
  }
}

// The rows of configurations [first, first + n) (samples s and records at `record` with `stride`
// vec4s each) without approximations. Each accumulator takes its configurations in order, as one
// after another would give them.
void compareExactBlock(int64_t first, const BrdfSample* s, const glm::vec4* record, size_t stride,
                       int n, const BrdfTermLayout& layout, const BlockValueLayout& where,
                       const ref::BrdfModel& model, const ReferenceReuse& cache,
                       std::vector<TermAccumulator>& acc) {
  ExactBlock b;
  b.first = first;
  b.n = n;
  for (int j = 0; j < n; ++j) {
    b.samples[j] = s + j;
    b.records[j] = record + static_cast<size_t>(j) * stride;
  }
  evaluateBlock(b, layout, where, model, cache);
  for (int j = 0; j < n; ++j) {
    const int64_t i = first + j;
    if (!b.regular[j]) {
      checkRobustness(i, b.records[j], layout, acc.back());
      continue;
    }
    setProfileContext(*b.samples[j], acc.back(), b.roughness_bin[j], b.NoV_bin[j]);
    if (cache.record_into) cache.record_into->storeRecord(i, b.records[j]);
  }
  RowValues row;
  for (size_t t = 0; t < layout.terms.size(); ++t) {
    if (fromTheCache(cache, t)) continue;
    rowOfBlock(b, t, layout, where, cache, row);
    acc[t].add(row);
  }
}

}  // namespace

BrdfComparer::BrdfComparer(const BrdfTermLayout& layout, const ref::BrdfModel& model,
                           std::vector<Approximation> approximations, ReferenceReuse cache)
    : layout_(layout),
      model_(model),
      approximations_(std::move(approximations)),
      approximated_(layout_, approximations_),
      cache_(approximations_.empty() ? cache : ReferenceReuse{}),
      total_(accumulatorsOf(layout_, approximated_)),
      values_(layout_) {
  if (values_.per_configuration > static_cast<size_t>(kMaxValues) ||
      layout_.terms.size() > kMaxBlockRows)
    throw std::logic_error("BrdfComparer: a layout of over 64 values or 32 rows");
  if (cache_.reuse && !cache_.reuse->sameLayout(layout_)) cache_.reuse = nullptr;
  if (cache_.record_into && !cache_.record_into->sameLayout(layout_))
    throw std::invalid_argument("BrdfComparer: a reference cache of another layout");
}

void BrdfComparer::add(int64_t first, const std::vector<BrdfSample>& samples,
                       const std::vector<glm::vec4>& records) {
  const size_t stride = static_cast<size_t>(layout_.slots);
  const auto count = static_cast<int64_t>(samples.size());
  if (!approximated_.empty()) {
    accumulateInOrder(total_, count, kBrdfChunk, [&](int64_t k, std::vector<TermAccumulator>& acc) {
      const auto u = static_cast<size_t>(k);
      compareApproximated(first + k, samples[u], &records[u * stride], layout_, model_,
                          approximated_, acc);
    });
    return;
  }
  static_assert(kBrdfChunk % kReferenceBlock == 0);  // a block never spans two chunks
  accumulateInOrder(total_, count, kBrdfChunk, [&](int64_t k, std::vector<TermAccumulator>& acc) {
    if (k % kReferenceBlock != 0) return;  // the block that begins before k took k
    const auto u = static_cast<size_t>(k);
    const int n = static_cast<int>(std::min<int64_t>(kReferenceBlock, count - k));
    compareExactBlock(first + k, &samples[u], &records[u * stride], stride, n, layout_, values_,
                      model_, cache_, acc);
  });
}

std::vector<TermStats> BrdfComparer::finish() const {
  std::vector<TermStats> out;
  for (const auto& t : total_) out.push_back(t.finish());
  return out;
}

void BrdfComparer::keepOutcomeOnly() {
  for (auto& t : total_) t.keepOutcomeOnly();
}

std::vector<AccumulatorState> BrdfComparer::states() const {
  std::vector<AccumulatorState> out;
  for (const auto& t : total_) out.push_back(t.state());
  return out;
}

}  // namespace pbrcheck::check
