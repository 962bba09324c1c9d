#include "bench/change_points.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numeric>

namespace pbrcheck::bench {
namespace {

struct Moments {
  double mean = 0.0, variance = 0.0;  // the unbiased sample variance
  int n = 0;
};

Moments moments(const std::vector<double>& x, int begin, int end) {
  Moments m;
  m.n = end - begin;
  if (m.n <= 0) return m;
  const auto first = x.begin() + begin, last = x.begin() + end;
  m.mean = std::accumulate(first, last, 0.0) / m.n;
  double ss = 0.0;
  for (auto it = first; it != last; ++it) ss += (*it - m.mean) * (*it - m.mean);
  m.variance = m.n > 1 ? ss / (m.n - 1) : 0.0;
  return m;
}

// Welch's p at the split that maximises q-hat, times the number of splits searched (Bonferroni):
// the p-value of "some split of this segment", not of the one chosen after looking.
double searchedPValue(const std::vector<double>& x, int begin, int split, int end, int shortest) {
  const int candidates = end - begin - 2 * shortest + 1;
  return std::min(1.0, std::max(1, candidates) * welchPValue(x, begin, split, end));
}

int shortestSegment(const ChangePointOptions& o) { return std::max(2, o.min_segment); }

// Segmentation: the accepted splits of [begin, end), appended to `out`.
void segment(const std::vector<double>& x, int begin, int end, const ChangePointOptions& o,
             std::vector<int>& out) {
  const Split s = bestSplit(x, begin, end, o.min_segment);
  if (s.index < 0) return;
  if (!(searchedPValue(x, begin, s.index, end, shortestSegment(o)) < o.alpha)) return;
  out.push_back(s.index);
  segment(x, begin, s.index, o, out);
  segment(x, s.index, end, o, out);
}

ChangePoint describe(const std::vector<double>& x, int begin, int split, int end, int shortest) {
  ChangePoint c;
  c.index = split;
  c.mean_before = moments(x, begin, split).mean;
  c.mean_after = moments(x, split, end).mean;
  c.step = c.mean_before != 0.0 ? c.mean_after / c.mean_before - 1.0 : 0.0;
  c.p_value = searchedPValue(x, begin, split, end, shortest);
  return c;
}

// Each change point between its neighbours; the weakest merged away while its p >= alpha.
std::vector<ChangePoint> confirm(const std::vector<double>& x, std::vector<int> splits,
                                 const ChangePointOptions& o) {
  std::sort(splits.begin(), splits.end());
  const int n = static_cast<int>(x.size());
  for (;;) {
    std::vector<ChangePoint> cps;
    for (size_t i = 0; i < splits.size(); ++i) {
      const int begin = i == 0 ? 0 : splits[i - 1];
      const int end = i + 1 == splits.size() ? n : splits[i + 1];
      cps.push_back(describe(x, begin, splits[i], end, shortestSegment(o)));
    }
    const auto weakest = std::max_element(
        cps.begin(), cps.end(), [](const auto& a, const auto& b) { return a.p_value < b.p_value; });
    if (weakest == cps.end() || weakest->p_value < o.alpha) return cps;
    splits.erase(splits.begin() + (weakest - cps.begin()));
  }
}

}  // namespace

Split bestSplit(const std::vector<double>& x, int begin, int end, int min_segment) {
  const int n = end - begin;
  const int shortest = std::max(2, min_segment);  // q-hat needs two points on each side
  Split best;
  if (n < 2 * shortest) return best;
  // within[t]: the sum of |x_i - x_j| over begin <= i < j < begin + t; its mirror from the end.
  std::vector<double> left(static_cast<size_t>(n) + 1, 0.0), right(left);
  for (int t = 1; t <= n; ++t) {
    double add_left = 0.0, add_right = 0.0;
    for (int i = 0; i < t - 1; ++i) {
      add_left += std::abs(x[begin + i] - x[begin + t - 1]);
      add_right += std::abs(x[end - 1 - i] - x[end - t]);
    }
    left[t] = left[t - 1] + add_left;
    right[t] = right[t - 1] + add_right;
  }
  const double total = left[n];
  for (int t = shortest; t <= n - shortest; ++t) {
    const double m = t, k = n - t;  // sizes of the left and right segments
    const double within_l = left[t], within_r = right[n - t];
    const double between = total - within_l - within_r;
    const double energy =
        2.0 * between / (m * k) - within_l / (m * (m - 1) / 2) - within_r / (k * (k - 1) / 2);
    const double q = m * k / (m + k) * energy;
    if (best.index < 0 || q > best.q) best = {begin + t, q};
  }
  return best;
}

double welchPValue(const std::vector<double>& x, int begin, int split, int end) {
  const Moments a = moments(x, begin, split), b = moments(x, split, end);
  if (a.n < 2 || b.n < 2) return 1.0;
  const double va = a.variance / a.n, vb = b.variance / b.n, se2 = va + vb;
  if (!(se2 > 0.0)) return a.mean == b.mean ? 1.0 : 0.0;  // two constant segments
  const double t = (b.mean - a.mean) / std::sqrt(se2);
  // The Welch-Satterthwaite degrees of freedom.
  const double df = se2 * se2 / (va * va / (a.n - 1) + vb * vb / (b.n - 1));
  const boost::math::students_t dist(df);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t)));
}

std::vector<ChangePoint> changePoints(const std::vector<double>& series,
                                      const ChangePointOptions& options) {
  std::vector<int> splits;
  segment(series, 0, static_cast<int>(series.size()), options, splits);
  return confirm(series, std::move(splits), options);
}

}  // namespace pbrcheck::bench
