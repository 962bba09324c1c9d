#include "check/brdf_reference_cache.h"

#include <algorithm>
#include <cstring>

namespace pbrcheck::check {
namespace {

// The slots [first, end) of the row that starts at `first_slot` (an intermediate's).
std::pair<int, int> rowSlots(const BrdfTermLayout& layout, int first_slot) {
  for (size_t t = 0; t < layout.terms.size(); ++t)
    if (layout.first_slot[t] == first_slot)
      return {first_slot, first_slot + layout.terms[t]->slots()};
  return {first_slot, layout.slots};  // not a row's start: every slot after it
}

size_t componentsOf(const BrdfTermLayout& layout) {
  size_t n = 0;
  for (const auto* t : layout.terms) n += t->components.size();
  return n;
}

// The slots a row's reference may read: the intermediates', and its own where it reads them.
std::vector<std::pair<int, int>> keptSlots(const BrdfTermLayout& layout) {
  std::vector<std::pair<int, int>> kept;
  for (int first : {layout.vectors_slot, layout.f0_slot, layout.light_slot})
    kept.push_back(rowSlots(layout, first));
  for (size_t t = 0; t < layout.terms.size(); ++t)
    if (layout.terms[t]->reads_own_values)
      kept.emplace_back(layout.first_slot[t], layout.first_slot[t] + layout.terms[t]->slots());
  return kept;
}

int slotCount(const std::vector<std::pair<int, int>>& ranges) {
  int n = 0;
  for (const auto& [first, end] : ranges) n += end - first;
  return n;
}

}  // namespace

int64_t BrdfReferenceCache::bytesFor(const BrdfTermLayout& layout, int64_t configurations) {
  const auto per =
      static_cast<int64_t>(static_cast<size_t>(slotCount(keptSlots(layout))) * sizeof(glm::vec4) +
                           componentsOf(layout) * (sizeof(ref::GlslFloat) + sizeof(float)) +
                           layout.terms.size() + sizeof(BrdfSample));
  return per * configurations;
}

BrdfReferenceCache::BrdfReferenceCache(const BrdfTermLayout& layout, IndexRange configurations)
    : terms_(layout.terms),
      range_(configurations),
      slots_(layout.slots),
      first_slot_(layout.first_slot),
      kept_(keptSlots(layout)),
      kept_slots_(static_cast<size_t>(slotCount(kept_))) {
  size_t next_own = 3;  // keptSlots: the three intermediates first
  for (size_t t = 0; t < layout.terms.size(); ++t) {
    own_.push_back(layout.terms[t]->reads_own_values ? next_own++ : 0);
    const BrdfTerm::Reads& r = layout.terms[t]->reads;
    reads_.push_back({r.vectors, r.f0, r.light});
    first_value_.push_back(values_per_configuration_);
    values_per_configuration_ += layout.terms[t]->components.size();
  }
  const auto n = static_cast<size_t>(range_.size());
  records_.resize(n * kept_slots_);
  values_.resize(n * values_per_configuration_);
  gpu_.resize(n * values_per_configuration_);
  samples_.resize(n);
  samples_end_ = range_.begin;
  compared_.assign(n * terms_.size(), 0);
}

bool BrdfReferenceCache::sameLayout(const BrdfTermLayout& layout) const {
  return layout.terms == terms_ && layout.slots == slots_ && layout.first_slot == first_slot_;
}

void BrdfReferenceCache::storeRecord(int64_t i, const glm::vec4* record) {
  glm::vec4* out = &records_[at(i) * kept_slots_];
  for (const auto& [first, end] : kept_) {
    std::memcpy(out, record + first, static_cast<size_t>(end - first) * sizeof(glm::vec4));
    out += end - first;
  }
}

void BrdfReferenceCache::storeRow(int64_t i, size_t t, bool compared, const float* gpu,
                                  const ref::GlslFloat* values) {
  compared_[at(i) * terms_.size() + t] = compared ? 1 : 0;
  if (!compared) return;
  const size_t at_value = at(i) * values_per_configuration_ + first_value_[t];
  const size_t n = terms_[t]->components.size();
  std::memcpy(&values_[at_value], values, n * sizeof(ref::GlslFloat));
  std::memcpy(&gpu_[at_value], gpu, n * sizeof(float));
}

bool BrdfReferenceCache::sameInputs(int64_t i, size_t t, const glm::vec4* record) const {
  if (!holds(i)) return false;
  const glm::vec4* kept = &records_[at(i) * kept_slots_];
  for (size_t r = 0; r < kept_.size(); ++r) {
    const auto [first, end] = kept_[r];
    const auto bytes = static_cast<size_t>(end - first) * sizeof(glm::vec4);
    // The intermediates row t reads (in keptSlots' order); of the rows' own slots, row t's only.
    const bool read = r < 3 ? reads_[t][r] : r == own_[t];
    if (read && std::memcmp(kept, record + first, bytes) != 0) return false;
    kept += end - first;
  }
  return true;
}

bool BrdfReferenceCache::sameRow(int64_t i, size_t t, const glm::vec4* record) const {
  if (!sameInputs(i, t, record)) return false;
  // The same inputs decide the same domain: a row not compared is not compared again.
  if (!compared(i, t)) return true;
  const glm::vec4* slots = record + first_slot_[t];
  const float* kept = &gpu_[at(i) * values_per_configuration_ + first_value_[t]];
  for (size_t k = 0; k < terms_[t]->components.size(); ++k)
    if (std::memcmp(&slots[k / 4][k % 4], &kept[k], sizeof(float)) != 0) return false;
  return true;
}

void BrdfReferenceCache::storeSamples(int64_t first, const std::vector<BrdfSample>& samples) {
  const auto n = static_cast<int64_t>(samples.size());
  if (first < range_.begin || first + n > range_.end) return;
  std::copy(samples.begin(), samples.end(), samples_.begin() + static_cast<ptrdiff_t>(at(first)));
  // Batches arrive in order: what is stored is one prefix of the range.
  if (first == samples_end_) samples_end_ = first + n;
}

bool BrdfReferenceCache::samples(int64_t first, int64_t count, std::vector<BrdfSample>& out) const {
  if (first < range_.begin || first + count > samples_end_) return false;
  const auto from = samples_.begin() + static_cast<ptrdiff_t>(at(first));
  out.assign(from, from + static_cast<ptrdiff_t>(count));
  return true;
}

bool BrdfReferenceCache::compared(int64_t i, size_t t) const {
  return compared_[at(i) * terms_.size() + t] != 0;
}

const ref::GlslFloat* BrdfReferenceCache::values(int64_t i, size_t t) const {
  return &values_[at(i) * values_per_configuration_ + first_value_[t]];
}

}  // namespace pbrcheck::check
