#version 450 core
// One level of the prefiltered radiance pyramid from the source pyramid. Twin:
// reference/prefilter.h.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ibl/prefilter.glsl"

uniform CubePyramid u_source;
uniform CubePyramid u_dst;
uniform int u_level;
uniform int u_first;  // the level's samples: texels u_first .. u_first + u_count - 1 of envTexels
uniform int u_count;

void main() {
  ivec3 id = ivec3(gl_GlobalInvocationID);
  int n = u_dst.size >> u_level;
  if (id.x >= n || id.y >= n) return;
  vec3 N = cubeTexelDirection(id.z, id.x, id.y, n);
  envTexels[pyramidIndex(u_dst, u_level, id.z, id.x, id.y)] =
      vec4(prefilterRadiance(u_source, N, u_first, u_count), 1.0);
}
