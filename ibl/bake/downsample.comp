#version 450 core
// Level l + 1 of a cube pyramid from level l: each texel is the solid-angle-weighted mean of its
// four children, so that the radiant power of the level is kept. Twin: reference/bake.h,
// downsampleLevel.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ibl/cubemap.glsl"

uniform CubePyramid u_pyramid;
uniform int u_level;        // the source level
uniform int u_solidAngles;  // offset of level u_level's texel solid angles (x), n * n of them

void main() {
  ivec3 id = ivec3(gl_GlobalInvocationID);
  int n = u_pyramid.size >> u_level;
  if (id.x >= n / 2 || id.y >= n / 2) return;
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      int i = 2 * id.x + dx;
      int j = 2 * id.y + dy;
      float omega = envTexel(u_solidAngles + j * n + i).x;
      sum += pyramidTexel(u_pyramid, u_level, id.z, i, j) * omega;
      weight += omega;
    }
  envTexels[pyramidIndex(u_pyramid, u_level + 1, id.z, id.x, id.y)] = vec4(sum / weight, 1.0);
}
