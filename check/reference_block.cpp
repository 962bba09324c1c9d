#include "check/reference_block.h"

#include <atomic>

namespace pbrcheck::check {

#if !defined(PBRCHECK_REFERENCE_LANES)
namespace detail {
bool referenceLanesBuilt() { return false; }
void referenceBlockInLanes(const BrdfSample* const*, const glm::vec4* const*, int,
                           const BrdfTermLayout&, const ref::BrdfModel&, const std::vector<bool>&,
                           const BlockValueLayout&, ref::GlslFloat*) {}
}  // namespace detail
#endif

namespace {

bool cpuHasLanes() {
#if defined(__x86_64__) && defined(__GNUC__)
  return detail::referenceLanesBuilt() && __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

std::atomic<bool>& inLanes() {
  static std::atomic<bool> on{cpuHasLanes()};
  return on;
}

using G = ref::GlslFloat;

}  // namespace

BlockValueLayout::BlockValueLayout(const BrdfTermLayout& layout) {
  for (const BrdfTerm* t : layout.terms) {
    first.push_back(per_configuration);
    per_configuration += t->components.size();
  }
}

bool referenceInLanes() { return inLanes().load(std::memory_order_relaxed); }

bool setReferenceInLanes(bool on) { return inLanes().exchange(on && cpuHasLanes()); }

void referenceBlock(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                    const bool* regular, const BrdfTermLayout& layout, const ref::BrdfModel& model,
                    const std::vector<bool>& evaluate, const BlockValueLayout& where, G* values) {
  if (referenceInLanes()) {
    detail::referenceBlockInLanes(s, record, n, layout, model, evaluate, where, values);
    return;
  }
  for (int j = 0; j < n; ++j) {
    if (!regular[j]) continue;
    SharedTerms<G> shared;
    const BrdfTermInputs in =
        termInputsOf<G>(&s[j], &record[j], layout.intermediates(), model, &shared);
    for (size_t t = 0; t < layout.terms.size(); ++t) {
      if (!evaluate[t]) continue;
      const float* own = &record[j][layout.first_slot[t]][0];
      layout.terms[t]->reference(
          in, own, values + static_cast<size_t>(j) * where.per_configuration + where.first[t]);
    }
  }
}

}  // namespace pbrcheck::check
