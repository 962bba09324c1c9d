#version 450 core
// Maps uniform samples (u, cos phi, sin phi) through ibl/sampling.glsl's importanceSampleGGX, for
// the chi-square test of the GLSL sampler (tests/ggx_sampling_test.cpp).
layout(local_size_x = 64) in;

#include "ibl/sampling.glsl"

layout(std430, binding = 1) writeonly buffer Directions { vec4 directions[]; };
uniform float u_roughness;
uniform int u_count;

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= u_count) return;
  directions[i] = vec4(importanceSampleGGX(sequence[i], u_roughness), 0.0);
}
