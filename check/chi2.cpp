#include "check/chi2.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace pbrcheck::check {
namespace {

constexpr double kPi = std::numbers::pi;

// A cell is empty when its expected count is below this: under the null hypothesis a sample lands
// in any of the 12800 cells of the default table with probability below 1.3e-5, far beneath any
// significance in use, so a sample there rejects it (Mitsuba: pdf == 0 and histogram != 0).
constexpr double kEmptyExpected = 1e-9;

// The pdf's integral over the sphere must be 1 to this (Mitsuba checks the sum of its table).
constexpr double kIntegralTolerance = 1e-3;

// Cell integrals by nested adaptive Gauss-Kronrod (G7, K15): an interval is bisected while
// |K15 - G7| exceeds its share of the tolerance (QUADPACK's QAG, Piessens et al. 1983, with the
// plain error estimate), at most kOuterDepth times over theta and kInnerDepth over phi. The cells
// are small, so a smooth pdf converges on the first 15 x 15 nodes; a peaked lobe is refined
// (2^-10 of a cell resolves GGX down to alpha ~ 1e-4). A discontinuity that crosses a cell (a
// hemisphere about a tilted axis) stops the inner integrals at their depth limit, and the outer
// one stops where its error is that of its inner integrals (bisecting cannot reduce it). Against
// the exact integrals of a hemisphere tilted by 0.5 rad this leaves sum (error^2 / expected) =
// 1.2e-10 N over the table, far below the statistic's noise sqrt(2 dof), in 0.25 s on 2 cores.
// (Boost 1.74's adaptive gauss_kronrod compares an error that it does not scale to the
// sub-interval, and refines every peak to its depth limit: 15 to 200 times slower here.)
using Kronrod = boost::math::quadrature::gauss_kronrod<double, 15>;
using Gauss = boost::math::quadrature::gauss<double, 7>;
constexpr double kRelativeTolerance = 1e-7;
constexpr double kAbsoluteTolerance = 1e-15;  // in probability: 1e-7 samples at 1e8 samples
constexpr int kOuterDepth = 10, kInnerDepth = 10;
// |K15 - G7| below this fraction of the integral is rounding (the integrands are non-negative).
constexpr double kRoundoff = 50 * std::numeric_limits<double>::epsilon();

struct Estimate {
  double value = 0.0, error = 0.0;
};

struct Panel {
  double value, error;  // K15, |K15 - G7|
  double noise;         // the K15-weighted errors of the integrand's own values
};

// K15 over [a, b] of f, which returns an Estimate (an inner integral and its error); the Gauss
// nodes are the Kronrod nodes of even index.
template <class F>
Panel kronrod15(const F& f, double a, double b) {
  const auto& x = Kronrod::abscissa();
  const auto& wk = Kronrod::weights();
  const auto& wg = Gauss::weights();
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const Estimate f0 = f(c);
  double k = wk[0] * f0.value, g = wg[0] * f0.value, noise = wk[0] * f0.error;
  for (size_t i = 1; i < x.size(); ++i) {
    const Estimate lo = f(c - h * x[i]), hi = f(c + h * x[i]);
    const double s = lo.value + hi.value;
    k += wk[i] * s;
    if (i % 2 == 0) g += wg[i / 2] * s;
    noise += wk[i] * (lo.error + hi.error);
  }
  return {k * h, std::abs(k - g) * h, noise * h};
}

// An interval is accepted when its error is within its share of the tolerance, is rounding, or is
// that of the integrand's own values. The error returned sums those of the accepted intervals.
template <class F>
Estimate refine(const F& f, double a, double b, const Panel& p, double tolerance, int depth) {
  if (depth == 0 || p.error <= tolerance || p.error <= p.noise ||
      p.error <= kRoundoff * std::abs(p.value))
    return {p.value, std::max(p.error, p.noise)};
  const double m = 0.5 * (a + b);
  const Estimate lo = refine(f, a, m, kronrod15(f, a, m), 0.5 * tolerance, depth - 1);
  const Estimate hi = refine(f, m, b, kronrod15(f, m, b), 0.5 * tolerance, depth - 1);
  return {lo.value + hi.value, lo.error + hi.error};
}

// The integral of f over [a, b] to max(kRelativeTolerance |integral|, absolute).
template <class F>
Estimate integrate(const F& f, double a, double b, double absolute, int depth) {
  const Panel p = kronrod15(f, a, b);
  return refine(f, a, b, p, std::max(kRelativeTolerance * std::abs(p.value), absolute), depth);
}

struct CellIntegral {
  double probability = 0.0;  // the integral of the pdf over the cell
  int64_t bad_values = 0;    // evaluations that were negative or not finite (taken as 0)
  glm::dvec3 bad_direction{0.0};
  double bad_value = 0.0;  // the first of them, in the quadrature's (deterministic) order
};

// The integral of pdf(theta, phi) sin(theta) over [t0, t1] x [p0, p1].
CellIntegral integrateCell(const std::function<double(const glm::dvec3&)>& pdf, double t0,
                           double t1, double p0, double p1) {
  CellIntegral cell;
  auto over_phi = [&](double theta) {
    const double sin_t = std::sin(theta), cos_t = std::cos(theta);
    auto density = [&](double phi) {
      const glm::dvec3 d(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t);
      const double p = pdf(d);
      if (std::isfinite(p) && p >= 0.0) return Estimate{p, 0.0};
      if (cell.bad_values++ == 0) {
        cell.bad_direction = d;
        cell.bad_value = p;
      }
      return Estimate{};
    };
    if (!(sin_t > 0.0)) return Estimate{};
    // The inner integral's error reaches the cell multiplied by sin(theta) (t1 - t0).
    const double absolute = kAbsoluteTolerance / (sin_t * (t1 - t0));
    const Estimate inner = integrate(density, p0, p1, absolute, kInnerDepth);
    return Estimate{sin_t * inner.value, sin_t * inner.error};
  };
  cell.probability = integrate(over_phi, t0, t1, kAbsoluteTolerance, kOuterDepth).value;
  return cell;
}

struct Binning {
  std::vector<int32_t> cell_of;  // per direction; -1 where it is not finite or has length 0
  std::vector<int64_t> counts;   // per cell, theta-major
  int64_t valid = 0, invalid = 0;
  int64_t first_invalid = -1;
};

// The cell of each direction, by theta = atan2(|xy|, z) (accurate at the poles, where acos(z) is
// not) and phi = atan2(y, x) in [0, 2 pi), as pbrt-v4 bins them.
Binning binDirections(const std::vector<glm::dvec3>& directions, const Chi2Options& o) {
  Binning b;
  b.cell_of.resize(directions.size());
  tbb::parallel_for(size_t{0}, directions.size(), [&](size_t k) {
    const glm::dvec3 d = directions[k];
    const double length = glm::length(d);
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) ||
        !(length > 0.0 && length < INFINITY)) {
      b.cell_of[k] = -1;
      return;
    }
    const glm::dvec3 u = d / length;
    const double theta = std::atan2(std::hypot(u.x, u.y), u.z);
    double phi = std::atan2(u.y, u.x);
    if (phi < 0.0) phi += 2.0 * kPi;
    const int i = std::clamp(static_cast<int>(theta / kPi * o.theta_bins), 0, o.theta_bins - 1);
    const int j = std::clamp(static_cast<int>(phi / (2.0 * kPi) * o.phi_bins), 0, o.phi_bins - 1);
    b.cell_of[k] = i * o.phi_bins + j;
  });
  b.counts.assign(static_cast<size_t>(o.theta_bins) * o.phi_bins, 0);
  for (size_t k = 0; k < directions.size(); ++k) {
    const int32_t c = b.cell_of[k];
    if (c < 0) {
      if (b.invalid++ == 0) b.first_invalid = static_cast<int64_t>(k);
    } else {
      ++b.counts[static_cast<size_t>(c)];
      ++b.valid;
    }
  }
  return b;
}

void validate(const Chi2Options& o) {
  if (o.theta_bins < 1 || o.phi_bins < 1)
    throw std::invalid_argument("chi2Test: theta_bins and phi_bins must be at least 1");
  if (!(o.min_expected >= 0.0))
    throw std::invalid_argument("chi2Test: min_expected must be non-negative");
  if (!(o.significance > 0.0 && o.significance < 1.0))
    throw std::invalid_argument("chi2Test: significance must lie in (0, 1)");
}

template <class... Args>
std::string format(const char* fmt, Args... args) {
  const int n = std::snprintf(nullptr, 0, fmt, args...);
  std::string s(static_cast<size_t>(n), '\0');
  std::snprintf(s.data(), s.size() + 1, fmt, args...);
  return s;
}

std::string cellName(int cell, const Chi2Options& o) {
  const int i = cell / o.phi_bins, j = cell % o.phi_bins;
  const double dt = kPi / o.theta_bins, dp = 2.0 * kPi / o.phi_bins;
  return format("theta [%.4f, %.4f], phi [%.4f, %.4f]", i * dt, (i + 1) * dt, j * dp, (j + 1) * dp);
}

struct Pearson {
  double statistic = 0.0;
  int cells = 0, pooled = 0;
};

// Pearson's statistic over the cells in `order`, with the pooling of pbrt-v4's Chi2Test: in
// increasing expected count (ties by index, so the order is fixed), the cells below min_expected
// form one cell; if that stays below min_expected, the smallest regular cell joins it.
Pearson pearson(std::vector<int> order, const std::vector<double>& expected,
                const std::vector<int64_t>& observed, double min_expected) {
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return expected[static_cast<size_t>(a)] < expected[static_cast<size_t>(b)];
  });
  Pearson r;
  double pooled_observed = 0.0, pooled_expected = 0.0;
  size_t k = 0;
  auto pool = [&](int c) {
    pooled_observed += static_cast<double>(observed[static_cast<size_t>(c)]);
    pooled_expected += expected[static_cast<size_t>(c)];
    ++r.pooled;
  };
  while (k < order.size() && expected[static_cast<size_t>(order[k])] < min_expected)
    pool(order[k++]);
  if (r.pooled > 0 && pooled_expected < min_expected && k < order.size()) pool(order[k++]);
  for (; k < order.size(); ++k) {
    const double e = expected[static_cast<size_t>(order[k])];
    const double diff = static_cast<double>(observed[static_cast<size_t>(order[k])]) - e;
    r.statistic += diff * diff / e;
    ++r.cells;
  }
  if (r.pooled > 0) {
    const double diff = pooled_observed - pooled_expected;
    r.statistic += diff * diff / pooled_expected;
    ++r.cells;
  }
  return r;
}

}  // namespace

Chi2Result chi2Test(const std::vector<glm::dvec3>& directions,
                    const std::function<double(const glm::dvec3&)>& pdf,
                    const Chi2Options& options) {
  validate(options);
  const Chi2Options& o = options;
  const int table = o.theta_bins * o.phi_bins;
  Chi2Result r;
  std::vector<std::string> failures;

  const Binning bins = binDirections(directions, o);
  r.non_finite_directions = bins.invalid;
  if (bins.invalid > 0) {
    const glm::dvec3 d = directions[static_cast<size_t>(bins.first_invalid)];
    failures.push_back(
        format("%lld directions are not finite or have length 0 (first: #%lld = (%g, %g, %g))",
               static_cast<long long>(bins.invalid), static_cast<long long>(bins.first_invalid),
               d.x, d.y, d.z));
  }
  if (bins.valid == 0)
    failures.push_back(format("no valid directions among %zu", directions.size()));

  // Each cell is integrated by one task into its own slot, and summed in order: deterministic.
  std::vector<CellIntegral> cells(static_cast<size_t>(table));
  const double dt = kPi / o.theta_bins, dp = 2.0 * kPi / o.phi_bins;
  tbb::parallel_for(0, table, [&](int c) {
    const int i = c / o.phi_bins, j = c % o.phi_bins;
    cells[static_cast<size_t>(c)] = integrateCell(pdf, i * dt, (i + 1) * dt, j * dp, (j + 1) * dp);
  });
  int64_t bad_cells = 0;
  int first_bad = -1;
  for (int c = 0; c < table; ++c) {
    r.pdf_integral += cells[static_cast<size_t>(c)].probability;
    if (cells[static_cast<size_t>(c)].bad_values > 0 && bad_cells++ == 0) first_bad = c;
  }
  if (bad_cells > 0) {
    const CellIntegral& b = cells[static_cast<size_t>(first_bad)];
    failures.push_back(
        format("pdf is negative or not finite in %lld cells (first: pdf(%.17g, %.17g, %.17g) = %g)",
               static_cast<long long>(bad_cells), b.bad_direction.x, b.bad_direction.y,
               b.bad_direction.z, b.bad_value));
  }
  if (!(std::abs(r.pdf_integral - 1.0) <= kIntegralTolerance))
    failures.push_back(format("pdf integrates to %.6f over the sphere, not 1 (tolerance %g)",
                              r.pdf_integral, kIntegralTolerance));

  // Expected counts. A cell that integrates to ~0 but holds a sample where the pdf is positive is a
  // sliver of the pdf's support that the quadrature's nodes missed: it stays in the statistic
  // (with its tiny expected count, so pooled) rather than failing a correct sampler.
  std::vector<double> expected(static_cast<size_t>(table));
  for (int c = 0; c < table; ++c)
    expected[static_cast<size_t>(c)] =
        cells[static_cast<size_t>(c)].probability * static_cast<double>(bins.valid);
  std::vector<char> supported(static_cast<size_t>(table), 0);
  for (size_t k = 0; k < directions.size(); ++k) {
    const int32_t c = bins.cell_of[k];
    if (c < 0 || expected[static_cast<size_t>(c)] >= kEmptyExpected ||
        supported[static_cast<size_t>(c)])
      continue;
    const double p = pdf(glm::normalize(directions[k]));
    if (std::isfinite(p) && p > 0.0) supported[static_cast<size_t>(c)] = 1;
  }
  std::vector<int> order;
  int worst_empty = -1;
  for (int c = 0; c < table; ++c) {
    const int64_t observed = bins.counts[static_cast<size_t>(c)];
    if (expected[static_cast<size_t>(c)] >= kEmptyExpected || supported[static_cast<size_t>(c)]) {
      order.push_back(c);
    } else if (observed > 0) {
      r.samples_in_zero_pdf_cells += observed;
      if (worst_empty < 0 || observed > bins.counts[static_cast<size_t>(worst_empty)])
        worst_empty = c;
    }
  }
  if (r.samples_in_zero_pdf_cells > 0)
    failures.push_back(
        format("%lld samples in cells where the pdf integrates to 0 (most: %lld in %s)",
               static_cast<long long>(r.samples_in_zero_pdf_cells),
               static_cast<long long>(bins.counts[static_cast<size_t>(worst_empty)]),
               cellName(worst_empty, o).c_str()));

  const Pearson chi2 = pearson(std::move(order), expected, bins.counts, o.min_expected);
  r.statistic = chi2.statistic;
  r.cells = chi2.cells;
  r.pooled_cells = chi2.pooled;
  r.degrees_of_freedom = r.cells - 1;  // the pdf has no parameters fitted to the samples
  if (r.degrees_of_freedom < 1) {
    r.p_value = 0.0;
    failures.push_back(format("%d degrees of freedom after pooling: too few samples or cells",
                              r.degrees_of_freedom));
  } else {
    r.p_value = std::isfinite(r.statistic)
                    ? boost::math::gamma_q(0.5 * r.degrees_of_freedom, 0.5 * r.statistic)
                    : 0.0;
  }
  const std::string summary = format(
      "chi^2 = %.1f with %d dof, p-value %.3g %s significance %.3g (%d cells, %d pooled; pdf "
      "integral %.6f)",
      r.statistic, r.degrees_of_freedom, r.p_value,
      r.p_value < o.significance ? "<" : ">=", o.significance, table, r.pooled_cells,
      r.pdf_integral);
  if (r.degrees_of_freedom >= 1 && !(r.p_value >= o.significance))
    failures.push_back("the samples do not follow the pdf: " + summary);

  r.pass = failures.empty();
  if (r.pass) r.message = summary;
  for (size_t f = 0; f < failures.size(); ++f) r.message += (f ? "; " : "") + failures[f];
  return r;
}

double sidakSignificance(double alpha, int tests) {
  if (!(alpha > 0.0 && alpha < 1.0) || tests < 1)
    throw std::invalid_argument("sidakSignificance: alpha must lie in (0, 1) and tests be >= 1");
  // 1 - (1 - alpha)^(1 / tests), without the cancellation of the direct form.
  return -std::expm1(std::log1p(-alpha) / tests);
}

}  // namespace pbrcheck::check
