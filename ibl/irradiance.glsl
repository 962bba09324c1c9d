// Diffuse irradiance by cosine convolution over every texel of one source level:
//   E(n) / pi = (1 / pi) sum_t L_t max(0, n . w_t) Omega_t
// stored divided by pi (the furnace L = 1 gives 1), so that Lambert shading is diffuse_color * E/pi.
// The texel directions w_t and solid angles Omega_t come from a table computed in double (xyz, w),
// face by face and row by row. Twin of reference/irradiance.h.

#ifndef PBRCHECK_IRRADIANCE_GLSL
#define PBRCHECK_IRRADIANCE_GLSL

#include "ibl/cubemap.glsl"

vec3 irradianceOverPi(CubePyramid source, int level, vec3 N, int texels) {
  int n = source.size >> level;
  vec3 sum = vec3(0.0);
  int k = texels;
  for (int face = 0; face < 6; ++face) {
    int base = pyramidFaceBase(source, level, face) + n + 3;  // texel (0, 0)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++k) {
        vec4 w = envTexel(k);
        float c = dot(N, w.xyz);
        if (c > 0.0) sum += envTexel(base + j * (n + 2) + i).rgb * (c * w.w);
      }
  }
  return sum / PBR_PI;
}

#endif  // PBRCHECK_IRRADIANCE_GLSL
