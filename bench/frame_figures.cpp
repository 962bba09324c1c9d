#include "bench/frame_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace pbrcheck::bench {
namespace {

const BenchmarkRuns* find(const std::map<std::string, BenchmarkRuns>& runs,
                          const std::string& name) {
  auto it = runs.find(name + "/manual_time");  // Google Benchmark's name for manual time
  if (it == runs.end()) it = runs.find(name);
  return it == runs.end() || it->second.real_ns.empty() ? nullptr : &it->second;
}

double medianOfResample(const std::vector<double>& x, std::mt19937_64& rng,
                        std::vector<double>& scratch) {
  std::uniform_int_distribution<size_t> pick(0, x.size() - 1);
  scratch.resize(x.size());
  for (double& v : scratch) v = x[pick(rng)];
  return median(scratch);
}

}  // namespace

MedianInterval frameMs(const std::map<std::string, BenchmarkRuns>& runs, const std::string& name) {
  const BenchmarkRuns* r = find(runs, name);
  if (!r) {
    MedianInterval m;
    m.median = m.low = m.high = NAN;
    return m;
  }
  std::vector<double> ms;
  for (double ns : r->real_ns) ms.push_back(ns / 1e6);
  return medianInterval(ms);
}

RatioFigure geometricMeanRatio(const std::map<std::string, BenchmarkRuns>& runs,
                               const std::vector<std::pair<std::string, std::string>>& pairs,
                               double confidence) {
  std::vector<std::pair<const BenchmarkRuns*, const BenchmarkRuns*>> cells;
  for (const auto& [num, den] : pairs)
    if (const auto* a = find(runs, num), *b = find(runs, den); a && b) cells.push_back({a, b});
  RatioFigure f;
  f.cells = static_cast<int>(cells.size());
  if (cells.empty()) return f;
  double log_sum = 0.0;
  bool enough = true;
  for (const auto& [a, b] : cells) {
    log_sum += std::log(median(a->real_ns) / median(b->real_ns));
    enough = enough && a->real_ns.size() >= 2 && b->real_ns.size() >= 2;
  }
  f.estimate = std::exp(log_sum / static_cast<double>(cells.size()));
  if (!enough) return f;
  constexpr int kResamples = 2000;
  std::mt19937_64 rng(20261217);
  std::vector<double> means(kResamples), scratch;
  for (double& m : means) {
    double s = 0.0;
    for (const auto& [a, b] : cells)  // a benchmark over itself is 1 in every resample
      if (a != b)
        s += std::log(medianOfResample(a->real_ns, rng, scratch) /
                      medianOfResample(b->real_ns, rng, scratch));
    m = s / static_cast<double>(cells.size());
  }
  std::sort(means.begin(), means.end());
  const double tail = 0.5 * (1.0 - confidence) * (kResamples - 1);
  f.low = std::exp(means[static_cast<size_t>(std::floor(tail))]);
  f.high = std::exp(means[static_cast<size_t>(std::ceil(kResamples - 1 - tail))]);
  return f;
}

std::string describeMs(const MedianInterval& m, double noisy) {
  char s[128];
  if (!m.bounded()) {
    std::snprintf(s, sizeof s, "%.2f ms [too few repetitions]", m.median);
    return s;
  }
  const double w = m.relativeHalfWidth();
  std::snprintf(s, sizeof s, "%.2f ms [%.2f, %.2f]", m.median, m.low, m.high);
  std::string out = s;
  if (w > noisy) {
    std::snprintf(s, sizeof s, " (noisy: +-%.0f%%)", 100.0 * w);
    out += s;
  }
  return out;
}

std::string describeRatio(const RatioFigure& r) {
  char s[128];
  if (!r.bounded()) {
    std::snprintf(s, sizeof s, "%.3f [too few repetitions]", r.estimate);
    return s;
  }
  if (r.low == 1.0 && r.high == 1.0) return "1 (the reference)";  // a benchmark over itself
  std::snprintf(s, sizeof s, "%.3f [%.3f, %.3f]%s", r.estimate, r.low, r.high,
                r.indistinguishable() ? " (not distinguishable from 1)" : "");
  return s;
}

}  // namespace pbrcheck::bench
