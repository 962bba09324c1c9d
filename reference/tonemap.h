// Exposure, tone mapping and the display's transfer function: twin of brdf/tonemap.glsl.
#pragma once

#include "reference/glsl_math.h"

namespace pbrcheck::ref {

enum class ToneMap { kNone = 0, kReinhard = 1, kAces = 2, kPbrNeutral = 3 };
enum class DisplayGamma { kNone = 0, kSrgb = 1, kPower22 = 2 };

template <class T>
Vec3<T> toneMapReinhard(const Vec3<T>& c) {
  return c / (splat(T(1.0)) + c);
}

// Narkowicz 2015.
template <class T>
Vec3<T> toneMapAces(const Vec3<T>& x) {
  const T a(2.51), b(0.03), c(2.43), d(0.59), e(0.14);
  Vec3<T> r;
  for (int i = 0; i < 3; ++i)
    r[i] = clamp((x[i] * (a * x[i] + b)) / (x[i] * (c * x[i] + d) + e), T(0.0), T(1.0));
  return r;
}

// Khronos PBR Neutral.
template <class T>
Vec3<T> toneMapPbrNeutral(Vec3<T> color) {
  const T start_compression = T(0.8) - T(0.04);
  const T desaturation(0.15);
  const T x = min(color.x, min(color.y, color.z));
  const T offset = valueOf(x) < 0.08 ? x - T(6.25) * x * x : T(0.04);
  color = color - splat(offset);
  const T peak = max(color.x, max(color.y, color.z));
  if (valueOf(peak) < valueOf(start_compression)) return color;
  const T d = T(1.0) - start_compression;
  const T new_peak = T(1.0) - d * d / (peak + d - start_compression);
  color = color * (new_peak / peak);
  const T g = T(1.0) - T(1.0) / (desaturation * (peak - new_peak) + T(1.0));
  return mix(color, splat(new_peak), g);
}

template <class T>
T encodeSrgb(T c) {
  c = clamp(c, T(0.0), T(1.0));
  return valueOf(c) <= 0.0031308 ? T(12.92) * c : T(1.055) * pow(c, T(1.0) / T(2.4)) - T(0.055);
}

template <class T>
Vec3<T> encodeDisplay(const Vec3<T>& c, DisplayGamma g) {
  if (g == DisplayGamma::kSrgb) return {encodeSrgb(c.x), encodeSrgb(c.y), encodeSrgb(c.z)};
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) {
    r[i] = clamp(c[i], T(0.0), T(1.0));
    if (g == DisplayGamma::kPower22) r[i] = pow(r[i], T(1.0) / T(2.2));
  }
  return r;
}

template <class T>
Vec3<T> toneMap(const Vec3<T>& c, ToneMap m) {
  if (m == ToneMap::kReinhard) return toneMapReinhard(c);
  if (m == ToneMap::kAces) return toneMapAces(c);
  if (m == ToneMap::kPbrNeutral) return toneMapPbrNeutral(c);
  return c;
}

template <class T>
Vec3<T> displayColor(const Vec3<T>& linear, T exposure, ToneMap m, DisplayGamma g) {
  const Vec3<T> c{max(linear.x, T(0.0)), max(linear.y, T(0.0)), max(linear.z, T(0.0))};
  return encodeDisplay(toneMap(c * exposure, m), g);
}

}  // namespace pbrcheck::ref
