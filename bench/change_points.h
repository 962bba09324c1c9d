// Change points in a history of benchmark results (issue 12, `pbrcheck history`): E-divisive
// means (Matteson & James 2014, "A Nonparametric Approach for Multiple Change Point Analysis of
// Multivariate Data", JASA 109(505), section 2) by binary segmentation, as MongoDB uses it (Daly et
// al. 2020, "The Use of Change Point Detection to Identify Software Performance Regressions in a
// Continuous Integration System", ICPE), with each candidate decided by Welch's t-test between the
// two segments it separates instead of M&J's permutation test, as Apache Otava (formerly Hunter;
// Fleming et al. 2023, "Hunter: Using Change Point Detection to Hunt for Performance
// Regressions", ICPE) does: deterministic, no random numbers.
//
// Within a segment the split is the tau maximising M&J's scaled sample energy q-hat (section 2.2)
// with exponent 1 and kappa at the segment's end instead of M&J's search over kappa.
// Once segmentation stops, every change point is tested again between its neighbouring change
// points and the weakest is merged away while its p >= alpha (Otava's "weak change points").
//
// The p-value is Welch's two-sided p at the chosen split times the number of splits searched in
// the segment (Bonferroni): the split is chosen after looking at the data, and Welch's p there
// alone (the uncorrected test, as Otava has it) gave a false alarm in 12-14% of flat series of 40
// points at alpha 0.01 (2000 series); with the correction 1.5% (4000 series).
//
// What a point is: each point of a bench series is the median of many frames, so its noise is the
// per-frame noise over about sqrt(frames) (times 1.2533, the median's efficiency for normal
// noise). The detection and false-alarm rates measured by tests/change_points_test.cpp are in
// docs/BENCHMARKS.md, "History and change points".
#pragma once

#include <vector>

namespace pbrcheck::bench {

struct ChangePointOptions {
  double alpha = 0.01;  // a candidate is a change point where its (corrected) p < alpha
  int min_segment = 4;  // the shortest segment on either side of a change point
};

struct ChangePoint {
  int index = 0;                               // the first point after the change
  double mean_before = 0.0, mean_after = 0.0;  // of the segments between neighbouring changes
  double step = 0.0;                           // mean_after / mean_before - 1
  double p_value = 1.0;  // Welch's t-test between those two segments, times the splits searched
};

// The change points of `series`, sorted by index; none where it is shorter than 2 min_segment.
std::vector<ChangePoint> changePoints(const std::vector<double>& series,
                                      const ChangePointOptions& options = {});

// The split of series[begin, end) that maximises q-hat, with each side at least min_segment long,
// and q-hat there; {-1, 0} where the segment is too short.
struct Split {
  int index = -1;
  double q = 0.0;
};
Split bestSplit(const std::vector<double>& series, int begin, int end, int min_segment);

// The two-sided p-value of Welch's t-test (Welch 1947, "The generalization of 'Student's' problem
// when several different population variances are involved", Biometrika 34) between
// series[begin, split) and series[split, end).
double welchPValue(const std::vector<double>& series, int begin, int split, int end);

}  // namespace pbrcheck::bench
