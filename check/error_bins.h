// The histogram bin of a relative error (TermAccumulator's p99): 1 + floor((log10 r - e0) n), n
// bins per decade above 10^e0, bin 1 for everything below and `last` for everything above.
#pragma once

#include <array>
#include <cstddef>

namespace pbrcheck::check {

struct ErrorBins {
  int min_exponent;  // e0: the first bin's lower edge is 10^e0
  int per_decade;    // n
  size_t last;       // the bin of everything at and above the last edge
};

// The definition, by log10, for r > 0 (inf included).
size_t errorBinByLog10(double r, const ErrorBins& bins);

// The same bin, without log10 where r is not within 10^-3 of a bin's edge: log2 of r from its
// exponent and a table of log2(1 + i/256) interpolated (error below 6e-5 of a bin, against
// glibc's log10 within 2 ULP, 10^-12 of a bin), and by log10 near an edge, so always the same bin.
size_t errorBin(double r, const ErrorBins& bins);

namespace detail {
// errorBin's approximation, for its SIMD lanes (check/measure_lanes.h).
inline constexpr int kLog2TableBits = 8;
inline constexpr size_t kLog2TableSize = size_t{1} << kLog2TableBits;
inline constexpr double kLog10Of2 = 0.30102999566398119521;
// Where the approximate position must lie from an integer for its floor to be the exact one's.
inline constexpr double kEdgeMargin = 1e-3;
extern const std::array<double, kLog2TableSize + 1> kLog2Table;  // log2(1 + i / 256)
}  // namespace detail

}  // namespace pbrcheck::check
