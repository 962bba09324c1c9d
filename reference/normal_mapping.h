// Normal mapping: twin of brdf/normal_mapping.glsl (conventions there).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "reference/glsl_math.h"

namespace pbrcheck::ref {

template <class T>
using Vec2 = glm::vec<2, T, glm::defaultp>;
template <class T>
struct SurfaceDerivatives {
  Vec3<T> dpdx, dpdy;
  Vec2<T> duvdx, duvdy;
};

// Columns T, B, N of a tangent frame; TBN * n = T n.x + B n.y + N n.z.
template <class T>
struct Frame {
  Vec3<T> t, b, n;
  Vec3<T> apply(const Vec3<T>& v) const { return t * v.x + b * v.y + n * v.z; }
};

// Schuler 2013's cotangent frame, B negated (v grows down the image).
template <class T>
Frame<T> cotangentFrame(const Vec3<T>& N, const SurfaceDerivatives<T>& d) {
  const Vec3<T> dp2perp = cross(d.dpdy, N);
  const Vec3<T> dp1perp = cross(N, d.dpdx);
  const Vec3<T> Tv = dp2perp * d.duvdx.x + dp1perp * d.duvdy.x;
  const Vec3<T> B = dp2perp * d.duvdx.y + dp1perp * d.duvdy.y;
  const T invmax = inversesqrt(max(max(dot(Tv, Tv), dot(B, B)), T(1e-30)));
  return {Tv * invmax, -(B * invmax), N};
}

template <class T>
Frame<T> tangentFrame(const Vec3<T>& N, const Vec4<T>& tangent) {
  const Vec3<T> t3{tangent.x, tangent.y, tangent.z};
  const Vec3<T> Tv = normalize(t3 - N * dot(N, t3));
  return {Tv, cross(N, Tv) * tangent.w, N};
}

template <class T>
Vec3<T> perturbNormal(const Vec3<T>& N, const Vec4<T>& tangent, const SurfaceDerivatives<T>& d,
                      const Vec3<T>& map_texel, T scale) {
  Vec3<T> n = map_texel * T(2.0) - splat(T(1.0));
  n.x = n.x * scale;
  n.y = n.y * scale;
  const Frame<T> tbn = valueOf(tangent.w) != 0.0 ? tangentFrame(N, tangent) : cotangentFrame(N, d);
  return normalize(tbn.apply(n));
}

}  // namespace pbrcheck::ref
