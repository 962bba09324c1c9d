#version 450 core
// The irradiance cube (E / pi) by cosine convolution of one source level. Twin:
// reference/irradiance.h.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ibl/irradiance.glsl"

uniform CubePyramid u_source;
uniform int u_sourceLevel;
uniform int u_texels;
uniform CubePyramid u_dst;

void main() {
  ivec3 id = ivec3(gl_GlobalInvocationID);
  int n = u_dst.size;
  if (id.x >= n || id.y >= n) return;
  vec3 N = cubeTexelDirection(id.z, id.x, id.y, n);
  envTexels[pyramidIndex(u_dst, 0, id.z, id.x, id.y)] =
      vec4(irradianceOverPi(u_source, u_sourceLevel, N, u_texels), 1.0);
}
