// The histogram bin of a relative error without log10 (check/error_bins.h) is the bin log10 gives,
// for every value: at and around every bin's edge, over the whole range at random, and at the
// ends (subnormal, the clamps, inf).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "check/error_bins.h"

namespace pbrcheck::check {
namespace {

const ErrorBins kBins{-16, 64, (4 - -16) * 64 + 1};

// The smallest double in (lo, hi] whose log10 bin is at least b (the bins grow with r).
double edge(size_t b, double lo, double hi) {
  for (int k = 0; k < 200 && std::nextafter(lo, hi) < hi; ++k) {
    const double mid = std::sqrt(lo) * std::sqrt(hi);
    const double m = (mid > lo && mid < hi) ? mid : lo + (hi - lo) / 2;
    (errorBinByLog10(m, kBins) >= b ? hi : lo) = m;
  }
  return hi;
}

TEST(ErrorBins, AroundEveryEdgeTheBinIsLog10s) {
  int checked = 0;
  for (size_t b = 2; b <= kBins.last; ++b) {
    const double e = edge(b, 1e-17, 1e5);
    ASSERT_GE(errorBinByLog10(e, kBins), b);
    ASSERT_LT(errorBinByLog10(std::nextafter(e, 0.0), kBins), b) << "no edge found for bin " << b;
    double x = e;
    for (int k = 0; k < 64; ++k) x = std::nextafter(x, 0.0);
    for (int k = 0; k < 128; ++k, x = std::nextafter(x, INFINITY), ++checked)
      ASSERT_EQ(errorBin(x, kBins), errorBinByLog10(x, kBins)) << "r = " << x << ", bin " << b;
  }
  EXPECT_EQ(checked, 128 * static_cast<int>(kBins.last - 1));
}

TEST(ErrorBins, OverTheWholeRangeTheBinIsLog10s) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(-330.0, 330.0);
  for (int k = 0; k < 2'000'000; ++k) {
    const double r = std::pow(10.0, exponent(random));
    if (!(r > 0.0)) continue;
    ASSERT_EQ(errorBin(r, kBins), errorBinByLog10(r, kBins)) << "r = " << r;
  }
}

TEST(ErrorBins, TheEndsAreLog10s) {
  for (double r : {0x1p-1074, 0x1p-1030, 0x1p-1022, 1e-300, 1e-16, 1e-15, 1.0, 1e4, 1e5, 1e300,
                   1.7976931348623157e308, static_cast<double>(INFINITY)})
    EXPECT_EQ(errorBin(r, kBins), errorBinByLog10(r, kBins)) << "r = " << r;
  EXPECT_EQ(errorBin(1e-20, kBins), 1u);
  EXPECT_EQ(errorBin(INFINITY, kBins), kBins.last);
}

}  // namespace
}  // namespace pbrcheck::check
