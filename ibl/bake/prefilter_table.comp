#version 450 core
// The sample table of one prefiltered level: tangent-space L and the FIS source lod of each
// sample of the sequence, for the level's roughness. Twin: reference/prefilter.h.
layout(local_size_x = 64) in;

#include "ibl/prefilter.glsl"

uniform float u_roughness;
uniform int u_count;
uniform float u_sourceSize;
uniform float u_fisK;
uniform int u_out;  // offset in envTexels

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= u_count) return;
  envTexels[u_out + i] = prefilterSample(sequence[i], u_roughness, float(u_count), u_sourceSize, u_fisK);
}
