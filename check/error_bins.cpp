#include "check/error_bins.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace pbrcheck::check {

namespace detail {
// log2(1 + i/256), i = 0 ... 256 (at load: no guard on each use).
const std::array<double, kLog2TableSize + 1> kLog2Table = [] {
  std::array<double, kLog2TableSize + 1> t{};
  for (size_t i = 0; i <= kLog2TableSize; ++i)
    t[i] = std::log2(1.0 + static_cast<double>(i) / kLog2TableSize);
  return t;
}();
}  // namespace detail

namespace {

using detail::kEdgeMargin;
using detail::kLog10Of2;
using detail::kLog2Table;
using detail::kLog2TableBits;

// log10 of a normal, finite r > 0: its exponent plus log2(1 + f) of its mantissa, linear between
// the table's points (at most h^2 / 8 max|d^2/df^2 log2(1 + f)| = 2.8e-6 off in log2, h = 1/256).
double approximateLog10(double r) {
  const auto bits = std::bit_cast<uint64_t>(r);
  const int exponent = static_cast<int>(bits >> 52) - 1023;
  const uint64_t mantissa = bits & ((uint64_t{1} << 52) - 1);
  const size_t i = static_cast<size_t>(mantissa >> (52 - kLog2TableBits));
  // Through int64_t: SSE2 converts a signed integer in one instruction, an unsigned in several.
  const auto low = static_cast<int64_t>(mantissa & ((uint64_t{1} << (52 - kLog2TableBits)) - 1));
  const double d = static_cast<double>(low) * 0x1p-44;
  const auto& t = kLog2Table;
  return (exponent + t[i] + (t[i + 1] - t[i]) * d) * kLog10Of2;
}

}  // namespace

size_t errorBinByLog10(double r, const ErrorBins& bins) {
  const double position = (std::log10(r) - bins.min_exponent) * bins.per_decade;
  // Clamped before the conversion: an infinite relative error goes to the last bin, and converting
  // inf to size_t would be undefined.
  const double last = static_cast<double>(bins.last);
  return position < 0.0 ? 1 : static_cast<size_t>(std::min(last, 1.0 + position));
}

size_t errorBin(double r, const ErrorBins& bins) {
  if (!(r >= 0x1p-1022 && r < INFINITY)) return errorBinByLog10(r, bins);  // subnormal, inf
  const double q = 1.0 + (approximateLog10(r) - bins.min_exponent) * bins.per_decade;
  if (q < 1.0 - kEdgeMargin) return 1;  // below the first edge
  if (q > static_cast<double>(static_cast<int64_t>(bins.last)) + kEdgeMargin) return bins.last;
  const auto n = static_cast<int64_t>(q);  // q > 0: its floor
  const double f = q - static_cast<double>(n);
  if (f < kEdgeMargin || f > 1.0 - kEdgeMargin) return errorBinByLog10(r, bins);  // near an edge
  return static_cast<size_t>(n);
}

}  // namespace pbrcheck::check
