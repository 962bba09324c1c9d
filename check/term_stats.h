// Error statistics of one term of an equivalence check: GPU float results against the double
// reference, each reference value carrying its fp32 error bound (reference/glsl_float.h).
#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "check/exact_sum.h"
#include "check/value_measures.h"
#include "reference/glsl_float.h"

namespace pbrcheck::check {

struct WorstValue {
  int64_t sample = -1;
  int component = 0;
  double gpu = 0.0, ref = 0.0, bound = 0.0;
  double ratio = 0.0;  // |gpu - ref| / allowed
  double relative = 0.0;
  double absolute = 0.0;  // |gpu - ref|, inf where only one of them is finite
};

// The largest error over the tolerance and the largest relative error in equal bins of one
// parameter of the configurations over [0, 1] (perceptual roughness, or NoV): where a term's error
// lives. Empty where the check gives no parameter values.
struct ErrorProfile {
  static constexpr int kBins = 20;
  std::vector<double> max_ratio, max_relative;
  std::vector<int64_t> values;
  bool empty() const { return values.empty(); }
};
// The bin of x in [0, 1] (clamped), -1 for a non-finite x: left out of the profile.
int profileBin(double x);

// The statistical check for small systematic errors (docs/TOLERANCES.md, "Bias"): the mean signed
// relative error e = (gpu - ref) / ref over a term's well-conditioned values, each weighted by
// w = 1 / beta, the inverse of its relative bias bound beta (reference/glsl_float.h), against the
// largest such mean a conforming GPU can give, sum(w beta) / sum(w), plus kBiasStandardErrors of
// the mean's own standard error. A wrong constant of a few ULP shifts every value one way and
// fails it, where each value alone stays within its tolerance.
inline constexpr double kBiasStandardErrors = 6.0;
struct BiasStats {
  bool checked = false;  // the stage applies it (validate's BRDF rows)
  int64_t values = 0;    // the well-conditioned values it is over
  double mean = 0.0;     // weighted mean of (gpu - ref) / ref
  double standard_error = 0.0;
  double bound = 0.0;      // the largest |mean| a conforming GPU may give
  double threshold = 0.0;  // bound + kBiasStandardErrors x standard_error
  double ratio = 0.0;      // |mean| / threshold: above 1 fails
  bool pass() const { return !checked || ratio <= 1.0; }
};

struct TermStats {
  std::string term;
  std::vector<std::string> components;
  int64_t samples = 0;  // configurations
  int64_t values = 0;   // configurations x components
  double max_relative = 0.0;
  double p99_relative = 0.0;  // upper edge of the histogram bin that holds the 99th percentile
  double max_absolute = 0.0;
  int64_t max_ulp = 0;
  int64_t gpu_nan = 0, gpu_inf = 0, ref_nan = 0, ref_inf = 0;
  int64_t unbounded = 0;  // reference values whose fp32 bound is infinite (ill-posed there)
  int64_t failures = 0;
  double max_bound_ratio = 0.0;  // largest |gpu - ref| / allowed: below 1 passes
  WorstValue worst;              // largest bound ratio
  WorstValue worst_relative;     // largest relative error
  WorstValue worst_absolute;     // largest absolute error
  ErrorProfile by_roughness, by_NoV;
  BiasStats bias;

  bool pass() const { return failures == 0 && bias.pass(); }
  // How close to failing: the larger of the worst value's err/tol and the bias ratio.
  double closeness() const;
};

// What a TermStats leaves out and a merge of accumulators needs: the histogram of relative errors
// (its bins that hold values) and the bias statistic's sums, exact (check/exact_sum.h). A shard's
// rows carry it (check/shard.h), so that merged shards give the statistics of the whole.
struct AccumulatorState {
  std::vector<std::pair<int, int64_t>> histogram;  // (bin, values), bins in order
  int64_t bias_values = 0;
  std::array<ExactSum, 6> bias_sums;  // of w, w e, w^2, w^2 e, w^2 e^2 and w beta
  friend bool operator==(const AccumulatorState&, const AccumulatorState&) = default;
};

// Collects comparisons of one term; partial accumulators merge in a fixed order, so parallel
// evaluation gives the same statistics as serial.
class TermAccumulator {
 public:
  TermAccumulator(std::string term, std::vector<std::string> components, bool check_bias = false);
  // Returns |gpu - ref| / tolerance (0 where both are the same non-finite value, inf where only
  // one is non-finite).
  double add(int64_t sample, int component, float gpu, ref::GlslFloat ref);
  // add() of each value of `values` in order, each in the error profiles' bins it names.
  void add(const RowValues& values);
  // The roughness and NoV of the configuration whose values come next, for the error profiles
  // (values added before any call are left out of them).
  void setProfileContext(double roughness, double NoV);
  void merge(const TermAccumulator& later);
  TermAccumulator emptyCopy() const {
    TermAccumulator e(s_.term, s_.components, s_.bias.checked);
    e.outcome_only_ = outcome_only_;
    return e;
  }
  // Keep only what a row's verdict and a mutant's outcome read (check/stage.h mutantOutcome): the
  // counts, the failures, the largest err/tol and the bias statistic; no histogram (p99), worst
  // values or profiles (empty in finish()'s statistics), and no largest relative, absolute or ULP
  // error of a finite pair (0 there).
  void keepOutcomeOnly() { outcome_only_ = true; }
  TermStats finish() const;

  // Everything finish() does not keep, and the accumulator rebuilt from both: resumed(x.finish(),
  // x.state()) merges and finishes as x does.
  AccumulatorState state() const;
  static TermAccumulator resumed(const TermStats& stats, const AccumulatorState& state);

 private:
  void addToBias(int n, const RowMeasures& m);
  void addToCounts(const RowValues& in, const RowMeasures& m);
  static void keepWorst(const RowValues& in, const double* error, double largest_error,
                        double WorstValue::*measure, WorstValue& worst, const RowMeasures& m);
  void addRowToProfiles(const RowValues& in, const RowMeasures& m);
  // What add() does with a value's measures (check/value_measures.h) but its bias statistic's.
  void accumulateError(int64_t sample, int component, double gpu, double value, double bound,
                       const ValueMeasure& m, int roughness_bin, int NoV_bin);

  TermStats s_;
  int64_t samples_ = 0;  // distinct configurations added (they arrive in order)
  int64_t last_sample_ = -1;
  std::vector<int64_t> histogram_;  // of relative errors, kRelativeErrorBins
  // Sums over the bias statistic's values of w, w e, w^2, w^2 e, w^2 e^2 and w beta: those added
  // here in double, in order, and those merged in, exactly (so that the grouping of the merges,
  // chunks or shards, does not change the sum).
  using Sum = BiasTerm;
  static constexpr int kSums = kBiasTerms;
  int64_t bias_values_ = 0;
  std::array<double, kSums> added_{};
  std::array<ExactSum, kSums> merged_;
  double sum(Sum s) const;
  int roughness_bin_ = -1, NoV_bin_ = -1;
  bool outcome_only_ = false;
};

// Runs add(k, rows) for k in [0, count) in parallel chunks, each into its own copy of `rows`,
// merged in chunk order: the statistics do not depend on the thread count.
template <class F>
void accumulateInOrder(std::vector<TermAccumulator>& rows, int64_t count, int64_t chunk, F&& add) {
  const int64_t chunks = (count + chunk - 1) / chunk;
  std::vector<std::vector<TermAccumulator>> parts(static_cast<size_t>(chunks));
  tbb::parallel_for(int64_t{0}, chunks, [&](int64_t c) {
    std::vector<TermAccumulator> local;
    for (const auto& r : rows) local.push_back(r.emptyCopy());
    for (int64_t k = c * chunk; k < std::min(count, (c + 1) * chunk); ++k) add(k, local);
    parts[static_cast<size_t>(c)] = std::move(local);
  });
  for (const auto& p : parts)
    for (size_t t = 0; t < rows.size(); ++t) rows[t].merge(p[t]);
}

// The same for one row.
template <class F>
void accumulateInOrder(TermAccumulator& row, int64_t count, int64_t chunk, F&& add) {
  std::vector<TermAccumulator> rows{row.emptyCopy()};
  accumulateInOrder(rows, count, chunk,
                    [&](int64_t k, std::vector<TermAccumulator>& acc) { add(k, acc[0]); });
  row.merge(rows[0]);
}

// Distance in units in the last place between two finite floats (0 for a == b, 1 for neighbours).
int64_t ulpDistance(float a, float b);

}  // namespace pbrcheck::check
