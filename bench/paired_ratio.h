// The paired comparison of two shaders timed in one process (issue 12, `bench --ab`): frames of A
// and B alternate pair by pair, so that a drift of the machine multiplies both sides of a pair
// alike and cancels in the ratio B/A. The ratios are summarised on the log scale by the
// Hodges-Lehmann estimator, the median of the Walsh averages (x_i + x_j) / 2, i <= j, with the
// distribution-free confidence interval of the Wilcoxon signed-rank test (Hollander & Wolfe,
// "Nonparametric Statistical Methods", 2nd ed., sections 3.1-3.3): the k-th smallest and k-th
// largest Walsh averages, k from the exact null distribution of the signed-rank statistic T+
// (normal with a continuity correction above kExactPairs pairs).
#pragma once

#include <vector>

namespace pbrcheck::bench {

// Up to this many pairs the signed-rank distribution is computed exactly.
inline constexpr int kExactPairs = 100;

struct RatioInterval {
  int pairs = 0;
  double estimate = 0.0;         // exp(Hodges-Lehmann estimate of the median log ratio)
  double low = 0.0, high = 0.0;  // the interval of the median ratio; 0 and inf where too few pairs
  double confidence = 0.0;       // achieved (the exact distribution is discrete), >= the asked one
  // Whether the interval is bounded: with n pairs the smallest two-sided level is 2^(1 - n), so
  // 95% needs at least 6 pairs.
  bool bounded() const { return low > 0.0 && high < 1e308; }
};

// Ratios b_i / a_i of paired times (a.size() == b.size(), every time > 0), at `confidence`.
RatioInterval pairedRatio(const std::vector<double>& a, const std::vector<double>& b,
                          double confidence = 0.95);

// The same from the log ratios themselves.
RatioInterval logRatioInterval(const std::vector<double>& log_ratios, double confidence = 0.95);

// P(T+ <= t) under the null hypothesis for n pairs without ties, t = 0 .. n(n+1)/2.
std::vector<double> signedRankCdf(int n);

enum class Change { kNone, kRegression, kImprovement };
// REGRESSION where the whole interval lies above 1 + min_change, IMPROVEMENT below 1 - min_change.
Change changeOf(const RatioInterval& r, double min_change);

}  // namespace pbrcheck::bench
