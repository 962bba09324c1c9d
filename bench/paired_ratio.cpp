#include "bench/paired_ratio.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pbrcheck::bench {
namespace {

// The upper quantile z of the standard normal for a two-sided level alpha, by bisection of erfc.
double normalQuantile(double alpha) {
  double lo = 0.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > alpha / 2.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The number k of Walsh averages cut from each end (Hollander & Wolfe eq. 3.23): the largest k
// with P(T+ <= k - 1) <= alpha / 2, and the confidence it achieves; k = 0 where none qualifies.
std::pair<long long, double> cut(int n, double alpha) {
  const long long M = static_cast<long long>(n) * (n + 1) / 2;
  if (n <= kExactPairs) {
    const std::vector<double> cdf = signedRankCdf(n);
    long long k = 0;
    while (k <= M && cdf[static_cast<size_t>(k)] <= alpha / 2.0) ++k;
    return {k, k > 0 ? 1.0 - 2.0 * cdf[static_cast<size_t>(k - 1)] : 0.0};
  }
  const double mean = static_cast<double>(M) / 2.0;
  const double sd = std::sqrt(static_cast<double>(n) * (n + 1) * (2.0 * n + 1) / 24.0);
  const long long k = std::max(
      0LL, static_cast<long long>(std::floor(mean - normalQuantile(alpha) * sd - 0.5)) + 1);
  const double achieved = 1.0 - std::erfc((mean - (k - 1) - 0.5) / sd / std::sqrt(2.0));
  return {k, k > 0 ? achieved : 0.0};
}

}  // namespace

std::vector<double> signedRankCdf(int n) {
  // The number of subsets of {1..n} with sum t, as a probability: each rank's sign is a fair coin.
  const size_t M = static_cast<size_t>(n) * static_cast<size_t>(n + 1) / 2;
  std::vector<double> p(M + 1, 0.0);
  p[0] = 1.0;
  size_t top = 0;
  for (int r = 1; r <= n; ++r) {
    top += static_cast<size_t>(r);
    for (size_t t = top; t >= static_cast<size_t>(r); --t) p[t] = 0.5 * (p[t] + p[t - r]);
    for (size_t t = static_cast<size_t>(r); t-- > 0;) p[t] *= 0.5;
  }
  for (size_t t = 1; t <= M; ++t) p[t] += p[t - 1];
  return p;
}

RatioInterval logRatioInterval(const std::vector<double>& x, double confidence) {
  RatioInterval r;
  r.pairs = static_cast<int>(x.size());
  r.high = std::numeric_limits<double>::infinity();
  if (x.empty()) return r;
  std::vector<double> walsh;
  walsh.reserve(x.size() * (x.size() + 1) / 2);
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = i; j < x.size(); ++j) walsh.push_back(0.5 * (x[i] + x[j]));
  const size_t M = walsh.size();
  const auto nth = [&](size_t k) {  // the k-th smallest, 0-based
    std::nth_element(walsh.begin(), walsh.begin() + static_cast<std::ptrdiff_t>(k), walsh.end());
    return walsh[k];
  };
  r.estimate = std::exp(M % 2 ? nth(M / 2) : 0.5 * (nth(M / 2 - 1) + nth(M / 2)));
  const auto [k, achieved] = cut(r.pairs, 1.0 - confidence);
  if (k == 0) return r;
  r.low = std::exp(nth(static_cast<size_t>(k - 1)));
  r.high = std::exp(nth(M - static_cast<size_t>(k)));
  r.confidence = achieved;
  return r;
}

RatioInterval pairedRatio(const std::vector<double>& a, const std::vector<double>& b,
                          double confidence) {
  if (a.size() != b.size()) throw std::invalid_argument("pairedRatio: unpaired times");
  std::vector<double> x;
  x.reserve(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] > 0.0) || !(b[i] > 0.0)) throw std::invalid_argument("pairedRatio: a time <= 0");
    x.push_back(std::log(b[i] / a[i]));
  }
  return logRatioInterval(x, confidence);
}

Change changeOf(const RatioInterval& r, double min_change) {
  if (!r.bounded()) return Change::kNone;
  if (r.low > 1.0 + min_change) return Change::kRegression;
  if (r.high < 1.0 - min_change) return Change::kImprovement;
  return Change::kNone;
}

}  // namespace pbrcheck::bench
