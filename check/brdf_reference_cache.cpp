#include "check/brdf_reference_cache.h"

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

bool sameBits(const glm::vec4* a, const glm::vec4* b, int first, int end) {
  return std::memcmp(a + first, b + first, static_cast<size_t>(end - first) * sizeof(glm::vec4)) ==
         0;
}

}  // namespace

int64_t BrdfReferenceCache::bytesFor(const BrdfTermLayout& layout, int64_t configurations) {
  const auto per =
      static_cast<int64_t>(static_cast<size_t>(layout.slots) * sizeof(glm::vec4) +
                           componentsOf(layout) * sizeof(ref::GlslFloat) + layout.terms.size());
  return per * configurations;
}

BrdfReferenceCache::BrdfReferenceCache(const BrdfTermLayout& layout, IndexRange configurations)
    : terms_(layout.terms), range_(configurations), slots_(layout.slots) {
  for (int first : {layout.vectors_slot, layout.f0_slot, layout.light_slot})
    input_slots_.push_back(rowSlots(layout, first));
  for (size_t t = 0; t < layout.terms.size(); ++t) {
    first_slot_.push_back(layout.first_slot[t]);
    slot_count_.push_back(layout.terms[t]->slots());
    first_value_.push_back(values_per_configuration_);
    values_per_configuration_ += layout.terms[t]->components.size();
  }
  const auto n = static_cast<size_t>(range_.size());
  records_.resize(n * static_cast<size_t>(slots_));
  values_.resize(n * values_per_configuration_);
  compared_.assign(n * terms_.size(), 0);
}

bool BrdfReferenceCache::sameLayout(const BrdfTermLayout& layout) const {
  return layout.terms == terms_ && layout.slots == slots_ && layout.first_slot == first_slot_;
}

void BrdfReferenceCache::storeRecord(int64_t i, const glm::vec4* record) {
  std::memcpy(&records_[at(i) * static_cast<size_t>(slots_)], record,
              static_cast<size_t>(slots_) * sizeof(glm::vec4));
}

void BrdfReferenceCache::storeRow(int64_t i, size_t t, bool compared,
                                  const ref::GlslFloat* values) {
  compared_[at(i) * terms_.size() + t] = compared ? 1 : 0;
  if (!compared) return;
  std::memcpy(&values_[at(i) * values_per_configuration_ + first_value_[t]], values,
              terms_[t]->components.size() * sizeof(ref::GlslFloat));
}

bool BrdfReferenceCache::sameInputs(int64_t i, size_t t, const glm::vec4* record) const {
  if (!holds(i)) return false;
  const glm::vec4* kept = &records_[at(i) * static_cast<size_t>(slots_)];
  for (const auto& [first, end] : input_slots_)
    if (!sameBits(kept, record, first, end)) return false;
  return !terms_[t]->reads_own_values ||
         sameBits(kept, record, first_slot_[t], first_slot_[t] + slot_count_[t]);
}

bool BrdfReferenceCache::compared(int64_t i, size_t t) const {
  return compared_[at(i) * terms_.size() + t] != 0;
}

const ref::GlslFloat* BrdfReferenceCache::values(int64_t i, size_t t) const {
  return &values_[at(i) * values_per_configuration_ + first_value_[t]];
}

}  // namespace pbrcheck::check
