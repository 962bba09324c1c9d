#version 450 core
// Evaluates every row of the BRDF stage for one sweep configuration per invocation.
// "brdf/brdf.glsl" is the shipped shader, or whatever `pbrcheck validate --brdf FILE` (or a
// mutant) puts in its place. The values each row stores (storeTerms) are generated from the table
// of terms in check/brdf_terms.cpp, which is also what reads them back: the record is
// TERM_SLOTS vec4s per configuration, in the table's order.
layout(local_size_x = 64) in;

#include "brdf/brdf.glsl"
#include "check/kernels/sample.glsl"

layout(std430, binding = 0) readonly buffer Samples { Sample samples[]; };
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; };
uniform uint u_count;

// What the terms are evaluated from, as brdf/brdf.glsl's shadePointLight computes it.
struct TermInputs {
  Sample s;
  MatProps mat;
  SceneVectors sv;
  vec3 f0;
  PointLight light;
  float distance;
  float attenuation;
  vec3 lightIn;
};

// Generated: const uint TERM_SLOTS, and void storeTerms(uint i, TermInputs t).
#include "check/kernels/brdf_term_stores.glsl"

void main() {
  uint i = sampleIndex();
  if (i >= u_count) return;
  TermInputs t;
  t.s = samples[i];
  t.mat = sampleMaterial(t.s);
  t.sv = computeSceneVectors(t.s.N.xyz, t.s.V.xyz, t.s.L.xyz);
  t.f0 = computeF0(t.mat);
  t.light = sampleLight(t.s);
  t.distance = length(t.light.position - t.s.P.xyz);
  t.attenuation = pointLightAttenuation(t.distance, t.light.range);
  t.lightIn = t.light.color * (t.light.intensity * t.attenuation);
  storeTerms(i, t);
}
