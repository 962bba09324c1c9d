#include "bench/median_interval.h"

#include <algorithm>
#include <cmath>

namespace pbrcheck::bench {

double MedianInterval::relativeHalfWidth() const {
  if (!bounded() || !(median > 0.0)) return NAN;
  return std::max(high - median, median - low) / median;
}

MedianInterval medianInterval(std::vector<double> x, double confidence) {
  MedianInterval m;
  m.n = static_cast<int>(x.size());
  m.low = m.high = NAN;
  if (x.empty()) {
    m.median = NAN;
    return m;
  }
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  m.median = n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
  // P(B <= j) for B ~ Binomial(n, 1/2), summed in log space (n may be thousands).
  const double alpha = 1.0 - confidence;
  double cdf = 0.0;
  int j = 0;  // the number of values cut from each end
  for (int k = 0; 2 * k < m.n; ++k) {
    const double log_pk = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) -
                          static_cast<double>(n) * std::log(2.0);
    if (cdf + std::exp(log_pk) > alpha / 2.0) break;
    cdf += std::exp(log_pk);
    j = k + 1;
  }
  if (j == 0) return m;
  m.low = x[static_cast<size_t>(j - 1)];
  m.high = x[n - static_cast<size_t>(j)];
  m.confidence = 1.0 - 2.0 * cdf;
  return m;
}

}  // namespace pbrcheck::bench
