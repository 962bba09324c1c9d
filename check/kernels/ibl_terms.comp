#version 450 core
// The shading-time IBL lookups of ibl/ibl.glsl for one sweep configuration per invocation, over
// a baked environment (binding 4). Layouts: check/ibl_check.h.
layout(local_size_x = 64) in;

#include "brdf/brdf.glsl"
#include "ibl/ibl.glsl"
#include "check/kernels/sample.glsl"

struct Result {
  vec4 R_NoV;        // the scene vectors the lookups use: R (xyz), NoV
  vec4 dfg;          // A, B (as sampleDFG returns them), lod
  vec4 specular;     // iblSpecularColor
  vec4 prefiltered;  // samplePrefiltered(R, roughness)
  vec4 irradiance;   // sampleIrradiance(N)
  vec4 ibl;          // computeIBL
};

layout(std430, binding = 0) readonly buffer Samples { Sample samples[]; };
layout(std430, binding = 1) writeonly buffer Results { Result results[]; };
uniform uint u_count;
uniform IblEnvironment u_ibl;

void main() {
  uint i = sampleIndex();
  if (i >= u_count) return;
  Sample s = samples[i];
  MatProps mat = sampleMaterial(s);
  SceneVectors sv = computeSceneVectors(s.N.xyz, s.V.xyz, s.L.xyz);
  Result r;
  r.R_NoV = vec4(sv.R, sv.NoV);
  vec2 AB = sampleDFG(u_ibl, sv.NoV, mat.roughness);
  r.dfg = vec4(AB, roughnessToLod(mat.roughness, u_ibl.prefiltered.levels, u_ibl.lodMapping), 0.0);
  r.specular = vec4(iblSpecularColor(u_ibl, computeF0(mat), AB), 0.0);
  r.prefiltered = vec4(samplePrefiltered(u_ibl, sv.R, mat.roughness), 0.0);
  r.irradiance = vec4(sampleIrradiance(u_ibl, sv.N), 0.0);
  r.ibl = vec4(computeIBL(sv, mat, u_ibl), 0.0);
  results[i] = r;
}
