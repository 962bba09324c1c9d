// Filtering of the environment buffer: twin of the sampling functions of ibl/cubemap.glsl, over
// the same float texels the GPU reads.
//
// For GlslFloat the bound also covers the GPU taking the other branch of a discontinuous decision
// (the floor() that picks a texel pair or a mip pair, the major axis that picks a face) where the
// reference value lies within its bound of the threshold: the filtered result is continuous
// there, so the two choices differ little, and that difference is added to the bound.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "reference/constants.h"
#include "reference/cubemap.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

using EnvTexels = std::vector<glm::vec4>;  // the GPU's environment buffer (rgb, w unused)

struct EquirectLayout {
  int64_t offset = 0;
  int width = 0, height = 0;
};

struct Table2DLayout {
  int64_t offset = 0;
  int width = 0, height = 0;
};

template <class T>
PBRCHECK_HOT Vec3<T> texel3(const EnvTexels& env, int64_t index) {
  const glm::vec4& t = env[static_cast<size_t>(index)];
  return {T(double(t.x)), T(double(t.y)), T(double(t.z))};
}

template <class T>
PBRCHECK_HOT Vec3<T> bilerp(const Vec3<T>& t00, const Vec3<T>& t10, const Vec3<T>& t01,
                            const Vec3<T>& t11, T wx, T wy) {
  return mix(mix(t00, t10, wx), mix(t01, t11, wx), wy);
}

// --- Cube pyramids --------------------------------------------------------------------------

// Bilinear over the cell whose lower corner is texel (cx, cy), with weights (wx, wy).
template <class T>
Vec3<T> pyramidBilinearCell(const EnvTexels& env, const PyramidLayout& p, int level, int face,
                            int cx, int cy, T wx, T wy) {
  const int n = p.levelSize(level);
  cx = std::clamp(cx, -1, n - 1);
  cy = std::clamp(cy, -1, n - 1);
  return bilerp(texel3<T>(env, p.index(level, face, cx, cy)),
                texel3<T>(env, p.index(level, face, cx + 1, cy)),
                texel3<T>(env, p.index(level, face, cx, cy + 1)),
                texel3<T>(env, p.index(level, face, cx + 1, cy + 1)), wx, wy);
}

template <class T>
Vec3<T> pyramidBilinearImpl(const EnvTexels& env, const PyramidLayout& p, int level, int face, T s,
                            T t) {
  const int n = p.levelSize(level);
  const T x = s * T(double(n)) - T(0.5), y = t * T(double(n)) - T(0.5);
  const double cx = std::floor(valueOf(x)), cy = std::floor(valueOf(y));
  return pyramidBilinearCell(env, p, level, face, static_cast<int>(cx), static_cast<int>(cy),
                             x - T(cx), y - T(cy));
}

template <class T>
Vec3<T> pyramidBilinear(const EnvTexels& env, const PyramidLayout& p, int level, int face, T s,
                        T t) {
  return pyramidBilinearImpl(env, p, level, face, s, t);
}
Vec3<GlslFloat> pyramidBilinear(const EnvTexels& env, const PyramidLayout& p, int level, int face,
                                GlslFloat s, GlslFloat t);

// Trilinear at a direction, lod clamped to [0, levels - 1]; the face and the level pair decided.
template <class T>
Vec3<T> pyramidTrilinearDecided(const EnvTexels& env, const PyramidLayout& p, int face, T s, T t,
                                int level, T fraction) {
  const Vec3<T> c0 = pyramidBilinear(env, p, level, face, s, t);
  if (level >= p.levels - 1) return c0;
  return mix(c0, pyramidBilinear(env, p, level + 1, face, s, t), fraction);
}

template <class T>
Vec3<T> pyramidTrilinearImpl(const EnvTexels& env, const PyramidLayout& p, const Vec3<T>& dir,
                             T lod) {
  T s, t;
  const int face = cubeFaceCoordinates(dir, s, t);
  const T l = clamp(lod, T(0.0), T(double(p.levels - 1)));
  const double l0 = std::floor(valueOf(l));
  return pyramidTrilinearDecided(env, p, face, s, t, static_cast<int>(l0), l - T(l0));
}
template <class T>
Vec3<T> pyramidTrilinear(const EnvTexels& env, const PyramidLayout& p, const Vec3<T>& dir, T lod) {
  return pyramidTrilinearImpl(env, p, dir, lod);
}
Vec3<GlslFloat> pyramidTrilinear(const EnvTexels& env, const PyramidLayout& p,
                                 const Vec3<GlslFloat>& dir, GlslFloat lod);

template <class T>
Vec3<T> pyramidSampleLevel(const EnvTexels& env, const PyramidLayout& p, const Vec3<T>& dir,
                           int level) {
  T s, t;
  const int face = cubeFaceCoordinates(dir, s, t);
  return pyramidBilinear(env, p, level, face, s, t);
}
Vec3<GlslFloat> pyramidSampleLevel(const EnvTexels& env, const PyramidLayout& p,
                                   const Vec3<GlslFloat>& dir, int level);

// --- Equirectangular images -------------------------------------------------------------------

// u = 0.5 + atan(x, -z) / (2 pi), v = acos(y) / pi (the image centre looks along -Z, row 0 is +Y).
template <class T>
void equirectCoordinates(const Vec3<T>& d, T& u, T& v) {
  u = T(0.5) + atan(d.x, -d.z) / (T(2.0) * T(kPi));
  v = acos(clamp(d.y, T(-1.0), T(1.0))) / T(kPi);
}

// The cell whose lower corner is column x0 (in [-1, width - 1]: -1 wraps) and row y0 (clamped).
template <class T>
Vec3<T> equirectBilinearCell(const EnvTexels& env, const EquirectLayout& e, int x0, int y0, T wx,
                             T wy) {
  const int xa = x0 < 0 ? x0 + e.width : std::min(x0, e.width - 1);
  const int xb = xa + 1 == e.width ? 0 : xa + 1;
  const int ya = std::clamp(y0, 0, e.height - 1), yb = std::clamp(y0 + 1, 0, e.height - 1);
  auto at = [&](int xx, int yy) { return texel3<T>(env, e.offset + int64_t{yy} * e.width + xx); };
  return bilerp(at(xa, ya), at(xb, ya), at(xa, yb), at(xb, yb), wx, wy);
}

template <class T>
Vec3<T> equirectBilinearAt(const EnvTexels& env, const EquirectLayout& e, T u, T v) {
  const T x = u * T(double(e.width)) - T(0.5), y = v * T(double(e.height)) - T(0.5);
  const double cx = std::floor(valueOf(x)), cy = std::floor(valueOf(y));
  return equirectBilinearCell(env, e, static_cast<int>(cx), static_cast<int>(cy), x - T(cx),
                              y - T(cy));
}

template <class T>
Vec3<T> equirectBilinear(const EnvTexels& env, const EquirectLayout& e, const Vec3<T>& d) {
  T u, v;
  equirectCoordinates(d, u, v);
  return equirectBilinearAt(env, e, u, v);
}
Vec3<GlslFloat> equirectBilinear(const EnvTexels& env, const EquirectLayout& e,
                                 const Vec3<GlslFloat>& d);

// --- 2D tables ----------------------------------------------------------------------------------

// The cell whose lower corner is (x0, y0), clamped to the edge texels, with weights (wx, wy).
template <class T>
glm::vec<2, T, glm::defaultp> table2DBilinearCell(const EnvTexels& env, const Table2DLayout& tl,
                                                  int ax, int ay, T wx, T wy) {
  const int x0 = std::clamp(ax, 0, tl.width - 1), x1 = std::clamp(ax + 1, 0, tl.width - 1);
  const int y0 = std::clamp(ay, 0, tl.height - 1), y1 = std::clamp(ay + 1, 0, tl.height - 1);
  auto at = [&](int xx, int yy) {
    const glm::vec4& v = env[static_cast<size_t>(tl.offset + int64_t{yy} * tl.width + xx)];
    return Vec3<T>{T(double(v.x)), T(double(v.y)), T(0.0)};
  };
  const Vec3<T> r = bilerp(at(x0, y0), at(x1, y0), at(x0, y1), at(x1, y1), wx, wy);
  return {r.x, r.y};
}

template <class T>
glm::vec<2, T, glm::defaultp> table2DBilinear(const EnvTexels& env, const Table2DLayout& tl, T cx,
                                              T cy) {
  const T x = cx * T(double(tl.width)) - T(0.5), y = cy * T(double(tl.height)) - T(0.5);
  const double fx = std::floor(valueOf(x)), fy = std::floor(valueOf(y));
  return table2DBilinearCell(env, tl, static_cast<int>(fx), static_cast<int>(fy), x - T(fx),
                             y - T(fy));
}
glm::vec<2, GlslFloat, glm::defaultp> table2DBilinear(const EnvTexels& env, const Table2DLayout& tl,
                                                      GlslFloat x, GlslFloat y);

}  // namespace pbrcheck::ref
