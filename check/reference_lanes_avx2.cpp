// referenceBlock in the lanes of avx2 (check/reference_lanes.h).
#include "check/reference_lanes.h"

namespace pbrcheck::check::detail {

void referenceBlockAvx2(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                        const BrdfTermLayout& layout, const ref::BrdfModel& model,
                        const std::bitset<kMaxBlockRows>& rows, const BlockValueLayout& where,
                        ref::GlslFloat* values) {
  referenceBlockInLanes<xsimd::avx2>(s, record, n, layout, model, rows, where, values);
}

}  // namespace pbrcheck::check::detail
