// Cube maps: the OpenGL face convention, texel solid angles, and the padded pyramid layout in
// which pbrcheck stores every environment. Twin of ibl/cubemap.glsl.
//
// Faces follow OpenGL (GL 4.6 §8.13, Table 8.19): 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z. A direction
// r selects the face of its major axis (ties: x before y before z) and
//   s = (sc / |ma| + 1) / 2,  t = (tc / |ma| + 1) / 2
// with (sc, tc) = (-rz, -ry) on +X, (rz, -ry) on -X, (rx, rz) on +Y, (rx, -rz) on -Y,
// (rx, -ry) on +Z, (-rx, -ry) on -Z. Texel (i, j) of a face of size S has its centre at
// s = (i + 0.5) / S, t = (j + 0.5) / S; j = 0 is the first row (the top of the face as an image).
//
// A pyramid holds levels of size S >> l. Each face of each level is stored with a border of one
// texel on every side, copied from the neighbouring face (corners: the mean of the three texels
// that meet there), so that bilinear filtering never leaves a face: seamless by construction.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "reference/glsl_math.h"

namespace pbrcheck::ref {

inline constexpr int kCubeFaces = 6;

// The direction through (s, t) in [0, 1]^2 of `face` (not normalised: a point of the unit cube).
template <class T>
Vec3<T> cubeFaceDirection(int face, T s, T t) {
  const T sc = s * T(2.0) - T(1.0), tc = t * T(2.0) - T(1.0);
  switch (face) {
    case 0:
      return {T(1.0), -tc, -sc};
    case 1:
      return {T(-1.0), -tc, sc};
    case 2:
      return {sc, T(1.0), tc};
    case 3:
      return {sc, T(-1.0), -tc};
    case 4:
      return {sc, -tc, T(1.0)};
    default:
      return {-sc, -tc, T(-1.0)};
  }
}

// The face a direction selects (by the reference value of T) and its (s, t).
template <class T>
int cubeFaceCoordinates(const Vec3<T>& r, T& s, T& t) {
  const double ax = std::abs(valueOf(r.x)), ay = std::abs(valueOf(r.y)),
               az = std::abs(valueOf(r.z));
  int face;
  T sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = valueOf(r.x) >= 0.0 ? 0 : 1;
    ma = abs(r.x);
    sc = face == 0 ? -r.z : r.z;
    tc = -r.y;
  } else if (ay >= az) {
    face = valueOf(r.y) >= 0.0 ? 2 : 3;
    ma = abs(r.y);
    sc = r.x;
    tc = face == 2 ? r.z : -r.z;
  } else {
    face = valueOf(r.z) >= 0.0 ? 4 : 5;
    ma = abs(r.z);
    sc = face == 4 ? r.x : -r.x;
    tc = -r.y;
  }
  s = (sc / ma + T(1.0)) * T(0.5);
  t = (tc / ma + T(1.0)) * T(0.5);
  return face;
}

// Solid angle of the cube-face region [0, u] x [0, v] seen from the centre, in face-plane
// coordinates u, v in [-1, 1]: atan(u v / sqrt(u^2 + v^2 + 1)) (the integral of
// (1 + u^2 + v^2)^(-3/2); e.g. Driscoll 2012, "Cubemap Texel Solid Angle").
inline double cubeAreaElement(double u, double v) {
  return std::atan2(u * v, std::sqrt(u * u + v * v + 1.0));
}

// Solid angle of texel (i, j) of a face of size n; the 6 n^2 texels sum to 4 pi.
inline double cubeTexelSolidAngle(int i, int j, int n) {
  const double u0 = 2.0 * i / n - 1.0, u1 = 2.0 * (i + 1) / n - 1.0;
  const double v0 = 2.0 * j / n - 1.0, v1 = 2.0 * (j + 1) / n - 1.0;
  return cubeAreaElement(u0, v0) - cubeAreaElement(u0, v1) - cubeAreaElement(u1, v0) +
         cubeAreaElement(u1, v1);
}

// Where each texel of each level of a padded pyramid sits in a flat array of vec4 (rgb, unused).
struct PyramidLayout {
  int size = 0;        // face size of level 0
  int levels = 0;      // level l has faces of size >> l
  int64_t offset = 0;  // first texel of level 0 in the containing buffer

  int levelSize(int level) const { return size >> level; }
  int64_t levelOffset(int level) const {
    int64_t o = offset;
    for (int l = 0; l < level; ++l) {
      const int64_t p = levelSize(l) + 2;
      o += kCubeFaces * p * p;
    }
    return o;
  }
  int64_t texelCount() const { return levelOffset(levels) - offset; }
  // i, j in [-1, levelSize]: -1 and levelSize are the border.
  int64_t index(int level, int face, int i, int j) const {
    const int64_t p = levelSize(level) + 2;
    return levelOffset(level) + (face * p + (j + 1)) * p + (i + 1);
  }
};

// The unit direction through the centre of texel (i, j) of a face of size n, in double.
inline glm::dvec3 cubeTexelDirection(int face, int i, int j, int n) {
  const auto d = cubeFaceDirection(face, (i + 0.5) / n, (j + 0.5) / n);
  return glm::dvec3(d.x, d.y, d.z) / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

struct FaceTexel {
  int face, i, j;
};

// The texel that border texel (i, j) of `face` copies, for i or j outside [0, n-1] but not both:
// the texel nearest to the direction of the border texel's own centre, which lies half a texel
// beyond the edge and so on the neighbouring face. Twin of `cubeBorderSource` in
// ibl/cubemap.glsl.
FaceTexel cubeBorderSource(int face, int i, int j, int n);

// A corner of the border (i, j both outside) is the mean of the three texels that meet at the
// cube's corner: the face's own corner texel and the two edge neighbours' sources.
inline void cubeCornerSources(int face, int i, int j, int n, FaceTexel out[3]) {
  const int ii = i < 0 ? 0 : n - 1, jj = j < 0 ? 0 : n - 1;
  out[0] = {face, ii, jj};
  out[1] = cubeBorderSource(face, i, jj, n);
  out[2] = cubeBorderSource(face, ii, j, n);
}

// Fills the border of every face of `level` from its neighbours, in place, for texels of any
// type with + and / by a scalar. Twin of ibl/bake/cube_borders.comp.
template <class Texel>
void fillCubeBorders(std::vector<Texel>& texels, const PyramidLayout& layout, int level) {
  const int n = layout.levelSize(level);
  auto at = [&](const FaceTexel& f) -> Texel& {
    return texels[layout.index(level, f.face, f.i, f.j)];
  };
  for (int face = 0; face < kCubeFaces; ++face)
    for (int j = -1; j <= n; ++j)
      for (int i = -1; i <= n; ++i) {
        const bool out_i = i < 0 || i >= n, out_j = j < 0 || j >= n;
        if (!out_i && !out_j) continue;
        Texel& dst = texels[layout.index(level, face, i, j)];
        if (out_i && out_j) {
          FaceTexel src[3];
          cubeCornerSources(face, i, j, n, src);
          dst = (at(src[0]) + at(src[1]) + at(src[2])) / 3.0f;
        } else {
          dst = at(cubeBorderSource(face, i, j, n));
        }
      }
}

}  // namespace pbrcheck::ref
