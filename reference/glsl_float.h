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
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace pbrcheck::ref {

inline constexpr double kUnitRoundoff = 0x1p-24;  // correctly rounded fp32 operation
inline constexpr double kUlpScale = 0x1p-23;      // one ULP of x is at most 2^-23 |x|
inline constexpr double kFltMin = 0x1p-126;       // smallest normal float (flush-to-zero loss)

// Bound for an error of `n` ULP on a result of magnitude |x|.
inline double ulps(double n, double x) { return n * (kUlpScale * std::abs(x) + kFltMin); }

struct GlslFloat {
  double value;  // uninitialised by default, like a float (glm's vector unions need that)
  double bound;

  GlslFloat() = default;
  // A constant of the shader or an input: its only error is its own rounding to float.
  GlslFloat(double c) : value(c), bound(std::abs(static_cast<double>(static_cast<float>(c)) - c)) {}
  static GlslFloat withBound(double v, double b) {
    GlslFloat r;
    r.value = v;
    r.bound = b;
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

inline GlslFloat operator-(GlslFloat a) { return GlslFloat::withBound(-a.value, a.bound); }

inline GlslFloat operator+(GlslFloat a, GlslFloat b) {
  // u(|a|+|b|) rather than u|a+b|: a sum that cancels keeps the rounding error of its terms.
  const double v = a.value + b.value;
  return GlslFloat::withBound(
      v, a.bound + b.bound + kUnitRoundoff * (std::abs(a.value) + std::abs(b.value)) + kFltMin);
}
inline GlslFloat operator-(GlslFloat a, GlslFloat b) { return a + (-b); }

// x * e where a zero times an unbounded error is 0, not NaN: an exact 0 factor (bound 0, such as
// a clamped NoL) keeps the product exactly 0 whatever the other factor's uncertainty.
inline double scaleBound(double x, double e) { return (x == 0.0 || e == 0.0) ? 0.0 : x * e; }

inline GlslFloat operator*(GlslFloat a, GlslFloat b) {
  const double v = a.value * b.value;
  const double prop = scaleBound(std::abs(a.value), b.bound) +
                      scaleBound(std::abs(b.value), a.bound) + scaleBound(a.bound, b.bound);
  return GlslFloat::withBound(v, prop + kUnitRoundoff * (std::abs(v) + prop) + kFltMin);
}

inline GlslFloat operator/(GlslFloat a, GlslFloat b) {
  const double q = a.value / b.value;
  const double denom = std::abs(b.value) - b.bound;
  if (!(denom > 0.0)) return GlslFloat::withBound(q, INFINITY);  // divisor may be zero: no bound
  const double prop = (a.bound + scaleBound(std::abs(q), b.bound)) / denom;
  return GlslFloat::withBound(q, prop + ulps(2.5, std::abs(q) + prop));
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
inline GlslFloat abs(GlslFloat a) { return GlslFloat::withBound(std::abs(a.value), a.bound); }
inline GlslFloat max(GlslFloat a, GlslFloat b) {
  const double v = std::max(a.value, b.value);
  const double hi = std::max(a.value + a.bound, b.value + b.bound);
  const double lo = std::max(a.value - a.bound, b.value - b.bound);
  return GlslFloat::withBound(v, std::max(hi - v, v - lo));
}
inline GlslFloat min(GlslFloat a, GlslFloat b) { return -max(-a, -b); }

inline GlslFloat inversesqrt(GlslFloat x) {
  const double v = 1.0 / std::sqrt(x.value);
  const double prop =
      x.value - x.bound > 0.0
          ? propagateMonotone([](double t) { return 1.0 / std::sqrt(t); }, x.value, x.bound)
          : INFINITY;
  return GlslFloat::withBound(v, prop + ulps(2.0, v + prop));
}

inline GlslFloat sqrt(GlslFloat x) {
  const double v = std::sqrt(x.value);
  const double prop =
      propagateMonotone([](double t) { return std::sqrt(t); }, x.value, x.bound, 0.0);
  return GlslFloat::withBound(v, prop + ulps(4.5, v + prop));
}

inline GlslFloat exp2(GlslFloat x) {
  const double v = std::exp2(x.value);
  const double prop = propagateMonotone([](double t) { return std::exp2(t); }, x.value, x.bound);
  const double spec = v == 0.0 ? kFltMin : ulps(3.0 + 2.0 * std::abs(x.value), v + prop);
  return GlslFloat::withBound(v, prop + spec);
}

inline GlslFloat log2(GlslFloat x) {
  const double v = std::log2(x.value);
  const double prop =
      x.value - x.bound > 0.0
          ? propagateMonotone([](double t) { return std::log2(t); }, x.value, x.bound)
          : INFINITY;
  const double spec = (x.value >= 0.5 && x.value <= 2.0) ? 0x1p-21 : ulps(3.0, std::abs(v));
  return GlslFloat::withBound(v, prop + spec);
}

// pow(x, y) for a constant exponent y > 0 and x >= 0, as GLSL defines it: exp2(y * log2(x)).
// Written out here so that x -> 0 (log2 -> -inf, result -> 0) stays finite in the bound.
inline GlslFloat pow(GlslFloat x, GlslFloat y) {
  const double v = std::pow(x.value, y.value);
  const double prop =
      propagateMonotone([&](double t) { return std::pow(t, y.value); }, x.value, x.bound, 0.0);
  double spec = kFltMin;
  if (x.value > 0.0) {
    const double l = std::log2(x.value);
    const double log_err = (x.value >= 0.5 && x.value <= 2.0) ? 0x1p-21 : ulps(3.0, std::abs(l));
    const double m = y.value * l;
    const double m_err = std::abs(y.value) * log_err + kUnitRoundoff * std::abs(m);
    // exp2 near m: relative error ln2 * m_err from its argument, plus its own 3 + 2|m| ULP.
    spec += scaleBound(std::expm1(std::log(2.0) * m_err) + ulps(3.0 + 2.0 * std::abs(m), 1.0),
                       v + prop);
  }
  return GlslFloat::withBound(v, prop + spec);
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
  return GlslFloat::withBound(v, prop + ulps(kInverseTrigUlps, v + prop));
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

inline GlslFloat sin(GlslFloat x) {
  return GlslFloat::withBound(std::sin(x.value), x.bound + kTrigAbsolute);
}
inline GlslFloat cos(GlslFloat x) {
  return GlslFloat::withBound(std::cos(x.value), x.bound + kTrigAbsolute);
}

inline bool isfinite(GlslFloat a) { return std::isfinite(a.value); }

}  // namespace pbrcheck::ref

// glm's vector templates accept any scalar that declares itself a floating-point type.
template <>
class std::numeric_limits<pbrcheck::ref::GlslFloat> : public std::numeric_limits<double> {};
