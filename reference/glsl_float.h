// GlslFloat: a double-precision value that carries a bound on how far an fp32 GLSL evaluation of
// the same expression may land from it.
//
// The reference BRDF is written once, as templates over a scalar type. With `double` it is the
// double-precision reference. With `GlslFloat` the same code also propagates, operation by
// operation, the error that OpenGL allows a conforming GPU: GLSL 4.60 specification §4.7.1
// ("Range and Precision"):
//   a + b, a - b, a * b        correctly rounded                       -> u |x|, u = 2^-24
//   a / b, 1.0 / b             2.5 ULP                                 (b in [2^-126, 2^126])
//   inversesqrt                2 ULP
//   sqrt                       inherited from 1.0 / inversesqrt()      -> 4.5 ULP
//   exp2(x)                    3 + 2 |x| ULP
//   log2(x)                    3 ULP outside [0.5, 2], absolute 2^-21 inside
//   pow(x, y)                  inherited from exp2(y * log2(x))
//   dot                        x0 y0 + x1 y1 + x2 y2 in any order: Higham's bound gamma_3 sum|x_i
//   y_i|
//                              ("Accuracy and Stability of Numerical Algorithms", eq. 3.5)
//   cross, normalize, length, mix, reflect: inherited from their definitions in + - * and the
//   functions above (see glsl_math.h, which writes them that way).
//   Denormal results may be flushed to zero (§4.7.1), so every operation may also lose FLT_MIN.
//
// `value` is the exact-as-double result of the intended real expression; `bound` is an upper
// bound on |fp32 result - value|, from first-order forward error analysis in which monotone
// functions propagate input intervals exactly. Literals enter with their own rounding to float
// (0.04 is not a float); inputs read from float data enter with bound 0.
//
// `bias` bounds the systematic part of that error, |E[fp32 result] - value|, the mean over
// inputs that vary (a sweep), which the statistical check of docs/TOLERANCES.md compares with the
// mean signed error. A correctly rounded + - * (round to nearest) is unbiased where its exact
// result falls anywhere within a ULP, whatever the order or the fma contraction; inputs with a
// structure (an exact float plus a term below half its ULP, which always rounds back down) make
// its mean error a small fraction of its bound, allowed as kRoundingBias. An operation that GLSL
// only bounds in ULP (/, inversesqrt, sqrt, exp2, log2, pow, the trigonometric functions) may be
// off by its whole allowance in one direction on every input, and so may the rounding of a literal
// to float and the flush of a denormal to zero: they add their bound to the bias. Errors carried in
// propagate to first order by the derivative, and to second order by the curvature over the input's
// interval (E[f(x + e)] - f(x) ~ f''(x) E[e^2] / 2).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

// The arithmetic below is the inner loop of every bounded reference evaluation: forced inline, so
// that a term's forms (reference/forms.h) cost their arithmetic and not calls.
#if defined(__GNUC__)
#define PBRCHECK_HOT inline __attribute__((always_inline))
#else
#define PBRCHECK_HOT inline
#endif

namespace pbrcheck::ref {

inline constexpr double kUnitRoundoff = 0x1p-24;  // correctly rounded fp32 operation
inline constexpr double kUlpScale = 0x1p-23;      // one ULP of x is at most 2^-23 |x|
inline constexpr double kFltMin = 0x1p-126;       // smallest normal float (flush-to-zero loss)

// One ULP of a float of magnitude |x|: 2^(e - 23) in the binade [2^e, 2^(e + 1)) (between 2^-24
// and 2^-23 of |x|), the spacing of the denormals below FLT_MIN.
inline double ulpOf(double x) {
  x = std::abs(x);
  if (!(x >= kFltMin)) return 0x1p-149;
  if (!std::isfinite(x)) return INFINITY;
  // x's binary exponent field with the mantissa cleared is 2^e; 23 less is 2^(e - 23).
  uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  bits = (bits & 0x7ff0000000000000ull) - (uint64_t{23} << 52);
  double ulp = 0.0;
  std::memcpy(&ulp, &bits, sizeof ulp);
  return ulp;
}

// Bound for an error of `n` ULP on a result of magnitude at most |x| (the ULP of |x|'s binade,
// the largest in [0, |x|]), and the flush of a denormal to zero.
inline double ulps(double n, double x) { return n * (ulpOf(x) + kFltMin); }

// The mean rounding error allowed a correctly rounded operation over a sweep: 1/8 of its bound.
// Measured: the f0 + (f90 - f0) x^5 of the shipped F_Schlick(f90), whose x^5 is often below half a
// ULP of f0, has a mean of 0.02 u (docs/TOLERANCES.md).
inline constexpr double kRoundingBias = kUnitRoundoff / 8.0;

struct GlslFloat {
  double value;  // uninitialised by default, like a float (glm's vector unions need that)
  double bound;
  double bias;  // <= bound

  // One configuration (GlslFloatLanes, glsl_float_lanes.h, holds several).
  static constexpr size_t kLanes = 1;

  GlslFloat() = default;
  // A constant of the shader or an input: its only error is its own rounding to float, the same
  // on every evaluation.
  GlslFloat(double c)
      : value(c), bound(std::abs(static_cast<double>(static_cast<float>(c)) - c)), bias(bound) {}
  // A value with an error bound `b`, all of which may be systematic unless `systematic` says less.
  __attribute__((always_inline)) static GlslFloat withBound(double v, double b,
                                                            double systematic = INFINITY) {
    GlslFloat r;
    r.value = v;
    r.bound = b;
    r.bias = std::min(b, systematic);
    return r;
  }
};

// Interval [v - b, v + b] mapped through a monotone f; returns the larger distance from f(v).
template <class F>
double propagateMonotone(F f, double v, double b, double lo_domain = -INFINITY) {
  const double fv = f(v);
  const double a = f(std::max(v - b, lo_domain));
  const double c = f(v + b);
  return std::max(std::abs(a - fv), std::abs(c - fv));
}

// The bias that a smooth monotone f carries over from x: its input bias through the slope, plus
// the curvature over the input's interval, |f(v + b) + f(v - b) - 2 f(v)| / 2 (second order).
template <class F>
double propagateBias(F f, GlslFloat x, double lo_domain = -INFINITY) {
  const double first = propagateMonotone(f, x.value, x.bias, lo_domain);
  const double lo = std::max(x.value - x.bound, lo_domain);
  const double curvature = std::abs(f(x.value + x.bound) + f(lo) - 2.0 * f(x.value)) / 2.0;
  return first + curvature;
}

PBRCHECK_HOT GlslFloat operator-(GlslFloat a) {
  return GlslFloat::withBound(-a.value, a.bound, a.bias);
}

PBRCHECK_HOT GlslFloat operator+(GlslFloat a, GlslFloat b) {
  // u(|a|+|b|) rather than u|a+b|: a sum that cancels keeps the rounding error of its terms.
  const double v = a.value + b.value;
  return GlslFloat::withBound(
      v, a.bound + b.bound + kUnitRoundoff * (std::abs(a.value) + std::abs(b.value)) + kFltMin,
      a.bias + b.bias + kRoundingBias * (std::abs(a.value) + std::abs(b.value)) + kFltMin);
}
PBRCHECK_HOT GlslFloat operator-(GlslFloat a, GlslFloat b) { return a + (-b); }

// x * e where a zero times an unbounded error is 0, not NaN: an exact 0 factor (bound 0, such as
// a clamped NoL) keeps the product exactly 0 whatever the other factor's uncertainty.
PBRCHECK_HOT double scaleBound(double x, double e) { return (x == 0.0 || e == 0.0) ? 0.0 : x * e; }

PBRCHECK_HOT GlslFloat operator*(GlslFloat a, GlslFloat b) {
  const double v = a.value * b.value;
  const double prop = scaleBound(std::abs(a.value), b.bound) +
                      scaleBound(std::abs(b.value), a.bound) + scaleBound(a.bound, b.bound);
  // E[(a + ea)(b + eb)] - ab = a E[eb] + b E[ea] + E[ea eb], the last at most |ea| |eb|.
  const double bias = scaleBound(std::abs(a.value), b.bias) +
                      scaleBound(std::abs(b.value), a.bias) + scaleBound(a.bound, b.bound);
  return GlslFloat::withBound(v, prop + kUnitRoundoff * (std::abs(v) + prop) + kFltMin,
                              bias + kRoundingBias * std::abs(v) + kFltMin);
}

inline GlslFloat operator/(GlslFloat a, GlslFloat b) {
  const double q = a.value / b.value;
  const double denom = std::abs(b.value) - b.bound;
  if (!(denom > 0.0)) return GlslFloat::withBound(q, INFINITY);  // divisor may be zero: no bound
  const double prop = (a.bound + scaleBound(std::abs(q), b.bound)) / denom;
  const double own = ulps(2.5, std::abs(q) + prop);
  // 1 / (b + e) = (1 / b)(1 - e / b + e^2 / b^2 ...): the bias of a over b, of b times q / b,
  // and the second-order (eb / b)^2 q and ea eb / b^2.
  const double second = (scaleBound(std::abs(q), b.bound) + a.bound) * b.bound / (denom * denom);
  const double bias = (a.bias + scaleBound(std::abs(q), b.bias)) / denom + second;
  return GlslFloat::withBound(q, prop + own, bias + own);
}

inline GlslFloat& operator+=(GlslFloat& a, GlslFloat b) { return a = a + b; }
inline GlslFloat& operator-=(GlslFloat& a, GlslFloat b) { return a = a - b; }
inline GlslFloat& operator*=(GlslFloat& a, GlslFloat b) { return a = a * b; }
inline GlslFloat& operator/=(GlslFloat& a, GlslFloat b) { return a = a / b; }

// Comparisons decide control flow by the reference value (the GPU takes the same branch except
// within `bound` of the threshold).
inline bool operator<(GlslFloat a, GlslFloat b) { return a.value < b.value; }
inline bool operator>(GlslFloat a, GlslFloat b) { return a.value > b.value; }
inline bool operator<=(GlslFloat a, GlslFloat b) { return a.value <= b.value; }
inline bool operator>=(GlslFloat a, GlslFloat b) { return a.value >= b.value; }
inline bool operator==(GlslFloat a, GlslFloat b) { return a.value == b.value; }
inline bool operator!=(GlslFloat a, GlslFloat b) { return a.value != b.value; }

// Exact operations (GLSL: min, max, clamp, abs are exact); 1-Lipschitz, so the interval maps.
// Near their kinks (|a| within its bound of 0; a and b within their bounds of each other) they
// can turn a symmetric error into a one-sided one: the bias there is the whole bound.
PBRCHECK_HOT GlslFloat abs(GlslFloat a) {
  const bool near_kink = std::abs(a.value) <= a.bound;
  return GlslFloat::withBound(std::abs(a.value), a.bound, near_kink ? a.bound : a.bias);
}
PBRCHECK_HOT GlslFloat max(GlslFloat a, GlslFloat b) {
  const double v = std::max(a.value, b.value);
  const double hi = std::max(a.value + a.bound, b.value + b.bound);
  const double lo = std::max(a.value - a.bound, b.value - b.bound);
  const double bound = std::max(hi - v, v - lo);
  const bool near_kink = std::abs(a.value - b.value) <= a.bound + b.bound;
  const double bias = near_kink ? bound : (a.value > b.value ? a.bias : b.bias);
  return GlslFloat::withBound(v, bound, bias);
}
PBRCHECK_HOT GlslFloat min(GlslFloat a, GlslFloat b) { return -max(-a, -b); }

inline GlslFloat inversesqrt(GlslFloat x) {
  const double v = 1.0 / std::sqrt(x.value);
  const double prop =
      x.value - x.bound > 0.0
          ? propagateMonotone([](double t) { return 1.0 / std::sqrt(t); }, x.value, x.bound)
          : INFINITY;
  const double spec = ulps(2.0, v + prop);
  const double bias =
      std::isfinite(prop) ? propagateBias([](double t) { return 1.0 / std::sqrt(t); }, x) : prop;
  return GlslFloat::withBound(v, prop + spec, bias + spec);
}

inline GlslFloat sqrt(GlslFloat x) {
  const auto f = [](double t) { return std::sqrt(t); };
  const double v = std::sqrt(x.value);
  const double prop = propagateMonotone(f, x.value, x.bound, 0.0);
  const double spec = ulps(4.5, v + prop);
  return GlslFloat::withBound(v, prop + spec, propagateBias(f, x, 0.0) + spec);
}

inline GlslFloat exp2(GlslFloat x) {
  const auto f = [](double t) { return std::exp2(t); };
  const double v = std::exp2(x.value);
  const double prop = propagateMonotone(f, x.value, x.bound);
  const double spec = v == 0.0 ? kFltMin : ulps(3.0 + 2.0 * std::abs(x.value), v + prop);
  return GlslFloat::withBound(v, prop + spec, propagateBias(f, x) + spec);
}

inline GlslFloat log2(GlslFloat x) {
  const auto f = [](double t) { return std::log2(t); };
  const double v = std::log2(x.value);
  const double prop = x.value - x.bound > 0.0 ? propagateMonotone(f, x.value, x.bound) : INFINITY;
  const double spec = (x.value >= 0.5 && x.value <= 2.0) ? 0x1p-21 : ulps(3.0, std::abs(v));
  const double bias = std::isfinite(prop) ? propagateBias(f, x) : prop;
  return GlslFloat::withBound(v, prop + spec, bias + spec);
}

// The relative error GLSL allows pow(x, y) = exp2(y * log2(x)) itself, x > 0: log2's, carried
// through the product and exp2, and exp2's own. A function of x and y alone.
inline double powRelativeSpecification(double x, double y) {
  const double l = std::log2(x);
  const double log_err = (x >= 0.5 && x <= 2.0) ? 0x1p-21 : ulps(3.0, std::abs(l));
  const double m = y * l;
  const double m_err = std::abs(y) * log_err + kUnitRoundoff * std::abs(m);
  // exp2 near m: relative error ln2 * m_err from its argument, plus its own 3 + 2|m| ULP.
  return std::expm1(std::log(2.0) * m_err) + ulps(3.0 + 2.0 * std::abs(m), 1.0);
}

// The last (x, y) each thread evaluated powRelativeSpecification at, by a hash of x: the reference
// takes the same power of the same value in several rows and forms (Schlick's (1 - LoH)^5 in
// F_Schlick, specularBRDF and computeDirect), and the two library calls are most of pow's cost.
// A pure function, so the kept value is the computed one, bit for bit.
struct PowMemo {
  static constexpr size_t kEntries = 64;
  struct Entry {
    uint64_t x_bits = 0;
    double y = 0.0, relative = 0.0;
    bool valid = false;
  };
  Entry entries[kEntries];
};
inline constinit thread_local PowMemo t_pow_memo;

PBRCHECK_HOT double powRelativeSpecificationKept(double x, double y) {
  uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  PowMemo::Entry& e = t_pow_memo.entries[(bits ^ (bits >> 29)) % PowMemo::kEntries];
  if (e.valid && e.x_bits == bits && e.y == y) return e.relative;
  e = {bits, y, powRelativeSpecification(x, y), true};
  return e.relative;
}

// The error GLSL allows pow(x, y) itself at x^y = v whose propagated bound is `prop`.
PBRCHECK_HOT double powSpecification(double x, double y, double v, double prop) {
  double spec = kFltMin;
  if (x > 0.0) spec += scaleBound(powRelativeSpecificationKept(x, y), v + prop);
  return spec;
}

// pow(x, y) for a constant exponent y > 0 and x >= 0, as GLSL defines it: exp2(y * log2(x)).
// Written out here so that x -> 0 (log2 -> -inf, result -> 0) stays finite in the bound.
// x^y in double: the exponents of shaders (2, 4, 5) by products, the rest by std::pow: the same
// values to a few double ULP, without six calls of std::pow per evaluation.
PBRCHECK_HOT double powByConstant(double x, double y) {
  const int n = static_cast<int>(y);
  if (!(n == y && n >= 1 && n <= 8)) return std::pow(x, y);
  double r = x;
  for (int i = 1; i < n; ++i) r *= x;
  return r;
}

inline GlslFloat pow(GlslFloat x, GlslFloat y) {
  const auto f = [&](double t) { return powByConstant(t, y.value); };
  const double v = f(x.value);
  const double prop = propagateMonotone(f, x.value, x.bound, 0.0);
  const double spec = powSpecification(x.value, y.value, v, prop);
  return GlslFloat::withBound(v, prop + spec, propagateBias(f, x, 0.0) + spec);
}

// Trigonometric functions: GLSL 4.60 §4.7.1 does not bound them; pbrcheck takes the bounds the
// Vulkan specification gives for the same GLSL.std.450 instructions ("Precision and Operation of
// SPIR-V Instructions"): sin and cos 2^-11 absolute on [-pi, pi], asin, acos and atan 4096 ULP.
inline constexpr double kTrigAbsolute = 0x1p-11;
inline constexpr double kInverseTrigUlps = 4096.0;

inline GlslFloat acos(GlslFloat x) {
  const double v = std::acos(x.value);
  const double lo = std::acos(std::min(1.0, x.value + x.bound));
  const double hi = std::acos(std::max(-1.0, x.value - x.bound));
  const double prop = std::max(v - lo, hi - v);
  return GlslFloat::withBound(v, prop + ulps(kInverseTrigUlps, v + prop));  // bias: all of it
}

// atan(y, x) in (-pi, pi]; near the branch cut (x < 0, y = 0) the GPU may land on the other side,
// which callers that wrap the angle treat as the same point.
inline GlslFloat atan(GlslFloat y, GlslFloat x) {
  const double v = std::atan2(y.value, x.value);
  const double r2 = x.value * x.value + y.value * y.value;
  const double e = std::max(x.bound, y.bound);
  const double prop = r2 > 4.0 * e * e
                          ? (std::abs(x.value) * y.bound + std::abs(y.value) * x.bound) /
                                (r2 - 2.0 * e * std::sqrt(r2))
                          : INFINITY;
  return GlslFloat::withBound(v, prop + ulps(kInverseTrigUlps, std::abs(v) + prop));
}

// |sin''| <= 1: the curvature adds at most bound^2 / 2 to the carried bias.
inline GlslFloat sin(GlslFloat x) {
  return GlslFloat::withBound(std::sin(x.value), x.bound + kTrigAbsolute,
                              x.bias + x.bound * x.bound / 2.0 + kTrigAbsolute);
}
inline GlslFloat cos(GlslFloat x) {
  return GlslFloat::withBound(std::cos(x.value), x.bound + kTrigAbsolute,
                              x.bias + x.bound * x.bound / 2.0 + kTrigAbsolute);
}

inline bool isfinite(GlslFloat a) { return std::isfinite(a.value); }

}  // namespace pbrcheck::ref

// glm's vector templates accept any scalar that declares itself a floating-point type.
template <>
class std::numeric_limits<pbrcheck::ref::GlslFloat> : public std::numeric_limits<double> {};
