#version 450 core
// The split-sum DFG table: x = NoV = (x + 0.5) / width, y = perceptual roughness =
// (y + 0.5) / height. Twin: reference/dfg.h.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ibl/cubemap.glsl"
#include "ibl/dfg.glsl"
#include "ibl/dfg_form.glsl"

uniform Table2D u_dst;
uniform int u_count;
uniform int u_form;

void main() {
  ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  if (id.x >= u_dst.width || id.y >= u_dst.height) return;
  float NoV = (float(id.x) + 0.5) / float(u_dst.width);
  float roughness = (float(id.y) + 0.5) / float(u_dst.height);
  vec2 AB = integrateDFG(NoV, roughness, u_count);
  vec2 stored = u_form == DFG_FORM_MULTISCATTER ? vec2(AB.y, AB.x + AB.y) : AB;
  envTexels[u_dst.offset + id.y * u_dst.width + id.x] = vec4(stored, 0.0, 1.0);
}
