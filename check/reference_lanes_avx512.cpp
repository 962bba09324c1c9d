// referenceBlock and measureRow in the lanes of avx512f (check/reference_lanes.h,
// check/measure_lanes.h).
#include "check/measure_lanes.h"
#include "check/reference_lanes.h"

namespace pbrcheck::check::detail {

void referenceBlockAvx512(const BrdfSample* const* s, const glm::vec4* const* record, int n,
                          const BrdfTermLayout& layout, const ref::BrdfModel& model,
                          const BlockNeeds& needs, const BlockValueLayout& where,
                          ref::GlslFloat* values) {
  referenceBlockInLanes<xsimd::avx512f>(s, record, n, layout, model, needs, where, values);
}

int measureRowAvx512(const RowValues& in, bool with_bias, RowMeasures& out) {
  return measureRowInLanes<xsimd::avx512f>(in, with_bias, out);
}

}  // namespace pbrcheck::check::detail
