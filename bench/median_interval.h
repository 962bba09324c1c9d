// A median with its distribution-free confidence interval from order statistics (Conover,
// "Practical Nonparametric Statistics", 3rd ed., section 3.2): [x_(j), x_(n+1-j)] of the sorted
// values, where j is the largest with P(B <= j - 1) <= alpha / 2 for B ~ Binomial(n, 1/2). Every
// median pbrcheck bench prints carries one (issue 12, item 5).
#pragma once

#include <vector>

namespace pbrcheck::bench {

struct MedianInterval {
  int n = 0;
  double median = 0.0;
  double low = 0.0, high = 0.0;  // NaN where too few values (95% needs 6 or more)
  double confidence = 0.0;       // achieved (discrete), >= the asked one where bounded
  bool bounded() const { return low == low && high == high; }
  // The interval's larger half-width relative to the median.
  double relativeHalfWidth() const;
};

MedianInterval medianInterval(std::vector<double> values, double confidence = 0.95);

}  // namespace pbrcheck::bench
