#version 450 core
// Evaluates every term of the BRDF under test for one sweep configuration per invocation.
// "brdf/brdf.glsl" is the shipped shader, or whatever `pbrcheck validate --brdf FILE` (or a
// mutant) puts in its place. Layouts: check/brdf_sample.h.
layout(local_size_x = 64) in;

#include "brdf/brdf.glsl"

struct Sample {
  vec4 N;
  vec4 V;
  vec4 L;
  vec4 color_roughness;
  vec4 material;  // metalness, ambient occlusion, opacity
  vec4 P;
  vec4 light_position_range;
  vec4 light_color_intensity;
};

struct Result {
  vec4 dots;  // NoL, NoV, NoH, LoH
  vec4 H;
  vec4 R;
  vec4 f0;
  vec4 diffuse_color;
  vec4 D_G;
  vec4 F;
  vec4 specular;
  vec4 diffuse;
  vec4 light;  // distance, attenuation
  vec4 light_in;
  vec4 direct;
  vec4 radiance;
};

layout(std430, binding = 0) readonly buffer Samples { Sample samples[]; };
layout(std430, binding = 1) writeonly buffer Results { Result results[]; };
uniform uint u_count;

MatProps materialOf(Sample s) {
  MatProps m;
  m.ambient_occlusion = s.material.y;
  m.opacity = s.material.z;
  m.metalness = s.material.x;
  m.roughness = s.color_roughness.w;
  m.emissive = vec3(0.0);
  m.color = s.color_roughness.rgb;
  return m;
}

void main() {
  uint i = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x +
           gl_GlobalInvocationID.x;
  if (i >= u_count) return;
  Sample s = samples[i];
  MatProps mat = materialOf(s);
  SceneVectors sv = computeSceneVectors(s.N.xyz, s.V.xyz, s.L.xyz);

  Result r;
  r.dots = vec4(sv.NoL, sv.NoV, sv.NoH, sv.LoH);
  r.H = vec4(sv.H, 0.0);
  r.R = vec4(sv.R, 0.0);
  vec3 f0 = computeF0(mat);
  r.f0 = vec4(f0, 0.0);
  r.diffuse_color = vec4(computeDiffuseColor(mat), 0.0);
  r.D_G = vec4(D_GGX(sv.NoH, mat.roughness), G_Smith(sv.NoV, sv.NoL, mat.roughness), 0.0, 0.0);
  r.F = vec4(F_Schlick(sv.LoH, f0), 0.0);
  r.specular = vec4(specularBRDF(sv, mat), 0.0);
  r.diffuse = vec4(diffuseBRDF(sv, mat), 0.0);

  PointLight light;
  light.position = s.light_position_range.xyz;
  light.range = s.light_position_range.w;
  light.color = s.light_color_intensity.rgb;
  light.intensity = s.light_color_intensity.w;
  float distance = length(light.position - s.P.xyz);
  float attenuation = pointLightAttenuation(distance, light.range);
  r.light = vec4(distance, attenuation, 0.0, 0.0);
  vec3 lightIn = light.color * (light.intensity * attenuation);
  r.light_in = vec4(lightIn, 0.0);
  r.direct = vec4(computeDirect(sv, mat, lightIn), 0.0);
  r.radiance = vec4(shadePointLight(s.P.xyz, s.N.xyz, s.V.xyz, mat, light), 0.0);
  results[i] = r;
}
