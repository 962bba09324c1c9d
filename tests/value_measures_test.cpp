// The measures of a row's values (check/value_measures.h): in SIMD lanes bit for bit one value at a
// time, and a row added at once the statistics of its values added one after another.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "check/reference_block.h"
#include "check/term_stats.h"
#include "check/value_measures.h"
#include "reports/row_json.h"

namespace pbrcheck::check {
namespace {

using ref::GlslFloat;

GlslFloat refOf(double value, double bound, double bias) {
  GlslFloat r;
  r.value = value;
  r.bound = bound;
  r.bias = bias;
  return r;
}

// A row of `n` values with every case measureValue tells apart: exact, within and beyond the
// bound, below the relative floor, zero and subnormal, NaN and infinities on either side, no
// bound (NaN, inf), ill-conditioned bias, relative errors on a histogram bin's edge, in runs of a
// few components per configuration.
RowValues rowOfEveryCase(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RowValues row;
  for (int v = 0; v < n; ++v) {
    const double x = std::ldexp(0.5 + unit(rng), static_cast<int>(unit(rng) * 40.0) - 30);
    const auto gpu = static_cast<float>(x * (1.0 + (unit(rng) - 0.5) * 1e-6));
    double value = x, bound = std::abs(x) * 0x1p-23, bias = bound / 4.0;
    float g = gpu;
    switch (v % 16) {
      case 0:
        g = static_cast<float>(x);
        value = g;
        break;  // exact
      case 1:
        bound *= 1e-3;
        break;  // beyond the bound
      case 2:
        value = 1e-9;
        g = 2e-9f;
        break;  // below the floor
      case 3:
        value = 0.0;
        g = 0.0f;
        bound = 0.0;
        break;  // zero
      case 4:
        value = 1e-310;
        g = 0.0f;
        break;  // subnormal reference
      case 5:
        g = std::numeric_limits<float>::quiet_NaN();
        break;  // NaN where finite
      case 6:
        value = nan;
        g = std::numeric_limits<float>::quiet_NaN();
        break;  // both NaN
      case 7:
        value = inf;
        g = std::numeric_limits<float>::infinity();
        break;  // same inf
      case 8:
        value = -inf;
        g = std::numeric_limits<float>::infinity();
        break;  // other inf
      case 9:
        bound = nan;
        break;  // no bound known
      case 10:
        bound = inf;
        bias = inf;
        break;  // unbounded
      case 11:
        bias = std::abs(x);
        break;    // ill-conditioned
      case 12: {  // a relative error on a bin's edge, 10^(-8 + 5/64)
        value = 1.0;
        g = static_cast<float>(1.0 + std::pow(10.0, -8.0 + 5.0 / 64.0));
        break;
      }
      case 13:
        value = -x;
        g = -gpu;
        break;  // negative
      case 14:
        g = std::numeric_limits<float>::infinity();
        break;  // inf where finite
      default:
        break;
    }
    const GlslFloat r = refOf(value, bound, bias);
    row.push(
        v / 3, 1, [g](int) { return g; }, &r, static_cast<int8_t>(v % 7 - 1),
        static_cast<int8_t>((v / 3) % 20));
    row.run[row.runs - 1].component = v % 3;
  }
  return row;
}

uint64_t bitsOf(double x) { return std::bit_cast<uint64_t>(x); }

// Every field of two measures, bit for bit.
void expectSameMeasures(const RowMeasures& a, const RowMeasures& b, int n, std::string_view isa) {
  for (int v = 0; v < n; ++v) {
    const ValueMeasure x = a[v], y = b[v];
    SCOPED_TRACE(testing::Message() << isa << ", value " << v);
    EXPECT_EQ(bitsOf(x.ratio), bitsOf(y.ratio));
    EXPECT_EQ(bitsOf(x.relative), bitsOf(y.relative));
    EXPECT_EQ(bitsOf(x.absolute), bitsOf(y.absolute));
    EXPECT_EQ(x.bin, y.bin);
    EXPECT_EQ(x.finite, y.finite);
    EXPECT_EQ(x.kept, y.kept);
    for (int t = 0; t < kBiasTerms; ++t)
      EXPECT_EQ(bitsOf(x.bias_terms[t]), bitsOf(y.bias_terms[t]));
  }
  for (int c = 0; c < RowSummary::kCounts; ++c)
    EXPECT_EQ(a.summary.count[c], b.summary.count[c]) << isa << ", count " << c;
  for (int k = 0; k < RowSummary::kMaxima; ++k)
    EXPECT_EQ(bitsOf(a.summary.max[k]), bitsOf(b.summary.max[k])) << isa << ", maximum " << k;
}

TEST(MeasureRow, InEveryInstructionSetIsMeasureValueBitForBit) {
  for (const int n : {kMaxRowValues, 125, 3}) {  // whole passes of lanes, a tail, only a tail
    const RowValues row = rowOfEveryCase(n, 7);
    for (const bool with_bias : {true, false}) {
      const ReferenceIsa had = setReferenceIsa(ReferenceIsa::kScalar);
      RowMeasures scalar;
      measureRow(row, with_bias, scalar);
      for (ReferenceIsa isa : availableReferenceIsas()) {
        setReferenceIsa(isa);
        RowMeasures lanes;
        measureRow(row, with_bias, lanes);
        expectSameMeasures(lanes, scalar, n, name(isa));
      }
      setReferenceIsa(had);
    }
  }
}

TEST(MeasureRow, EachValueIsMeasureValue) {
  const RowValues row = rowOfEveryCase(64, 11);
  RowMeasures m;
  measureRow(row, true, m);
  for (int v = 0; v < row.n; ++v) {
    const ValueMeasure one = measureValue(static_cast<float>(row.gpu[v]),
                                          refOf(row.value[v], row.bound[v], row.bias[v]), true);
    EXPECT_EQ(bitsOf(m[v].ratio), bitsOf(one.ratio)) << v;
    EXPECT_EQ(m[v].bin, one.bin) << v;
  }
  EXPECT_EQ(m[5].ratio, INFINITY);  // NaN where the reference is finite
  EXPECT_EQ(m[6].ratio, 0.0);       // both NaN agree
  EXPECT_EQ(m[0].bin, 0);           // an exact value's bin
  EXPECT_FALSE(m[11].kept);         // ill-conditioned: out of the bias statistic
}

// The statistics of `row` added at once, or one value after another (each under its
// configuration's profile bins), in a row that checks bias or not, keeping all or the outcome.
std::string statisticsOf(const RowValues& row, bool at_once, bool bias, bool outcome_only) {
  TermAccumulator acc("F", {"r", "g", "b"}, bias);
  if (outcome_only) acc.keepOutcomeOnly();
  if (at_once) {
    acc.add(row);
  } else {
    for (int v = 0; v < row.n; ++v) {
      // profileBin's inverse: the bin's centre.
      const auto centre = [](int8_t b) { return b < 0 ? NAN : (b + 0.5) / ErrorProfile::kBins; };
      const RowValues::Run& run = row.runOf(v);
      acc.setProfileContext(centre(run.roughness_bin), centre(run.NoV_bin));
      acc.add(row.sampleOf(v), row.componentOf(v), static_cast<float>(row.gpu[v]),
              refOf(row.value[v], row.bound[v], row.bias[v]));
    }
  }
  const AccumulatorState state = acc.state();
  std::ostringstream out;
  out << reports::toJson(Row{"", acc.finish(), "", ""}).dump();
  for (const auto& [bin, values] : state.histogram) out << ' ' << bin << ':' << values;
  for (const auto& sum : state.bias_sums) out << ' ' << bitsOf(sum.value());
  out << ' ' << state.bias_values;
  return out.str();
}

TEST(TermAccumulator, ARowAddedAtOnceGivesTheStatisticsOfItsValuesOneByOne) {
  for (ReferenceIsa isa : availableReferenceIsas()) {
    const ReferenceIsa had = setReferenceIsa(isa);
    for (const int n : {kMaxRowValues, 77}) {
      const RowValues row = rowOfEveryCase(n, 3);
      for (const bool bias : {true, false})
        for (const bool outcome_only : {false, true})
          EXPECT_EQ(statisticsOf(row, true, bias, outcome_only),
                    statisticsOf(row, false, bias, outcome_only))
              << name(isa) << ", " << n << " values, bias " << bias << ", outcome only "
              << outcome_only;
    }
    setReferenceIsa(had);
  }
}

}  // namespace
}  // namespace pbrcheck::check
