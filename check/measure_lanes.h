// measureRow (check/value_measures.h) in SIMD lanes: measureValue's operations on a batch of values
// at once, in the same order, a branch there a per-lane select here, std::max's semantics kept
// ((a < b) ? b : a). The histogram bin is errorBin's approximation (check/error_bins.cpp) with the
// table read by a gather; a value within the margin of a bin's edge, or subnormal or infinite,
// takes errorBin itself. Included by the files compiled for one instruction set each
// (check/reference_lanes_*.cpp).
#pragma once

#include <immintrin.h>
#include <xsimd/xsimd.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "check/value_measures.h"

namespace pbrcheck::check::detail {

// The bools of 8 lanes from their mask's bits: byte j of kLaneBytes[m] is bit j of m (little
// endian: byte 0 first in memory).
inline constexpr auto kLaneBytes = [] {
  std::array<uint64_t, 256> t{};
  for (uint64_t m = 0; m < 256; ++m)
    for (int j = 0; j < 8; ++j) t[m] |= ((m >> j) & 1) << (8 * j);
  return t;
}();
static_assert(std::endian::native == std::endian::little);

template <class Arch>
struct MeasureLanes {
  using B = xsimd::batch<double, Arch>;
  using I = xsimd::batch<uint64_t, Arch>;
  using Index = xsimd::batch<int64_t, Arch>;
  using M = xsimd::batch_bool<double, Arch>;
  static constexpr int kLanes = static_cast<int>(B::size);
  static_assert(std::is_same_v<Arch, xsimd::avx2> || std::is_same_v<Arch, xsimd::avx512f>);

  static B stdMax(B a, B b) { return xsimd::select(a < b, b, a); }
  static M isFinite(B x) { return xsimd::abs(x) < B(INFINITY); }
  static M isNan(B x) { return xsimd::isnan(x); }  // not x != x: xsimd's != is ordered
  // Bit j set where lane j is.
  static uint64_t bits(M m) {
    if constexpr (std::is_same_v<Arch, xsimd::avx512f>)
      return static_cast<__mmask8>(m);
    else
      return static_cast<uint64_t>(_mm256_movemask_pd(m));
  }
  static B fromBits(I i) { return xsimd::bitwise_cast<B>(i); }
  static I toBits(B x) { return xsimd::bitwise_cast<I>(x); }

  // errorBin(r) where the approximation decides it; `exact` marks the lanes that need errorBin.
  static B bin(B r, const ErrorBins& bins, M& exact) {
    const I bits = toBits(r);
    // The exponent and the mantissa's low bits as doubles without a conversion: 2^52 + e - (2^52 +
    // 1023), and 1 + low 2^-44 - 1, both exact.
    const I biased = bits >> 52;
    const B exponent = fromBits(biased | I(0x4330000000000000)) - B(0x1p52 + 1023.0);
    const I index = (bits >> (52 - kLog2TableBits)) & I(uint64_t{kLog2TableSize - 1});
    const I low = bits & I((uint64_t{1} << (52 - kLog2TableBits)) - 1);
    const B d = fromBits((low << kLog2TableBits) | I(0x3ff0000000000000)) - B(1.0);
    const B t0 = B::gather(kLog2Table.data(), xsimd::bitwise_cast<Index>(index));
    const B t1 = B::gather(kLog2Table.data() + 1, xsimd::bitwise_cast<Index>(index));
    const B log10 = (exponent + t0 + (t1 - t0) * d) * B(kLog10Of2);
    const B q = B(1.0) + (log10 - B(static_cast<double>(bins.min_exponent))) *
                             B(static_cast<double>(bins.per_decade));
    const auto last = static_cast<double>(bins.last);
    const M below = q<B(1.0 - kEdgeMargin), above = q> B(last + kEdgeMargin);
    const B n = xsimd::floor(q), f = q - n;
    const M edge = (f < B(kEdgeMargin)) || (f > B(1.0 - kEdgeMargin));
    const M normal = (r >= B(0x1p-1022)) && (r < B(INFINITY));
    exact = (r > B(0.0)) && (!normal || (!below && !above && edge));
    return xsimd::select(r > B(0.0), xsimd::select(below, B(1.0), xsimd::select(above, B(last), n)),
                         B(0.0));
  }

  // RowSummary in lanes: counts by the lanes' bits, maxima lane by lane.
  struct Summary {
    RowSummary counts;
    B max[RowSummary::kMaxima];
    Summary() {
      for (B& m : max) m = B(0.0);
    }
    void counted(RowSummary::Count c, M m) { counts.count[c] += __builtin_popcountll(bits(m)); }
    void larger(RowSummary::Maximum k, B x, M where) {
      max[k] = xsimd::select(where, stdMax(max[k], x), max[k]);
    }
    RowSummary reduced() const {
      RowSummary r = counts;
      alignas(64) double lanes[kLanes];
      for (int k = 0; k < RowSummary::kMaxima; ++k) {
        max[k].store_aligned(lanes);
        for (int j = 0; j < kLanes; ++j) r.max[k] = std::max(r.max[k], lanes[j]);
      }
      return r;
    }
  };

  // Whole numbers (bins) converted exactly.
  static void storeBins(B bins, int32_t* to) {
    if constexpr (std::is_same_v<Arch, xsimd::avx512f>)
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(to), _mm512_cvttpd_epi32(bins));
    else
      _mm_storeu_si128(reinterpret_cast<__m128i*>(to), _mm256_cvttpd_epi32(bins));
  }

  // ulpDistance(float(gpu), float(value)) as a double (exact: below 2^33).
  static B ulpDistance(B gpu, B value) {
    const auto ordered = [](B x) {  // the float's bits, negative ones mirrored below zero
      if constexpr (std::is_same_v<Arch, xsimd::avx512f>) {
        const __m256i i = _mm256_castps_si256(_mm512_cvtpd_ps(x));
        const __m256i mirrored = _mm256_sub_epi32(_mm256_set1_epi32(INT32_MIN), i);
        const __m256i negative = _mm256_cmpgt_epi32(_mm256_setzero_si256(), i);
        return B(_mm512_cvtepi32_pd(_mm256_blendv_epi8(i, mirrored, negative)));
      } else {
        const __m128i i = _mm_castps_si128(_mm256_cvtpd_ps(x));
        const __m128i mirrored = _mm_sub_epi32(_mm_set1_epi32(INT32_MIN), i);
        const __m128i negative = _mm_cmpgt_epi32(_mm_setzero_si128(), i);
        return B(_mm256_cvtepi32_pd(_mm_blendv_epi8(i, mirrored, negative)));
      }
    };
    return xsimd::abs(ordered(gpu) - ordered(value));
  }

  static void measure(const RowValues& in, int v, bool with_bias, RowMeasures& out, Summary& sum) {
    const auto u = static_cast<size_t>(v);
    const B gpu = B::load_aligned(in.gpu + u), value = B::load_aligned(in.value + u);
    const B bound = B::load_aligned(in.bound + u), bias = B::load_aligned(in.bias + u);
    const M finite = isFinite(value) && isFinite(gpu);
    // Both NaN, or the same infinity.
    const M agree =
        !isFinite(value) && ((isNan(value) && isNan(gpu)) || (!isNan(value) && gpu == value));
    const B non_finite = xsimd::select(agree, B(0.0), B(INFINITY));
    const B err = xsimd::abs(gpu - value), abs_value = xsimd::abs(value);
    const B ratio = err / (B(kBoundSafetyFactor) * bound + B(ref::kFltMin));
    const B relative =
        xsimd::select(finite, err / stdMax(abs_value, B(kRelativeErrorFloor)), non_finite);
    const B measured_ratio = xsimd::select(finite, ratio, non_finite);
    measured_ratio.store_aligned(out.ratio + u);
    relative.store_aligned(out.relative + u);
    const B measured_absolute = xsimd::select(finite, err, non_finite);
    measured_absolute.store_aligned(out.absolute + u);

    const B beta = stdMax(bias / abs_value, B(ref::kRoundingBias));
    const M kept = finite && (abs_value >= B(kRelativeErrorFloor)) &&
                   (beta <= B(kBiasConditionLimit)) && M(with_bias);
    const B e = (gpu - value) / value, w = B(1.0) / beta;
    const B w2 = w * w, w2e = w2 * e;
    const B terms[kBiasTerms] = {w, w * e, w2, w2e, w2e * e, w * beta};
    for (int t = 0; t < kBiasTerms; ++t)
      xsimd::select(kept, terms[t], B(-0.0)).store_aligned(out.bias_terms[t] + u);

    using S = RowSummary;
    const M all(true);
    sum.counted(S::kGpuNan, isNan(gpu));
    sum.counted(S::kGpuInf, xsimd::abs(gpu) == B(INFINITY));
    sum.counted(S::kRefNan, isNan(value));
    sum.counted(S::kRefInf, abs_value == B(INFINITY));
    sum.counted(S::kUnbounded, !isFinite(bound));
    sum.counted(S::kFailures, measured_ratio > B(1.0));
    sum.counted(S::kKept, kept);
    sum.larger(S::kRatio, measured_ratio, all);
    sum.larger(S::kRelative, relative, all);
    sum.larger(S::kAbsolute, measured_absolute, all);
    sum.larger(S::kRelativeNonFinite, relative, !finite);
    sum.larger(S::kAbsoluteFinite, err, finite);
    const M in_range = finite && abs_value >= B(kRelativeErrorFloor) && abs_value < B(3.4e38);
    // Out of range a lane's float conversion is not used (and may overflow: no trap).
    sum.larger(S::kUlp, ulpDistance(gpu, xsimd::select(in_range, value, B(0.0))), in_range);

    M exact;
    storeBins(bin(relative, kRelativeErrorBins, exact), out.bin + u);
    std::memcpy(out.finite + u, &kLaneBytes[bits(finite)], kLanes);
    std::memcpy(out.kept + u, &kLaneBytes[bits(kept)], kLanes);
    for (uint64_t near_edge = bits(exact); near_edge != 0; near_edge &= near_edge - 1) {
      const auto j = static_cast<size_t>(__builtin_ctzll(near_edge));
      out.bin[u + j] = static_cast<int32_t>(errorBin(out.relative[u + j], kRelativeErrorBins));
    }
  }
};

// The values [0, n - n % lanes) of `in`; returns how many.
template <class Arch>
int measureRowInLanes(const RowValues& in, bool with_bias, RowMeasures& out) {
  constexpr int kLanes = MeasureLanes<Arch>::kLanes;
  const int whole = in.n - in.n % kLanes;
  typename MeasureLanes<Arch>::Summary sum;
  for (int v = 0; v < whole; v += kLanes) MeasureLanes<Arch>::measure(in, v, with_bias, out, sum);
  out.summary = sum.reduced();
  return whole;
}

}  // namespace pbrcheck::check::detail
