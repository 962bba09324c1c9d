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
    : histogram_(static_cast<size_t>((kMaxExponent - kMinExponent) * kBinsPerDecade + 2), 0) {
  s_.term = std::move(term);
  s_.components = std::move(components);
  s_.bias.checked = check_bias;
}

double TermStats::closeness() const {
  return bias.checked ? std::max(max_bound_ratio, bias.ratio) : max_bound_ratio;
}

namespace {

bool sameNonFinite(double gpu, double ref) {
  if (std::isnan(ref)) return std::isnan(gpu);
  return gpu == ref;  // same-signed infinity
}

// The worse of two values by one measure of their error (&WorstValue::ratio, ::relative, ...).
void keepWorse(WorstValue& mine, const WorstValue& other, double WorstValue::*error) {
  if (mine.sample < 0 || other.*error > mine.*error) mine = other;
}

int profileBin(double x) {
  if (!std::isfinite(x)) return -1;
  return std::clamp(static_cast<int>(x * ErrorProfile::kBins), 0, ErrorProfile::kBins - 1);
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

void TermAccumulator::addToBias(double gpu, const ref::GlslFloat& r) {
  if (!s_.bias.checked) return;  // the IBL and frame rows: no work for a statistic not kept
  // Every operation allows kRoundingBias: no value's bias bound is below it.
  const double beta = std::max(r.bias / std::abs(r.value), ref::kRoundingBias);
  const bool kept = std::abs(r.value) >= kRelativeErrorFloor && beta <= kBiasConditionLimit;
  const double e = (gpu - r.value) / r.value, w = 1.0 / beta;
  // A value left out adds -0.0, the exact identity of +: x + -0.0 is x, bit for bit, for every x
  // (+0.0 and -0.0 too), so the sums are those of the kept values alone, without a branch that
  // the data would mispredict.
  const auto kept_or_none = [kept](double x) { return kept ? x : -0.0; };
  bias_values_ += kept ? 1 : 0;
  added_[kW] += kept_or_none(w);
  added_[kWE] += kept_or_none(w * e);
  added_[kW2] += kept_or_none(w * w);
  added_[kW2E] += kept_or_none(w * w * e);
  added_[kW2E2] += kept_or_none(w * w * e * e);
  added_[kWBeta] += kept_or_none(w * beta);
}

double TermAccumulator::add(int64_t sample, int component, float gpu_f, ref::GlslFloat r) {
  const double gpu = gpu_f;
  if (std::isnan(r.bound)) r.bound = INFINITY;  // no bound known: never a failure, counted below
  if (sample != last_sample_) {
    ++samples_;
    last_sample_ = sample;
  }
  ++s_.values;
  if (std::isnan(gpu)) ++s_.gpu_nan;
  if (std::isinf(gpu)) ++s_.gpu_inf;
  if (std::isnan(r.value)) ++s_.ref_nan;
  if (std::isinf(r.value)) ++s_.ref_inf;
  if (!std::isfinite(r.bound)) ++s_.unbounded;

  WorstValue w{sample, component, gpu, r.value, r.bound, 0.0, 0.0};
  if (!std::isfinite(r.value) || !std::isfinite(gpu)) {
    const bool agree = !std::isfinite(r.value) && sameNonFinite(gpu, r.value);
    w.ratio = agree ? 0.0 : INFINITY;
    w.relative = agree ? 0.0 : INFINITY;
    w.absolute = agree ? 0.0 : INFINITY;
  } else {
    const double err = std::abs(gpu - r.value);
    const double allowed = kBoundSafetyFactor * r.bound + ref::kFltMin;
    w.ratio = err / allowed;
    addToBias(gpu, r);
    if (outcome_only_) {
      if (w.ratio > 1.0) ++s_.failures;
      s_.max_bound_ratio = std::max(s_.max_bound_ratio, w.ratio);
      return w.ratio;
    }
    w.relative = err / std::max(std::abs(r.value), kRelativeErrorFloor);
    w.absolute = err;
    s_.max_absolute = std::max(s_.max_absolute, err);
    if (std::abs(r.value) >= kRelativeErrorFloor && std::abs(r.value) < 3.4e38)
      s_.max_ulp = std::max(s_.max_ulp, ulpDistance(gpu_f, static_cast<float>(r.value)));
  }
  if (w.ratio > 1.0) ++s_.failures;
  s_.max_relative = std::max(s_.max_relative, w.relative);
  s_.max_bound_ratio = std::max(s_.max_bound_ratio, w.ratio);
  if (outcome_only_) return w.ratio;
  // Bin 0 holds the exact zeros; an infinite relative error (a NaN where the reference is finite)
  // goes to the last.
  const size_t bin =
      w.relative > 0.0 ? errorBin(w.relative, {kMinExponent, kBinsPerDecade, histogram_.size() - 1})
                       : 0;
  ++histogram_[bin];
  keepWorse(s_.worst, w, &WorstValue::ratio);
  keepWorse(s_.worst_relative, w, &WorstValue::relative);
  keepWorse(s_.worst_absolute, w, &WorstValue::absolute);
  addToProfile(s_.by_roughness, roughness_bin_, w.ratio, w.relative);
  addToProfile(s_.by_NoV, NoV_bin_, w.ratio, w.relative);
  return w.ratio;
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
      out.p99_relative = std::pow(10.0, kMinExponent + static_cast<double>(b) / kBinsPerDecade);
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
