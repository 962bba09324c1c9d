// referenceBlock in SIMD lanes: the rows' references (check/brdf_term_rows.h) instantiated over
// GlslFloatLanes<Arch>, a block of kReferenceBlock configurations in passes of Arch's lanes.
// Included by one file per instruction set (check/reference_lanes_avx2.cpp, ..._avx512.cpp), each
// compiled for its set alone (check/CMakeLists: the flags, and why -fno-weak and
// -ffp-contract=off).
#pragma once

#include <xsimd/xsimd.hpp>

#include <algorithm>

// First: a row's qualified call (ref::dot) finds the overloads declared before the row's template.
#include "reference/glsl_float_lanes.h"
// clang-format off
#include "check/brdf_term_rows.h"
#include "check/reference_block.h"
// clang-format on

namespace pbrcheck::check::detail {

template <class Arch>
void referenceBlockInLanes(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                           const BrdfTermLayout& layout, const ref::BrdfModel& model,
                           const BlockNeeds& needs, const BlockValueLayout& where,
                           ref::GlslFloat* values) {
  using G = ref::GlslFloat;
  using L = ref::GlslFloatLanes<Arch>;
  constexpr int kLanes = static_cast<int>(L::kLanes);
  static_assert(kReferenceBlock % kLanes == 0);
  for (int pass = 0; pass * kLanes < n; ++pass) {
    const int first = pass * kLanes, count = std::min(kLanes, n - first);
    // The rows any configuration of the pass needs, evaluated in every lane.
    std::bitset<kMaxBlockRows> rows;
    for (int j = first; j < first + count; ++j) rows |= needs[static_cast<size_t>(j)];
    if (rows.none()) continue;
    // A short pass repeats its last configuration in the lanes it does not fill.
    const BrdfSample* lane_sample[kLanes];
    const glm::vec4* lane_record[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      lane_sample[j] = s[first + std::min(j, count - 1)];
      lane_record[j] = record[first + std::min(j, count - 1)];
    }
    SharedTerms<L> shared;
    const TermInputsOf<L> in =
        termInputsOf<L>(lane_sample, lane_record, layout.intermediates(), model, &shared);
    for (size_t t = 0; t < layout.terms.size(); ++t) {
      if (!rows[t]) continue;
      const BrdfTerm& term = *layout.terms[t];
      const size_t components = term.components.size();
      L own[16], r[16];
      if (term.reads_own_values)
        for (size_t k = 0; k < components; ++k)
          own[k] = lanes_of::fromFloat<L>([&](size_t j) {
            return &lane_record[j][layout.first_slot[t] + static_cast<int>(k / 4)][k % 4];
          });
      rowReference<L>(term.name)(in, own, r);
      for (size_t k = 0; k < components; ++k) {
        G lane[kLanes];
        r[k].toLanes(lane);
        for (int j = 0; j < count; ++j)
          values[static_cast<size_t>(first + j) * where.per_configuration + where.first[t] + k] =
              lane[j];
      }
    }
  }
}

}  // namespace pbrcheck::check::detail
