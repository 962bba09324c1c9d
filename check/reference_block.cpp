#include "check/reference_block.h"

#include <atomic>
#include <cstdlib>
#include <string>

#include "io/error.h"

namespace pbrcheck::check {

namespace {

using G = ref::GlslFloat;

bool cpuHas(ReferenceIsa isa) {
#if defined(PBRCHECK_REFERENCE_LANES) && defined(__x86_64__) && defined(__GNUC__)
  // libgcc's check includes the operating system's support of the registers' state (XCR0).
  if (isa == ReferenceIsa::kAvx2) return __builtin_cpu_supports("avx2");
  if (isa == ReferenceIsa::kAvx512) return __builtin_cpu_supports("avx512f");
#endif
  return isa == ReferenceIsa::kScalar;
}

// The fastest this CPU has, or the one PBRCHECK_REFERENCE_ISA names (scalar, avx2, avx512): a
// name that is none of them, or a set the CPU lacks, is an input error.
ReferenceIsa initialIsa() {
  const auto available = availableReferenceIsas();
  const char* chosen = std::getenv("PBRCHECK_REFERENCE_ISA");
  if (!chosen || !*chosen) return available.back();
  std::string names;
  for (ReferenceIsa isa : available) {
    if (name(isa) == chosen) return isa;
    names += (names.empty() ? "" : ", ") + std::string(name(isa));
  }
  throw InputError("PBRCHECK_REFERENCE_ISA=" + std::string(chosen) +
                   ": not an instruction set this CPU and build run the reference in (" + names +
                   ")");
}

std::atomic<ReferenceIsa>& current() {
  static std::atomic<ReferenceIsa> isa{initialIsa()};
  return isa;
}

detail::ReferenceBlockFn lanesOf(ReferenceIsa isa) {
#if defined(PBRCHECK_REFERENCE_LANES)
  if (isa == ReferenceIsa::kAvx2) return &detail::referenceBlockAvx2;
  if (isa == ReferenceIsa::kAvx512) return &detail::referenceBlockAvx512;
#endif
  (void)isa;
  return nullptr;
}

}  // namespace

std::string_view name(ReferenceIsa isa) {
  switch (isa) {
    case ReferenceIsa::kAvx2:
      return "avx2";
    case ReferenceIsa::kAvx512:
      return "avx512";
    case ReferenceIsa::kScalar:
      break;
  }
  return "scalar";
}

std::vector<ReferenceIsa> availableReferenceIsas() {
  std::vector<ReferenceIsa> out;
  for (ReferenceIsa isa : {ReferenceIsa::kScalar, ReferenceIsa::kAvx2, ReferenceIsa::kAvx512})
    if (cpuHas(isa)) out.push_back(isa);
  return out;
}

ReferenceIsa referenceIsa() { return current().load(std::memory_order_relaxed); }

ReferenceIsa setReferenceIsa(ReferenceIsa isa) {
  return current().exchange(cpuHas(isa) ? isa : ReferenceIsa::kScalar);
}

BlockValueLayout::BlockValueLayout(const BrdfTermLayout& layout) {
  for (const BrdfTerm* t : layout.terms) {
    first.push_back(per_configuration);
    per_configuration += t->components.size();
  }
}

void referenceBlock(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                    const BrdfTermLayout& layout, const ref::BrdfModel& model,
                    const BlockNeeds& needs, const BlockValueLayout& where, G* values) {
  if (const detail::ReferenceBlockFn lanes = lanesOf(referenceIsa())) {
    lanes(s, record, n, layout, model, needs, where, values);
    return;
  }
  for (int j = 0; j < n; ++j) {
    const auto& need = needs[static_cast<size_t>(j)];
    if (need.none()) continue;
    SharedTerms<G> shared;
    const BrdfTermInputs in =
        termInputsOf<G>(&s[j], &record[j], layout.intermediates(), model, &shared);
    for (size_t t = 0; t < layout.terms.size(); ++t) {
      if (!need[t]) continue;
      const float* own = &record[j][layout.first_slot[t]][0];
      layout.terms[t]->reference(
          in, own, values + static_cast<size_t>(j) * where.per_configuration + where.first[t]);
    }
  }
}

}  // namespace pbrcheck::check
