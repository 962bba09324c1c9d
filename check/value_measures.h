// The measures of a value's error that an equivalence row accumulates (check/term_stats.h): its
// err/tol ratio, relative and absolute error, histogram bin and its terms of the bias statistic,
// for one value (measureValue) or for one row's values of a block of configurations at once
// (measureRow: in the SIMD lanes of check/measure_lanes.h where the CPU has them, bit for bit
// measureValue's for every value). The accumulator then takes them in order.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "check/error_bins.h"
#include "reference/glsl_float.h"

namespace pbrcheck::check {

// A GPU value passes when |gpu - ref| <= kBoundSafetyFactor * bound + FLT_MIN, where `bound` is
// what GLSL 4.60 §4.7.1 lets an fp32 evaluation of the reference's own sequence of operations be
// off by. The factor 2 allows for a compiler that contracts a*b + c into an fma or reorders a
// product, which changes the rounding but not its size; the flush-to-zero of denormals is the
// FLT_MIN. Nothing here is tuned to the GPU at hand.
inline constexpr double kBoundSafetyFactor = 2.0;

// Relative errors are |gpu - ref| / max(|ref|, kRelativeErrorFloor): values below the floor are
// measured absolutely, and ULP distances are only counted above it.
inline constexpr double kRelativeErrorFloor = 1e-6;

// Values whose bias bound exceeds this fraction of themselves (an ill-conditioned point: a clamp
// at its kink, a cancellation) are left out of the bias statistic; the per-value check covers them.
inline constexpr double kBiasConditionLimit = 0x1p-16;

// Relative errors in bins of 1/64 decade over [1e-16, 1e4], with a bin for exact zeros first and
// one for everything above last: the p99 in constant memory, merged by addition.
inline constexpr ErrorBins kRelativeErrorBins{-16, 64, (4 - -16) * 64 + 1};

// The bias statistic's terms of one value (docs/TOLERANCES.md, "Bias"): w, w e, w^2, w^2 e, w^2 e^2
// and w beta, for e = (gpu - ref) / ref and w = 1 / beta, beta its relative bias bound.
enum BiasTerm { kW, kWE, kW2, kW2E, kW2E2, kWBeta, kBiasTerms };

struct ValueMeasure {
  double ratio;     // |gpu - ref| / allowed (0 where both are the same non-finite value, else inf)
  double relative;  // |gpu - ref| / max(|ref|, floor), with ratio's non-finite cases
  double absolute;  // |gpu - ref|, the same
  int32_t bin;      // of `relative` among kRelativeErrorBins (0: exact)
  bool finite;      // both values finite
  bool kept;        // in the bias statistic (finite, well-conditioned, the row checks bias)
  std::array<double, kBiasTerms> bias_terms;  // -0.0 where not kept: the identity of +
};

// `bound` NaN (no bound known) is taken as infinite.
ValueMeasure measureValue(float gpu, const ref::GlslFloat& ref, bool with_bias);

// One row's values for a block of configurations, in the order the accumulator takes them: in runs,
// each the consecutive components of one configuration (one push), which share its sample index
// and error profile bins.
inline constexpr int kMaxRowValues = 1024;
struct RowValues {
  struct Run {
    int64_t sample;
    int32_t first;                  // its first value
    int32_t component;              // the first value's component (the others follow it)
    int8_t roughness_bin, NoV_bin;  // the error profiles' (-1: none)
  };
  int n = 0;
  alignas(64) double gpu[kMaxRowValues];
  alignas(64) double value[kMaxRowValues];
  alignas(64) double bound[kMaxRowValues];  // NaN made infinite
  alignas(64) double bias[kMaxRowValues];
  int runs = 0;
  Run run[kMaxRowValues];

  void clear() { n = runs = 0; }
  // The components of configuration i: gpu[k] against ref[k], k < components.
  template <class Gpu>
  void push(int64_t i, int components, const Gpu& gpu_of, const ref::GlslFloat* ref,
            int8_t roughness, int8_t NoV) {
    if (components <= 0) return;
    const auto first = static_cast<size_t>(n);
    for (int k = 0; k < components; ++k) {
      const size_t v = first + static_cast<size_t>(k);
      const ref::GlslFloat& r = ref[k];
      gpu[v] = gpu_of(k);
      value[v] = r.value;
      bound[v] = std::isnan(r.bound) ? INFINITY : r.bound;
      bias[v] = r.bias;
    }
    run[runs++] = Run{i, static_cast<int32_t>(first), 0, roughness, NoV};
    n = static_cast<int>(first) + components;
  }
  // The run that value v is in, and its sample and component.
  const Run& runOf(int v) const {
    int lo = 0, hi = runs - 1;  // the last run whose first value is at or before v
    while (lo < hi) {
      const int mid = (lo + hi + 1) / 2;
      if (run[mid].first <= v)
        lo = mid;
      else
        hi = mid - 1;
    }
    return run[lo];
  }
  int64_t sampleOf(int v) const { return runOf(v).sample; }
  int componentOf(int v) const {
    const Run& r = runOf(v);
    return r.component + (v - r.first);
  }
  int runEnd(int r) const { return r + 1 < runs ? run[r + 1].first : n; }
};

// What a row's values add to the accumulator's counts and maxima, which no order changes (every
// measure is +0, positive or +inf, never NaN, so that their maxima are the same in any order).
struct RowSummary {
  enum Count { kGpuNan, kGpuInf, kRefNan, kRefInf, kUnbounded, kFailures, kKept, kCounts };
  enum Maximum {
    kRatio,
    kRelative,
    kRelativeNonFinite,  // of the non-finite pairs only
    kAbsolute,
    kAbsoluteFinite,  // of the finite pairs only
    kUlp,             // ulpDistance of the finite pairs with kRelativeErrorFloor <= |ref| < 3.4e38
    kMaxima
  };
  std::array<int64_t, kCounts> count{};
  std::array<double, kMaxima> max{};
  void add(double gpu, double value, double bound, const ValueMeasure& m);
};

struct RowMeasures {
  RowSummary summary;
  alignas(64) double ratio[kMaxRowValues];
  alignas(64) double relative[kMaxRowValues];
  alignas(64) double absolute[kMaxRowValues];
  alignas(64) double bias_terms[kBiasTerms][kMaxRowValues];
  int32_t bin[kMaxRowValues];
  bool finite[kMaxRowValues], kept[kMaxRowValues];

  ValueMeasure operator[](int v) const {
    const auto u = static_cast<size_t>(v);
    ValueMeasure m{ratio[u], relative[u], absolute[u], bin[u], finite[u], kept[u], {}};
    for (int t = 0; t < kBiasTerms; ++t) m.bias_terms[t] = bias_terms[t][u];
    return m;
  }
  void set(int v, const ValueMeasure& m) {
    const auto u = static_cast<size_t>(v);
    ratio[u] = m.ratio;
    relative[u] = m.relative;
    absolute[u] = m.absolute;
    bin[u] = m.bin;
    finite[u] = m.finite;
    kept[u] = m.kept;
    for (int t = 0; t < kBiasTerms; ++t) bias_terms[t][u] = m.bias_terms[t];
  }
};

// measureValue of every value of `in`, by the instruction set the reference uses
// (check/reference_block.h: referenceIsa()).
void measureRow(const RowValues& in, bool with_bias, RowMeasures& out);

namespace detail {
// The lanes' implementations (check/measure_lanes.h), where built: values [0, n - n % lanes).
int measureRowAvx2(const RowValues& in, bool with_bias, RowMeasures& out);
int measureRowAvx512(const RowValues& in, bool with_bias, RowMeasures& out);
}  // namespace detail

}  // namespace pbrcheck::check
