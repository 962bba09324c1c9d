#version 450 core
// Level 0 of a cube pyramid from an equirectangular image: each texel takes the bilinear sample
// of the image in the direction of its centre. Twin: reference/bake.h, equirectToCube.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ibl/cubemap.glsl"

uniform EquirectImage u_src;
uniform CubePyramid u_dst;

void main() {
  ivec3 id = ivec3(gl_GlobalInvocationID);
  int n = u_dst.size;
  if (id.x >= n || id.y >= n) return;
  vec3 d = cubeTexelDirection(id.z, id.x, id.y, n);
  envTexels[pyramidIndex(u_dst, 0, id.z, id.x, id.y)] = vec4(equirectBilinear(u_src, d), 1.0);
}
