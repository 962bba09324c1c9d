#include "check/term_stats.h"

#include "check/error_bins.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace pbrcheck::check {

int64_t ulpDistance(float a, float b) {
  auto ordered = [](float f) {
    const int32_t i = std::bit_cast<int32_t>(f);
    return i < 0 ? static_cast<int64_t>(INT32_MIN) - i : static_cast<int64_t>(i);
  };
  return std::abs(ordered(a) - ordered(b));
}

TermAccumulator::TermAccumulator(std::string term, std::vector<std::string> components,
                                 bool check_bias)
    : histogram_(kRelativeErrorBins.last + 1, 0) {
  s_.term = std::move(term);
  s_.components = std::move(components);
  s_.bias.checked = check_bias;
}

int profileBin(double x) {
  if (!std::isfinite(x)) return -1;
  return std::clamp(static_cast<int>(x * ErrorProfile::kBins), 0, ErrorProfile::kBins - 1);
}

double TermStats::closeness() const {
  return bias.checked ? std::max(max_bound_ratio, bias.ratio) : max_bound_ratio;
}

namespace {

// The worse of two values by one measure of their error (&WorstValue::ratio, ::relative, ...).
void keepWorse(WorstValue& mine, const WorstValue& other, double WorstValue::*error) {
  if (mine.sample < 0 || other.*error > mine.*error) mine = other;
}

void initProfile(ErrorProfile& p) {
  if (!p.empty()) return;
  p.max_ratio.assign(ErrorProfile::kBins, 0.0);
  p.max_relative.assign(ErrorProfile::kBins, 0.0);
  p.values.assign(ErrorProfile::kBins, 0);
}

void addToProfile(ErrorProfile& p, int bin, double ratio, double relative) {
  if (bin < 0) return;
  initProfile(p);
  const auto b = static_cast<size_t>(bin);
  p.max_ratio[b] = std::max(p.max_ratio[b], ratio);
  p.max_relative[b] = std::max(p.max_relative[b], relative);
  ++p.values[b];
}

void mergeProfile(ErrorProfile& mine, const ErrorProfile& other) {
  if (other.empty()) return;
  initProfile(mine);
  for (size_t b = 0; b < mine.values.size(); ++b) {
    mine.max_ratio[b] = std::max(mine.max_ratio[b], other.max_ratio[b]);
    mine.max_relative[b] = std::max(mine.max_relative[b], other.max_relative[b]);
    mine.values[b] += other.values[b];
  }
}

}  // namespace

void TermAccumulator::setProfileContext(double roughness, double NoV) {
  roughness_bin_ = profileBin(roughness);
  NoV_bin_ = profileBin(NoV);
}

double TermAccumulator::add(int64_t sample, int component, float gpu, ref::GlslFloat r) {
  const ValueMeasure m = measureValue(gpu, r, s_.bias.checked);
  if (s_.bias.checked && m.finite) {  // the IBL and frame rows: no work for a statistic not kept
    bias_values_ += m.kept ? 1 : 0;
    for (size_t t = 0; t < kSums; ++t) added_[t] += m.bias_terms[t];
  }
  accumulateError(sample, component, gpu, r.value, std::isnan(r.bound) ? INFINITY : r.bound, m,
                  roughness_bin_, NoV_bin_);
  return m.ratio;
}

void TermAccumulator::add(const RowValues& values) {
  RowMeasures measures;
  measureRow(values, s_.bias.checked, measures);
  if (s_.bias.checked) addToBias(values.n, measures);
  addToCounts(values, measures);
  if (outcome_only_) return;
  for (int v = 0; v < values.n; ++v) ++histogram_[static_cast<size_t>(measures.bin[v])];
  using S = RowSummary;
  const auto& largest = measures.summary.max;
  keepWorst(values, measures.ratio, largest[S::kRatio], &WorstValue::ratio, s_.worst, measures);
  keepWorst(values, measures.relative, largest[S::kRelative], &WorstValue::relative,
            s_.worst_relative, measures);
  keepWorst(values, measures.absolute, largest[S::kAbsolute], &WorstValue::absolute,
            s_.worst_absolute, measures);
  addRowToProfiles(values, measures);
}

// What add() of each value in turn does, each statistic in its own loop over the values, in
// their order, with its state in registers.
void TermAccumulator::addToBias(int n, const RowMeasures& m) {
  std::array<double, kSums> sums = added_;  // a non-finite value's terms are -0.0, the identity
  for (int v = 0; v < n; ++v)
    for (size_t t = 0; t < kSums; ++t) sums[t] += m.bias_terms[t][v];
  added_ = sums;
  bias_values_ += m.summary.count[RowSummary::kKept];
}

void TermAccumulator::addToCounts(const RowValues& in, const RowMeasures& m) {
  for (int r = 0; r < in.runs; ++r) {  // a run's values share its sample
    samples_ += in.run[r].sample != last_sample_ ? 1 : 0;
    last_sample_ = in.run[r].sample;
  }
  using S = RowSummary;
  const S& sum = m.summary;
  s_.values += in.n;
  s_.gpu_nan += sum.count[S::kGpuNan];
  s_.gpu_inf += sum.count[S::kGpuInf];
  s_.ref_nan += sum.count[S::kRefNan];
  s_.ref_inf += sum.count[S::kRefInf];
  s_.unbounded += sum.count[S::kUnbounded];
  s_.failures += sum.count[S::kFailures];
  s_.max_bound_ratio = std::max(s_.max_bound_ratio, sum.max[S::kRatio]);
  if (outcome_only_) {  // the relative error of a non-finite pair only (add())
    s_.max_relative = std::max(s_.max_relative, sum.max[S::kRelativeNonFinite]);
    return;
  }
  s_.max_relative = std::max(s_.max_relative, sum.max[S::kRelative]);
  s_.max_absolute = std::max(s_.max_absolute, sum.max[S::kAbsoluteFinite]);
  s_.max_ulp = std::max(s_.max_ulp, static_cast<int64_t>(sum.max[S::kUlp]));
}

// The first value whose `error` exceeds the worst's so far and every one's before it; none where
// the largest of them does not.
void TermAccumulator::keepWorst(const RowValues& in, const double* error, double largest_error,
                                double WorstValue::*measure, WorstValue& worst,
                                const RowMeasures& m) {
  bool any = worst.sample >= 0;
  if (any && !(largest_error > worst.*measure)) return;
  double largest = any ? worst.*measure : 0.0;
  int at = -1;
  for (int v = 0; v < in.n; ++v) {
    if (any && !(error[v] > largest)) continue;
    any = true;
    largest = error[v];
    at = v;
  }
  if (at < 0) return;
  const auto u = static_cast<size_t>(at);
  worst = WorstValue{in.sampleOf(at), in.componentOf(at), in.gpu[u],     in.value[u],
                     in.bound[u],     m.ratio[u],         m.relative[u], m.absolute[u]};
}

// A run's values (a configuration's components) share both profiles' bins: each run updates each
// profile once, with the largest of its values' measures (never NaN, so the maximum of a run's
// maxima is the one of each value in turn).
void TermAccumulator::addRowToProfiles(const RowValues& in, const RowMeasures& m) {
  for (int r = 0; r < in.runs; ++r) {
    const RowValues::Run& run = in.run[r];
    const int end = in.runEnd(r);
    if (run.roughness_bin < 0 && run.NoV_bin < 0) continue;
    double ratio = 0.0, relative = 0.0;
    for (int v = run.first; v < end; ++v) {
      ratio = std::max(ratio, m.ratio[v]);
      relative = std::max(relative, m.relative[v]);
    }
    for (const auto& [p, bin] :
         {std::pair{&s_.by_roughness, run.roughness_bin}, std::pair{&s_.by_NoV, run.NoV_bin}}) {
      if (bin < 0) continue;
      initProfile(*p);
      const auto b = static_cast<size_t>(bin);
      p->max_ratio[b] = std::max(p->max_ratio[b], ratio);
      p->max_relative[b] = std::max(p->max_relative[b], relative);
      p->values[b] += end - run.first;
    }
  }
}

void TermAccumulator::accumulateError(int64_t sample, int component, double gpu, double value,
                                      double bound, const ValueMeasure& m, int roughness_bin,
                                      int NoV_bin) {
  if (sample != last_sample_) {
    ++samples_;
    last_sample_ = sample;
  }
  ++s_.values;
  if (std::isnan(gpu)) ++s_.gpu_nan;
  if (std::isinf(gpu)) ++s_.gpu_inf;
  if (std::isnan(value)) ++s_.ref_nan;
  if (std::isinf(value)) ++s_.ref_inf;
  if (!std::isfinite(bound)) ++s_.unbounded;
  if (m.finite) {
    if (outcome_only_) {
      if (m.ratio > 1.0) ++s_.failures;
      s_.max_bound_ratio = std::max(s_.max_bound_ratio, m.ratio);
      return;
    }
    s_.max_absolute = std::max(s_.max_absolute, m.absolute);
    if (std::abs(value) >= kRelativeErrorFloor && std::abs(value) < 3.4e38)
      s_.max_ulp =
          std::max(s_.max_ulp, ulpDistance(static_cast<float>(gpu), static_cast<float>(value)));
  }
  if (m.ratio > 1.0) ++s_.failures;
  s_.max_relative = std::max(s_.max_relative, m.relative);
  s_.max_bound_ratio = std::max(s_.max_bound_ratio, m.ratio);
  if (outcome_only_) return;
  ++histogram_[static_cast<size_t>(m.bin)];
  const auto worst = [&] {
    return WorstValue{sample, component, gpu, value, bound, m.ratio, m.relative, m.absolute};
  };
  if (s_.worst.sample < 0 || m.ratio > s_.worst.ratio) s_.worst = worst();
  if (s_.worst_relative.sample < 0 || m.relative > s_.worst_relative.relative)
    s_.worst_relative = worst();
  if (s_.worst_absolute.sample < 0 || m.absolute > s_.worst_absolute.absolute)
    s_.worst_absolute = worst();
  addToProfile(s_.by_roughness, roughness_bin, m.ratio, m.relative);
  addToProfile(s_.by_NoV, NoV_bin, m.ratio, m.relative);
}

void TermAccumulator::merge(const TermAccumulator& o) {
  samples_ += o.samples_;
  s_.values += o.s_.values;
  s_.max_relative = std::max(s_.max_relative, o.s_.max_relative);
  s_.max_absolute = std::max(s_.max_absolute, o.s_.max_absolute);
  s_.max_ulp = std::max(s_.max_ulp, o.s_.max_ulp);
  s_.gpu_nan += o.s_.gpu_nan;
  s_.gpu_inf += o.s_.gpu_inf;
  s_.ref_nan += o.s_.ref_nan;
  s_.ref_inf += o.s_.ref_inf;
  s_.unbounded += o.s_.unbounded;
  s_.failures += o.s_.failures;
  s_.max_bound_ratio = std::max(s_.max_bound_ratio, o.s_.max_bound_ratio);
  if (o.s_.worst.sample >= 0) keepWorse(s_.worst, o.s_.worst, &WorstValue::ratio);
  if (o.s_.worst_relative.sample >= 0)
    keepWorse(s_.worst_relative, o.s_.worst_relative, &WorstValue::relative);
  if (o.s_.worst_absolute.sample >= 0)
    keepWorse(s_.worst_absolute, o.s_.worst_absolute, &WorstValue::absolute);
  for (size_t b = 0; b < histogram_.size(); ++b) histogram_[b] += o.histogram_[b];
  bias_values_ += o.bias_values_;
  for (int i = 0; i < kSums && o.bias_values_ > 0; ++i) {
    merged_[i] += o.merged_[i];
    merged_[i] += o.added_[i];
  }
  mergeProfile(s_.by_roughness, o.s_.by_roughness);
  mergeProfile(s_.by_NoV, o.s_.by_NoV);
}

double TermAccumulator::sum(Sum s) const {
  ExactSum total = merged_[s];
  total += added_[s];
  return total.value();
}

AccumulatorState TermAccumulator::state() const {
  AccumulatorState out;
  for (size_t b = 0; b < histogram_.size(); ++b)
    if (histogram_[b] > 0) out.histogram.emplace_back(static_cast<int>(b), histogram_[b]);
  out.bias_values = bias_values_;
  for (int i = 0; i < kSums; ++i) {
    out.bias_sums[i] = merged_[i];
    out.bias_sums[i] += added_[i];
  }
  return out;
}

TermAccumulator TermAccumulator::resumed(const TermStats& stats, const AccumulatorState& state) {
  TermAccumulator a(stats.term, stats.components, stats.bias.checked);
  a.s_ = stats;
  a.s_.p99_relative = 0.0;  // finish() derives these again
  a.s_.bias = BiasStats{.checked = stats.bias.checked};
  a.samples_ = stats.samples;
  for (const auto& [bin, values] : state.histogram) {
    if (bin < 0 || static_cast<size_t>(bin) >= a.histogram_.size())
      throw std::invalid_argument("histogram bin " + std::to_string(bin) + " out of range");
    a.histogram_[static_cast<size_t>(bin)] = values;
  }
  a.bias_values_ = state.bias_values;
  a.merged_ = state.bias_sums;
  return a;
}

TermStats TermAccumulator::finish() const {
  TermStats out = s_;
  out.samples = samples_;
  const int64_t rank = static_cast<int64_t>(std::ceil(0.99 * static_cast<double>(s_.values)));
  int64_t seen = 0;
  for (size_t b = 0; b < histogram_.size() && s_.values > 0; ++b) {
    seen += histogram_[b];
    if (seen < rank) continue;
    if (b == 0)
      out.p99_relative = 0.0;
    else if (b == histogram_.size() - 1)
      out.p99_relative = out.max_relative;
    else
      out.p99_relative = std::pow(10.0, kRelativeErrorBins.min_exponent +
                                            static_cast<double>(b) / kRelativeErrorBins.per_decade);
    break;
  }
  BiasStats& b = out.bias;
  b.values = bias_values_;
  if (bias_values_ > 0) {
    const double sum_w = sum(kW), sum_we = sum(kWE), sum_w2 = sum(kW2), sum_w2e = sum(kW2E),
                 sum_w2e2 = sum(kW2E2), sum_wbeta = sum(kWBeta);
    b.mean = sum_we / sum_w;
    // sum w^2 (e - mean)^2 / (sum w)^2, with n / (n - 1) for the mean estimated from the values.
    const double n = static_cast<double>(bias_values_);
    const double spread =
        std::max(0.0, sum_w2e2 - 2.0 * b.mean * sum_w2e + b.mean * b.mean * sum_w2);
    b.standard_error = bias_values_ > 1 ? std::sqrt(spread * n / (n - 1.0)) / sum_w : INFINITY;
    b.bound = sum_wbeta / sum_w;
    b.threshold = b.bound + kBiasStandardErrors * b.standard_error;
    b.ratio = b.threshold > 0.0 ? std::abs(b.mean) / b.threshold : (b.mean == 0.0 ? 0.0 : INFINITY);
  }
  return out;
}

}  // namespace pbrcheck::check
