// The per-texel steps of building a cube pyramid: twin of ibl/bake/equirect_to_cube.comp and
// ibl/bake/downsample.comp.
#pragma once

#include "reference/cube_sampling.h"

namespace pbrcheck::ref {

// Texel (i, j) of `face` at level 0: the equirect image sampled through the texel's centre.
template <class T>
Vec3<T> equirectToCubeTexel(const EnvTexels& env, const EquirectLayout& e, int face, int i, int j,
                            int n) {
  const Vec3<T> d = normalize(cubeFaceDirection(face, (T(double(i)) + T(0.5)) / T(double(n)),
                                                (T(double(j)) + T(0.5)) / T(double(n))));
  return equirectBilinear(env, e, d);
}

// Texel (i, j) of `face` at level + 1: the solid-angle-weighted mean of its four children, the
// solid angles read from the buffer at `solid_angles` (x) as the GPU reads them.
template <class T>
Vec3<T> downsampleTexel(const EnvTexels& env, const PyramidLayout& p, int level, int face, int i,
                        int j, int64_t solid_angles) {
  const int n = p.levelSize(level);
  Vec3<T> sum = splat(T(0.0));
  T weight(0.0);
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const int ci = 2 * i + dx, cj = 2 * j + dy;
      const T omega(double(env[static_cast<size_t>(solid_angles + int64_t{cj} * n + ci)].x));
      sum = sum + texel3<T>(env, p.index(level, face, ci, cj)) * omega;
      weight = weight + omega;
    }
  return sum / weight;
}

}  // namespace pbrcheck::ref
