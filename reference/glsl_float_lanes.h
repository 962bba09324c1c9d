// GlslFloatLanes: GlslFloat (glsl_float.h) for several configurations at once, one per SIMD lane
// (xsimd batches of double). The reference templates (reference/*.h) instantiate over it as over
// GlslFloat, and each lane is, bit for bit, what GlslFloat gives for that lane's configuration:
// every operation below is glsl_float.h's, written with the same double operations in the same
// order; a branch there is a per-lane select here (both sides computed, one kept); std::min and
// std::max keep their semantics for NaN and signed zeros ((b < a) ? b : a, (a < b) ? b : a), which
// the min and max instructions do not; and the library functions that are not correctly rounded
// (pow, log2, expm1) are called lane by lane, glibc's as in the scalar code. No fma: this file is
// compiled without -mfma (check/CMakeLists), so no product and sum is contracted.
#pragma once

#include <xsimd/xsimd.hpp>

#include <cstdint>
#include <limits>

#include "reference/forms.h"
#include "reference/glsl_float.h"

namespace pbrcheck::ref {

template <class Arch>
struct GlslFloatLanes {
  using Batch = xsimd::batch<double, Arch>;
  using Mask = xsimd::batch_bool<double, Arch>;
  static constexpr size_t kLanes = Batch::size;

  Batch value, bound, bias;

  GlslFloatLanes() = default;
  GlslFloatLanes(double c) : GlslFloatLanes(GlslFloat(c)) {}  // a constant, as GlslFloat(c)
  explicit GlslFloatLanes(const GlslFloat& g) : value(g.value), bound(g.bound), bias(g.bias) {}
  PBRCHECK_HOT static GlslFloatLanes withBound(Batch v, Batch b) {
    GlslFloatLanes r;
    r.value = v;
    r.bound = b;
    r.bias = b;  // std::min(b, INFINITY)
    return r;
  }
  PBRCHECK_HOT static GlslFloatLanes withBound(Batch v, Batch b, Batch systematic) {
    GlslFloatLanes r;
    r.value = v;
    r.bound = b;
    r.bias = xsimd::select(systematic < b, systematic, b);  // std::min(b, systematic)
    return r;
  }
  // An input that is a float, lane j's at p[j]: GlslFloat(double(*p[j])) in every lane (its bias
  // is its bound).
  static GlslFloatLanes fromFloats(const float* const* p) {
    alignas(64) double v[kLanes], b[kLanes];
    for (size_t j = 0; j < kLanes; ++j) {
      const GlslFloat g(static_cast<double>(*p[j]));
      v[j] = g.value;
      b[j] = g.bound;
    }
    GlslFloatLanes r;
    r.value = Batch::load_aligned(v);
    r.bound = Batch::load_aligned(b);
    r.bias = r.bound;
    return r;
  }
  // Lane by lane, to GlslFloat.
  void toLanes(GlslFloat* g) const {
    alignas(64) double v[kLanes], b[kLanes], s[kLanes];
    value.store_aligned(v);
    bound.store_aligned(b);
    bias.store_aligned(s);
    for (size_t j = 0; j < kLanes; ++j) {
      g[j].value = v[j];
      g[j].bound = b[j];
      g[j].bias = s[j];
    }
  }
};

namespace lanes {

template <class B>
PBRCHECK_HOT B stdMax(B a, B b) {
  return xsimd::select(a < b, b, a);
}
template <class B>
PBRCHECK_HOT B stdMin(B a, B b) {
  return xsimd::select(b < a, b, a);
}
template <class B>
PBRCHECK_HOT B scaleBound(B x, B e) {
  return xsimd::select((x == B(0.0)) | (e == B(0.0)), B(0.0), x * e);
}
template <class B>
PBRCHECK_HOT auto isFinite(B x) {
  return xsimd::abs(x) < B(INFINITY);
}

// ulpOf of glsl_float.h: the exponent field of |x| less 23.
template <class Arch>
PBRCHECK_HOT xsimd::batch<double, Arch> ulpOf(xsimd::batch<double, Arch> x) {
  using B = xsimd::batch<double, Arch>;
  using U = xsimd::batch<uint64_t, Arch>;
  x = xsimd::abs(x);
  U bits = xsimd::bitwise_cast<U>(x);
  bits = (bits & U(0x7ff0000000000000ull)) - U(uint64_t{23} << 52);
  const B ulp = xsimd::bitwise_cast<B>(bits);
  return xsimd::select(!(x >= B(kFltMin)), B(0x1p-149), xsimd::select(x == B(INFINITY), x, ulp));
}
template <class B>
PBRCHECK_HOT B ulps(B n, B x) {
  return n * (ulpOf(x) + B(kFltMin));
}

// propagateMonotone and propagateBias of glsl_float.h over lanes.
template <class B, class F>
PBRCHECK_HOT B propagateMonotone(F f, B v, B b, B lo_domain) {
  const B fv = f(v);
  const B a = f(stdMax(v - b, lo_domain));
  const B c = f(v + b);
  return stdMax(xsimd::abs(a - fv), xsimd::abs(c - fv));
}
template <class Arch, class F>
PBRCHECK_HOT xsimd::batch<double, Arch> propagateBias(F f, const GlslFloatLanes<Arch>& x,
                                                      xsimd::batch<double, Arch> lo_domain) {
  using B = xsimd::batch<double, Arch>;
  const B first = propagateMonotone(f, x.value, x.bias, lo_domain);
  const B lo = stdMax(x.value - x.bound, lo_domain);
  const B curvature = xsimd::abs(f(x.value + x.bound) + f(lo) - B(2.0) * f(x.value)) / B(2.0);
  return first + curvature;
}

}  // namespace lanes

template <class A>
using Lanes = GlslFloatLanes<A>;

template <class A>
PBRCHECK_HOT Lanes<A> operator-(const Lanes<A>& a) {
  // The sign bit flipped, as -x does (xsimd's negation may be 0 - x, which makes -(+0) +0).
  using B = typename Lanes<A>::Batch;
  return Lanes<A>::withBound(a.value ^ B(-0.0), a.bound, a.bias);
}

template <class A>
PBRCHECK_HOT Lanes<A> operator+(const Lanes<A>& a, const Lanes<A>& b) {
  using B = typename Lanes<A>::Batch;
  const B v = a.value + b.value;
  const B m = xsimd::abs(a.value) + xsimd::abs(b.value);
  return Lanes<A>::withBound(v, a.bound + b.bound + B(kUnitRoundoff) * m + B(kFltMin),
                             a.bias + b.bias + B(kRoundingBias) * m + B(kFltMin));
}
template <class A>
PBRCHECK_HOT Lanes<A> operator-(const Lanes<A>& a, const Lanes<A>& b) {
  return a + (-b);
}

template <class A>
PBRCHECK_HOT Lanes<A> operator*(const Lanes<A>& a, const Lanes<A>& b) {
  using B = typename Lanes<A>::Batch;
  using lanes::scaleBound;
  const B v = a.value * b.value;
  const B abs_a = xsimd::abs(a.value), abs_b = xsimd::abs(b.value);
  B prop, bias;
  // Where every operand is finite in every lane, scaleBound(x, e) is x e but for the sign of a zero
  // product, which the sums below (each ending in + kFltMin) do not keep: the same bits. A sum that
  // is finite has finite terms (an infinite or NaN term makes it inf or NaN).
  const B operands = (abs_a + abs_b) + (a.bound + b.bound) + (a.bias + b.bias);
  if (xsimd::all(lanes::isFinite(operands))) {
    const B both = a.bound * b.bound;
    prop = abs_a * b.bound + abs_b * a.bound + both;
    bias = abs_a * b.bias + abs_b * a.bias + both;
  } else {
    const B both = scaleBound(a.bound, b.bound);
    prop = scaleBound(abs_a, b.bound) + scaleBound(abs_b, a.bound) + both;
    bias = scaleBound(abs_a, b.bias) + scaleBound(abs_b, a.bias) + both;
  }
  const B abs_v = xsimd::abs(v);
  return Lanes<A>::withBound(v, prop + B(kUnitRoundoff) * (abs_v + prop) + B(kFltMin),
                             bias + B(kRoundingBias) * abs_v + B(kFltMin));
}

template <class A>
PBRCHECK_HOT Lanes<A> operator/(const Lanes<A>& a, const Lanes<A>& b) {
  using B = typename Lanes<A>::Batch;
  using lanes::scaleBound;
  const B q = a.value / b.value;
  const B denom = xsimd::abs(b.value) - b.bound;
  const auto bounded = denom > B(0.0);  // otherwise the divisor may be zero: no bound
  const B abs_q = xsimd::abs(q);
  // q e for the divisor's errors e, plainly where every operand is finite in every lane (as in
  // the product above: the same bits once + own is added).
  B q_bound, q_bias;
  if (xsimd::all(lanes::isFinite(abs_q + b.bound + b.bias))) {
    q_bound = abs_q * b.bound;
    q_bias = abs_q * b.bias;
  } else {
    q_bound = scaleBound(abs_q, b.bound);
    q_bias = scaleBound(abs_q, b.bias);
  }
  const B prop = (a.bound + q_bound) / denom;
  const B own = lanes::ulps(B(2.5), abs_q + prop);
  const B second = (q_bound + a.bound) * b.bound / (denom * denom);
  const B bias = (a.bias + q_bias) / denom + second;
  const Lanes<A> r = Lanes<A>::withBound(q, prop + own, bias + own);
  return Lanes<A>::withBound(q, xsimd::select(bounded, r.bound, B(INFINITY)),
                             xsimd::select(bounded, r.bias, B(INFINITY)));
}

template <class A>
Lanes<A>& operator+=(Lanes<A>& a, const Lanes<A>& b) {
  return a = a + b;
}
template <class A>
Lanes<A>& operator-=(Lanes<A>& a, const Lanes<A>& b) {
  return a = a - b;
}
template <class A>
Lanes<A>& operator*=(Lanes<A>& a, const Lanes<A>& b) {
  return a = a * b;
}
template <class A>
Lanes<A>& operator/=(Lanes<A>& a, const Lanes<A>& b) {
  return a = a / b;
}

// Comparisons by the reference value, lane by lane: a mask, for select().
template <class A>
auto operator<(const Lanes<A>& a, const Lanes<A>& b) {
  return a.value < b.value;
}
template <class A>
auto operator>(const Lanes<A>& a, const Lanes<A>& b) {
  return a.value > b.value;
}
template <class A>
auto operator<=(const Lanes<A>& a, const Lanes<A>& b) {
  return a.value <= b.value;
}
template <class A>
auto operator>=(const Lanes<A>& a, const Lanes<A>& b) {
  return a.value >= b.value;
}

template <class A>
PBRCHECK_HOT Lanes<A> select(const typename Lanes<A>::Mask& m, const Lanes<A>& a,
                             const Lanes<A>& b) {
  Lanes<A> r;
  r.value = xsimd::select(m, a.value, b.value);
  r.bound = xsimd::select(m, a.bound, b.bound);
  r.bias = xsimd::select(m, a.bias, b.bias);
  return r;
}

template <class A>
PBRCHECK_HOT Lanes<A> abs(const Lanes<A>& a) {
  const auto near_kink = xsimd::abs(a.value) <= a.bound;
  return Lanes<A>::withBound(xsimd::abs(a.value), a.bound,
                             xsimd::select(near_kink, a.bound, a.bias));
}
template <class A>
PBRCHECK_HOT Lanes<A> max(const Lanes<A>& a, const Lanes<A>& b) {
  using B = typename Lanes<A>::Batch;
  using lanes::stdMax;
  const B v = stdMax(a.value, b.value);
  const B hi = stdMax(a.value + a.bound, b.value + b.bound);
  const B lo = stdMax(a.value - a.bound, b.value - b.bound);
  const B bound = stdMax(hi - v, v - lo);
  const auto near_kink = xsimd::abs(a.value - b.value) <= a.bound + b.bound;
  const B bias = xsimd::select(near_kink, bound, xsimd::select(a.value > b.value, a.bias, b.bias));
  return Lanes<A>::withBound(v, bound, bias);
}
template <class A>
PBRCHECK_HOT Lanes<A> min(const Lanes<A>& a, const Lanes<A>& b) {
  return -max(-a, -b);
}

template <class A>
PBRCHECK_HOT Lanes<A> inversesqrt(const Lanes<A>& x) {
  using B = typename Lanes<A>::Batch;
  const auto f = [](B t) { return B(1.0) / xsimd::sqrt(t); };
  const B v = f(x.value);
  const auto defined = x.value - x.bound > B(0.0);
  const B prop = xsimd::select(defined, lanes::propagateMonotone(f, x.value, x.bound, B(-INFINITY)),
                               B(INFINITY));
  const B spec = lanes::ulps(B(2.0), v + prop);
  const B bias =
      xsimd::select(lanes::isFinite(prop), lanes::propagateBias(f, x, B(-INFINITY)), prop);
  return Lanes<A>::withBound(v, prop + spec, bias + spec);
}

template <class A>
PBRCHECK_HOT Lanes<A> sqrt(const Lanes<A>& x) {
  using B = typename Lanes<A>::Batch;
  const auto f = [](B t) { return xsimd::sqrt(t); };
  const B v = f(x.value);
  const B prop = lanes::propagateMonotone(f, x.value, x.bound, B(0.0));
  const B spec = lanes::ulps(B(4.5), v + prop);
  return Lanes<A>::withBound(v, prop + spec, lanes::propagateBias(f, x, B(0.0)) + spec);
}

// powRelativeSpecification (glsl_float.h) of every lane with x > 0 (0 in the others), kept for the
// last few batches each thread asked for: the reference takes the same power of the same lanes in
// several rows and forms, as PowMemo keeps it for one configuration. A pure function: the kept
// value is the computed one, bit for bit.
template <class A>
struct PowLanesMemo {
  using B = xsimd::batch<double, A>;
  using Bits = xsimd::batch<uint64_t, A>;
  static constexpr int kEntries = 4;
  struct Entry {
    B x_bits_as_double, relative;
    double y = 0.0;
    bool valid = false;
  };
  Entry entries[kEntries];
  int next = 0;

  B relative(B x, double y) {
    const Bits bits = xsimd::bitwise_cast<Bits>(x);
    for (const Entry& e : entries)
      if (e.valid && e.y == y && xsimd::all(xsimd::bitwise_cast<Bits>(e.x_bits_as_double) == bits))
        return e.relative;
    alignas(64) double xv[B::size], rv[B::size];
    x.store_aligned(xv);
    for (size_t j = 0; j < B::size; ++j)
      rv[j] = xv[j] > 0.0 ? powRelativeSpecificationKept(xv[j], y) : 0.0;
    Entry& e = entries[next];
    next = (next + 1) % kEntries;
    e = {x, B::load_aligned(rv), y, true};
    return e.relative;
  }
};
template <class A>
inline thread_local PowLanesMemo<A> t_pow_lanes_memo;

// pow of glsl_float.h: the shaders' constant exponents (the same in every lane) by products in the
// lanes, any other lane by lane; the library part (powSpecification) lane by lane, or from the
// memo where every lane has one exponent.
template <class A>
Lanes<A> pow(const Lanes<A>& x, const Lanes<A>& y) {
  using B = typename Lanes<A>::Batch;
  alignas(64) double e[B::size];
  y.value.store_aligned(e);
  const int n = static_cast<int>(e[0]);
  const bool uniform = xsimd::all(y.value == B(e[0]));
  const bool products = uniform && n == e[0] && n >= 1 && n <= 8;
  const auto f = [&](B t) {
    if (!products) {
      alignas(64) double v[B::size];
      t.store_aligned(v);
      for (size_t j = 0; j < B::size; ++j) v[j] = powByConstant(v[j], e[j]);
      return B::load_aligned(v);
    }
    B r = t;
    for (int i = 1; i < n; ++i) r *= t;
    return r;
  };
  const B v = f(x.value);
  const B prop = lanes::propagateMonotone(f, x.value, x.bound, B(0.0));
  B spec;
  if (uniform) {
    // powSpecification: FLT_MIN, plus the relative allowance of v + prop where x > 0.
    const B relative = t_pow_lanes_memo<A>.relative(x.value, e[0]);
    spec =
        B(kFltMin) + xsimd::select(x.value > B(0.0), lanes::scaleBound(relative, v + prop), B(0.0));
  } else {
    alignas(64) double xv[B::size], vv[B::size], pv[B::size];
    x.value.store_aligned(xv);
    v.store_aligned(vv);
    prop.store_aligned(pv);
    for (size_t j = 0; j < B::size; ++j) vv[j] = powSpecification(xv[j], e[j], vv[j], pv[j]);
    spec = B::load_aligned(vv);
  }
  return Lanes<A>::withBound(v, prop + spec, lanes::propagateBias(f, x, B(0.0)) + spec);
}

// dot of glsl_math.h (Higham's gamma_3), in its order.
template <class A>
PBRCHECK_HOT Lanes<A> dot(const glm::vec<3, Lanes<A>, glm::defaultp>& a,
                          const glm::vec<3, Lanes<A>, glm::defaultp>& b) {
  using B = typename Lanes<A>::Batch;
  using lanes::scaleBound;
  B value(0.0), magnitude(0.0), propagated(0.0), bias(0.0);
  for (int i = 0; i < 3; ++i) {
    const B abs_a = xsimd::abs(a[i].value), abs_b = xsimd::abs(b[i].value);
    value += a[i].value * b[i].value;
    magnitude += xsimd::abs(a[i].value * b[i].value);
    const B both = scaleBound(a[i].bound, b[i].bound);
    propagated += scaleBound(abs_a, b[i].bound) + scaleBound(abs_b, a[i].bound) + both;
    bias += scaleBound(abs_a, b[i].bias) + scaleBound(abs_b, a[i].bias) + both;
  }
  const double gamma3 = 3.0 * kUnitRoundoff / (1.0 - 3.0 * kUnitRoundoff);
  return Lanes<A>::withBound(value,
                             propagated + B(gamma3) * (magnitude + propagated) + B(3.0 * kFltMin),
                             bias + B(3.0 * kRoundingBias) * magnitude + B(3.0 * kFltMin));
}

// normalize of glsl_math.h: both of GLSL's evaluations (reference/forms.h).
template <class A>
glm::vec<3, Lanes<A>, glm::defaultp> normalize(const glm::vec<3, Lanes<A>, glm::defaultp>& x) {
  const Lanes<A> d = dot(x, x);
  return anyForm([&] { return x * inversesqrt(d); }, [&] { return x / sqrt(d); });
}

template <class A>
PBRCHECK_HOT glm::vec<3, Lanes<A>, glm::defaultp> select(
    const typename Lanes<A>::Mask& m, const glm::vec<3, Lanes<A>, glm::defaultp>& a,
    const glm::vec<3, Lanes<A>, glm::defaultp>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// widenByForm of forms.h, lane by lane.
template <class A>
PBRCHECK_HOT void widenByForm(Lanes<A>& e, const Lanes<A>& first, const Lanes<A>& f) {
  using B = typename Lanes<A>::Batch;
  const B gap = xsimd::abs(f.value - first.value);
  const auto takes_part = (gap <= f.bound + first.bound) & lanes::isFinite(f.bound);
  const B bound = lanes::stdMax(e.bound, f.bound + gap);
  const B bias = lanes::stdMax(e.bias, lanes::stdMin(f.bias + gap, bound));
  e.bound = xsimd::select(takes_part, bound, e.bound);
  e.bias = xsimd::select(takes_part, bias, e.bias);
}
template <class A>
PBRCHECK_HOT void widenByForm(glm::vec<3, Lanes<A>, glm::defaultp>& e,
                              const glm::vec<3, Lanes<A>, glm::defaultp>& first,
                              const glm::vec<3, Lanes<A>, glm::defaultp>& f) {
  for (int i = 0; i < 3; ++i) widenByForm(e[i], first[i], f[i]);
}

template <class A>
inline constexpr bool kCarriesBound<GlslFloatLanes<A>> = true;
template <class A>
inline constexpr bool kCarriesBound<glm::vec<3, GlslFloatLanes<A>, glm::defaultp>> = true;

template <class A>
double valueOf(const Lanes<A>&) = delete;  // a lane's value: compare lane-wise instead

}  // namespace pbrcheck::ref

template <class A>
class std::numeric_limits<pbrcheck::ref::GlslFloatLanes<A>> : public std::numeric_limits<double> {};
