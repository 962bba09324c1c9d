#version 450 core
// The one-texel border of every face of one pyramid level, from the neighbouring faces (see
// ibl/cubemap.glsl). Twin: reference/cubemap.h, fillCubeBorders.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ibl/cubemap.glsl"

uniform CubePyramid u_pyramid;
uniform int u_level;

vec3 interiorTexel(ivec3 fij) { return pyramidTexel(u_pyramid, u_level, fij.x, fij.y, fij.z); }

void main() {
  ivec3 id = ivec3(gl_GlobalInvocationID);
  int n = u_pyramid.size >> u_level;
  int i = id.x - 1;
  int j = id.y - 1;
  if (id.x > n + 1 || id.y > n + 1) return;
  bool outI = i < 0 || i >= n;
  bool outJ = j < 0 || j >= n;
  if (!outI && !outJ) return;
  vec3 value;
  if (outI && outJ) {
    int ii = i < 0 ? 0 : n - 1;
    int jj = j < 0 ? 0 : n - 1;
    value = (interiorTexel(ivec3(id.z, ii, jj)) + interiorTexel(cubeBorderSource(id.z, i, jj, n)) +
             interiorTexel(cubeBorderSource(id.z, ii, j, n))) / 3.0;
  } else {
    value = interiorTexel(cubeBorderSource(id.z, i, j, n));
  }
  envTexels[pyramidIndex(u_pyramid, u_level, id.z, i, j)] = vec4(value, 1.0);
}
