// GLSL's built-in functions, written for any scalar T (double, or GlslFloat to carry the fp32
// error bound). Each vector built-in is composed exactly as GLSL 4.60 §8 defines it, so that its
// error bound is the one §4.7.1 says it inherits.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

#include "reference/forms.h"
#include "reference/glsl_float.h"

namespace pbrcheck::ref {

template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T>
using Vec4 = glm::vec<4, T, glm::defaultp>;

// Scalar built-ins for plain double; GlslFloat has its own (glsl_float.h).
inline double abs(double x) { return std::abs(x); }
inline double max(double a, double b) { return std::max(a, b); }
inline double min(double a, double b) { return std::min(a, b); }
inline double sqrt(double x) { return std::sqrt(x); }
inline double inversesqrt(double x) { return 1.0 / std::sqrt(x); }
// pow(x, 5) (Schlick's Fresnel, in every sample of the DFG) as products: the same value to a few
// double ULP, several times faster than std::pow.
inline double pow(double x, double y) {
  if (y == 5.0) {
    const double x2 = x * x;
    return x2 * x2 * x;
  }
  return std::pow(x, y);
}
inline double exp2(double x) { return std::exp2(x); }
inline double log2(double x) { return std::log2(x); }
inline bool isfinite(double x) { return std::isfinite(x); }
inline double acos(double x) { return std::acos(x); }
inline double atan(double y, double x) { return std::atan2(y, x); }
inline double sin(double x) { return std::sin(x); }
inline double cos(double x) { return std::cos(x); }

// And for float, so that a test can evaluate the reference in actual fp32 on the CPU.
inline float abs(float x) { return std::abs(x); }
inline float max(float a, float b) { return std::max(a, b); }
inline float min(float a, float b) { return std::min(a, b); }
inline float sqrt(float x) { return std::sqrt(x); }
inline float inversesqrt(float x) { return 1.0f / std::sqrt(x); }
inline float pow(float x, float y) { return std::pow(x, y); }
inline bool isfinite(float x) { return std::isfinite(x); }

inline double valueOf(double x) { return x; }
inline double valueOf(GlslFloat x) { return x.value; }
inline double boundOf(double) { return 0.0; }
inline double boundOf(GlslFloat x) { return x.bound; }

// `a` where `c` holds, else `b`: a branch on a comparison of values, written so that it holds lane
// by lane for GlslFloatLanes (whose comparisons give a mask and which has its own select).
template <class T>
T select(bool c, const T& a, const T& b) {
  return c ? a : b;
}

// clamp(x, lo, hi) = min(max(x, lo), hi)  (§8.3)
template <class T>
PBRCHECK_HOT T clamp(T x, T lo, T hi) {
  return min(max(x, lo), hi);
}

// mix(x, y, a) = x * (1 - a) + y * a  (§8.3)
template <class T>
PBRCHECK_HOT T mix(T x, T y, T a) {
  return x * (T(1.0) - a) + y * a;
}
template <class T>
PBRCHECK_HOT Vec3<T> mix(const Vec3<T>& x, const Vec3<T>& y, T a) {
  return {mix(x.x, y.x, a), mix(x.y, y.y, a), mix(x.z, y.z, a)};
}

// §8.5 geometric functions.
template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
// dot for GlslFloat: the GPU may sum the three products in any order, or fuse them into fmas;
// |fl(x.y) - x.y| <= gamma_3 sum |x_i y_i| covers every such evaluation (Higham 2002, eq. 3.5).
inline GlslFloat dot(const Vec3<GlslFloat>& a, const Vec3<GlslFloat>& b) {
  double value = 0.0, magnitude = 0.0, propagated = 0.0, bias = 0.0;
  for (int i = 0; i < 3; ++i) {
    value += a[i].value * b[i].value;
    magnitude += std::abs(a[i].value * b[i].value);
    propagated += scaleBound(std::abs(a[i].value), b[i].bound) +
                  scaleBound(std::abs(b[i].value), a[i].bound) + scaleBound(a[i].bound, b[i].bound);
    bias += scaleBound(std::abs(a[i].value), b[i].bias) +
            scaleBound(std::abs(b[i].value), a[i].bias) + scaleBound(a[i].bound, b[i].bound);
  }
  // Correctly rounded products and sums in any order: kRoundingBias each (glsl_float.h).
  const double gamma3 = 3.0 * kUnitRoundoff / (1.0 - 3.0 * kUnitRoundoff);
  return GlslFloat::withBound(value, propagated + gamma3 * (magnitude + propagated) + 3.0 * kFltMin,
                              bias + 3.0 * kRoundingBias * magnitude + 3.0 * kFltMin);
}

template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
}
template <class T>
T length(const Vec3<T>& x) {
  return sqrt(dot(x, x));
}
template <class T>
Vec3<T> normalize(const Vec3<T>& x) {
  return x * inversesqrt(dot(x, x));
}
// GLSL 4.60 §8.5 defines normalize(x) as x / length(x) and leaves the evaluation to the driver:
// x * inversesqrt(dot(x, x)) or x / sqrt(dot(x, x)). The bound covers both (reference/forms.h).
inline Vec3<GlslFloat> normalize(const Vec3<GlslFloat>& x) {
  const GlslFloat d = dot(x, x);
  return anyForm([&] { return x * inversesqrt(d); }, [&] { return x / sqrt(d); });
}
// reflect(I, N) = I - 2 dot(N, I) N
template <class T>
Vec3<T> reflect(const Vec3<T>& I, const Vec3<T>& N) {
  return I - N * (T(2.0) * dot(N, I));
}

template <class T>
Vec3<T> splat(T x) {
  return {x, x, x};
}

// Converts a float-valued vector (an input read from a GPU buffer) to T exactly.
template <class T>
Vec3<T> fromFloat(const glm::vec3& v) {
  return {T(double(v.x)), T(double(v.y)), T(double(v.z))};
}

}  // namespace pbrcheck::ref
