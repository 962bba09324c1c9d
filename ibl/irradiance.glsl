// Diffuse irradiance by cosine convolution over every texel of one source level:
//   E(n) / pi = (1 / pi) sum_t L_t max(0, n . w_t) Omega_t
// stored divided by pi (the furnace L = 1 gives 1), so that Lambert shading is diffuse_color * E/pi.
// Texel solid angles Omega_t come from a table computed in double. Twin of reference/irradiance.h.

#ifndef PBRCHECK_IRRADIANCE_GLSL
#define PBRCHECK_IRRADIANCE_GLSL

#include "ibl/cubemap.glsl"

vec3 irradianceOverPi(CubePyramid source, int level, vec3 N, int solidAngles) {
  int n = source.size >> level;
  vec3 sum = vec3(0.0);
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        float c = dot(N, cubeTexelDirection(face, i, j, n));
        if (c > 0.0)
          sum += pyramidTexel(source, level, face, i, j) * (c * envTexel(solidAngles + j * n + i).x);
      }
  return sum / PBR_PI;
}

#endif  // PBRCHECK_IRRADIANCE_GLSL
