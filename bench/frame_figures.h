// The headline figures of the frame-cost matrix with their intervals (issue 12, item 5), from a
// run's repetitions: the terminal summary (bench/frame_benchmarks.h) and the report
// (reports/section_bench.cpp) print these, so that no figure goes out without its uncertainty.
//   - a benchmark's median frame time: the order-statistic interval (bench/median_interval.h);
//   - a map's cost as a ratio to no maps, the geometric mean over the cells that have both: a
//     percentile bootstrap (Efron & Tibshirani, "An Introduction to the Bootstrap", ch. 13),
//     resampling each benchmark's repetitions, 2000 resamples from a fixed seed (deterministic).
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "bench/compare.h"
#include "bench/median_interval.h"

namespace pbrcheck::bench {

// The frame time in ms of `name` (with or without Google Benchmark's "/manual_time"), NaN median
// where the run does not have it.
MedianInterval frameMs(const std::map<std::string, BenchmarkRuns>& runs, const std::string& name);

struct RatioFigure {
  double estimate = NAN, low = NAN, high = NAN;
  int cells = 0;
  bool bounded() const { return low == low && high == high; }
  // The interval holds 1: this run cannot tell the two apart.
  bool indistinguishable() const { return bounded() && low <= 1.0 && 1.0 <= high; }
};

// The geometric mean over `pairs` (numerator, denominator benchmark names) of their median ratios,
// with its bootstrap interval at `confidence`; pairs missing from the run are left out.
RatioFigure geometricMeanRatio(const std::map<std::string, BenchmarkRuns>& runs,
                               const std::vector<std::pair<std::string, std::string>>& pairs,
                               double confidence = 0.95);

// "12.34 ms [12.10, 12.60]", "12.34 ms [too few repetitions]", with "(noisy: +-14%)" where the
// interval's half-width is beyond `noisy` of the median.
std::string describeMs(const MedianInterval& m, double noisy = 0.10);
// "1.234 [1.201, 1.270]", with "(not distinguishable from 1)" where the interval holds 1.
std::string describeRatio(const RatioFigure& r);

}  // namespace pbrcheck::bench
