// referenceBlock in SIMD lanes: the rows' references (check/brdf_term_rows.h) instantiated over
// GlslFloatLanes of AVX2's four doubles. This file alone is compiled with -mavx2 (and without
// -mfma, so that no product and sum is fused); check/reference_block.cpp calls it only where the
// CPU reports AVX2.
#include <xsimd/xsimd.hpp>

#include <algorithm>

// First: a row's qualified call (ref::dot) finds the overloads declared before the row's template.
#include "reference/glsl_float_lanes.h"
// clang-format off
#include "check/brdf_term_rows.h"
#include "check/reference_block.h"
// clang-format on

namespace pbrcheck::check::detail {
namespace {

using G = ref::GlslFloat;
using L = ref::GlslFloatLanes<xsimd::avx2>;
static_assert(L::kLanes == static_cast<size_t>(kReferenceBlock));

}  // namespace

bool referenceLanesBuilt() { return true; }

void referenceBlockInLanes(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                           const BrdfTermLayout& layout, const ref::BrdfModel& model,
                           const std::vector<bool>& evaluate, const BlockValueLayout& where,
                           G* values) {
  // A short block repeats its last configuration in the lanes it does not fill.
  const BrdfSample* lane_sample[kReferenceBlock];
  const glm::vec4* lane_record[kReferenceBlock];
  for (int j = 0; j < kReferenceBlock; ++j) {
    lane_sample[j] = s[std::min(j, n - 1)];
    lane_record[j] = record[std::min(j, n - 1)];
  }
  SharedTerms<L> shared;
  const TermInputsOf<L> in =
      termInputsOf<L>(lane_sample, lane_record, layout.intermediates(), model, &shared);
  for (size_t t = 0; t < layout.terms.size(); ++t) {
    if (!evaluate[t]) continue;
    const BrdfTerm& term = *layout.terms[t];
    const size_t components = term.components.size();
    L own[16], r[16];
    if (term.reads_own_values)
      for (size_t k = 0; k < components; ++k)
        own[k] = lanes_of::gather<L>([&](size_t j) {
          return G(double(lane_record[j][layout.first_slot[t] + static_cast<int>(k / 4)][k % 4]));
        });
    rowReference<L>(term.name)(in, own, r);
    for (size_t k = 0; k < components; ++k) {
      G lane[kReferenceBlock];
      r[k].toLanes(lane);
      for (int j = 0; j < n; ++j)
        values[static_cast<size_t>(j) * where.per_configuration + where.first[t] + k] = lane[j];
    }
  }
}

}  // namespace pbrcheck::check::detail
