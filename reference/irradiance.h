// Diffuse irradiance: the cosine convolution of ibl/irradiance.glsl (its twin), and spherical
// harmonics (3 bands) of the environment in double.
#pragma once

#include <glm/vec3.hpp>

#include <array>

#include "reference/constants.h"
#include "reference/cube_sampling.h"
#include "reference/cubemap.h"

namespace pbrcheck::ref {

// E(n) / pi = (1 / pi) sum over the texels t of `level`: L_t max(0, n . w_t) Omega_t, with the
// solid angles read from the buffer at `solid_angles` (x), as the GPU reads them.
template <class T>
Vec3<T> irradianceOverPi(const EnvTexels& env, const PyramidLayout& source, int level,
                         const Vec3<T>& N, int64_t solid_angles) {
  const int n = source.levelSize(level);
  Vec3<T> sum = splat(T(0.0));
  for (int face = 0; face < kCubeFaces; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3<T> w = normalize(cubeFaceDirection(face, (T(double(i)) + T(0.5)) / T(double(n)),
                                                      (T(double(j)) + T(0.5)) / T(double(n))));
        const T c = dot(N, w);
        if (valueOf(c) > 0.0) {
          const T omega(double(env[static_cast<size_t>(solid_angles + int64_t{j} * n + i)].x));
          sum = sum + texel3<T>(env, source.index(level, face, i, j)) * (c * omega);
        }
      }
  return sum / T(kPi);
}

// Real spherical harmonics of bands 0..2 (Ramamoorthi & Hanrahan 2001, "An Efficient
// Representation for Irradiance Environment Maps", eq. 3), ordered (0,0), (1,-1), (1,0), (1,1),
// (2,-2), (2,-1), (2,0), (2,1), (2,2).
std::array<double, 9> shBasis(const glm::dvec3& d);

// L_lm = int L(w) Y_lm(w) dw over the cube texels of `level`, each texel's radiance constant over
// its exact solid angle. For the white furnace (L = 1) L_00 = 4 pi Y_00 = 2 sqrt(pi) and every
// other coefficient is 0.
std::array<glm::dvec3, 9> projectSH(const EnvTexels& env, const PyramidLayout& p, int level);

// E(n) = sum_lm A_l L_lm Y_lm(n) with A = (pi, 2 pi / 3, pi / 4) (Ramamoorthi & Hanrahan eq. 8,
// the cosine lobe's band factors): for the furnace E = pi L_00 Y_00 = pi, E / pi = 1.
glm::dvec3 shIrradiance(const std::array<glm::dvec3, 9>& L, const glm::dvec3& n);

}  // namespace pbrcheck::ref
