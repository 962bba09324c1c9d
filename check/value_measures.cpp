#include "check/value_measures.h"

#include <algorithm>
#include <cmath>

#include "check/reference_block.h"
#include "check/term_stats.h"

namespace pbrcheck::check {
namespace {

bool sameNonFinite(double gpu, double ref) {
  if (std::isnan(ref)) return std::isnan(gpu);
  return gpu == ref;  // same-signed infinity
}

// The bias statistic's terms (docs/TOLERANCES.md, "Bias"); a value left out adds -0.0, the exact
// identity of +: x + -0.0 is x, bit for bit, for every x (+0.0 and -0.0 too), so the sums are
// those of the kept values alone, without a branch that the data would mispredict.
void measureBias(double gpu, const ref::GlslFloat& r, ValueMeasure& m) {
  // Every operation allows kRoundingBias: no value's bias bound is below it.
  const double beta = std::max(r.bias / std::abs(r.value), ref::kRoundingBias);
  m.kept = std::abs(r.value) >= kRelativeErrorFloor && beta <= kBiasConditionLimit;
  const double e = (gpu - r.value) / r.value, w = 1.0 / beta;
  const auto kept_or_none = [&m](double x) { return m.kept ? x : -0.0; };
  m.bias_terms = {kept_or_none(w),         kept_or_none(w * e),         kept_or_none(w * w),
                  kept_or_none(w * w * e), kept_or_none(w * w * e * e), kept_or_none(w * beta)};
}

}  // namespace

ValueMeasure measureValue(float gpu_f, const ref::GlslFloat& ref_in, bool with_bias) {
  const double gpu = gpu_f;
  ref::GlslFloat r = ref_in;
  if (std::isnan(r.bound)) r.bound = INFINITY;  // no bound known: never a failure
  ValueMeasure m{};
  m.bias_terms.fill(-0.0);
  m.finite = std::isfinite(r.value) && std::isfinite(gpu);
  if (!m.finite) {
    const bool agree = !std::isfinite(r.value) && sameNonFinite(gpu, r.value);
    m.ratio = m.relative = m.absolute = agree ? 0.0 : INFINITY;
  } else {
    const double err = std::abs(gpu - r.value);
    m.ratio = err / (kBoundSafetyFactor * r.bound + ref::kFltMin);
    m.relative = err / std::max(std::abs(r.value), kRelativeErrorFloor);
    m.absolute = err;
    if (with_bias) measureBias(gpu, r, m);
  }
  // Bin 0 holds the exact zeros; an infinite relative error (a NaN where the reference is finite)
  // goes to the last.
  m.bin = m.relative > 0.0 ? static_cast<int32_t>(errorBin(m.relative, kRelativeErrorBins)) : 0;
  return m;
}

void RowSummary::add(double gpu, double value, double bound, const ValueMeasure& m) {
  const auto counted = [this](Count c, bool x) { count[c] += x ? 1 : 0; };
  const auto larger = [this](Maximum k, double x) { max[k] = std::max(max[k], x); };
  counted(kGpuNan, std::isnan(gpu));
  counted(kGpuInf, std::isinf(gpu));
  counted(kRefNan, std::isnan(value));
  counted(kRefInf, std::isinf(value));
  counted(kUnbounded, !std::isfinite(bound));
  counted(kFailures, m.ratio > 1.0);
  counted(kKept, m.kept);
  larger(kRatio, m.ratio);
  larger(kRelative, m.relative);
  larger(kAbsolute, m.absolute);
  if (!m.finite) {
    larger(kRelativeNonFinite, m.relative);
    return;
  }
  larger(kAbsoluteFinite, m.absolute);
  if (std::abs(value) >= kRelativeErrorFloor && std::abs(value) < 3.4e38)
    larger(kUlp,
           static_cast<double>(ulpDistance(static_cast<float>(gpu), static_cast<float>(value))));
}

void measureRow(const RowValues& in, bool with_bias, RowMeasures& out) {
  int done = 0;
  out.summary = RowSummary{};
#if defined(PBRCHECK_REFERENCE_LANES)
  if (referenceIsa() == ReferenceIsa::kAvx512) done = detail::measureRowAvx512(in, with_bias, out);
  if (referenceIsa() == ReferenceIsa::kAvx2) done = detail::measureRowAvx2(in, with_bias, out);
#endif
  for (int v = done; v < in.n; ++v) {
    const auto u = static_cast<size_t>(v);
    ref::GlslFloat r;
    r.value = in.value[u];
    r.bound = in.bound[u];
    r.bias = in.bias[u];
    const ValueMeasure m = measureValue(static_cast<float>(in.gpu[u]), r, with_bias);
    out.set(v, m);
    out.summary.add(in.gpu[u], in.value[u], in.bound[u], m);
  }
}

}  // namespace pbrcheck::check
