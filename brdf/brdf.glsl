// pbrcheck production BRDF: Cook-Torrance (GGX D, Smith-Schlick G, Schlick F) with a Lambert
// diffuse lobe in the metalness workflow, lit by a point light.
//
// This file is included, unchanged, by the validation kernels (check/kernels/) and by the frame
// renderer. Its double-precision twin is reference/ (same names: D_GGX, G_Smith, F_Schlick, ...).
// A shader of your own validated with `pbrcheck validate --brdf FILE` provides the same entry
// points (see docs/BRING_YOUR_OWN_SHADER.md).
//
// Guards (BrdfModel in reference/brdf_model.h holds the same numbers):
//   D_GGX and G_Smith clamp perceptual roughness to MIN_ROUGHNESS; NoV is clamped to [MIN_NOV, 1];
//   NoL, NoH, LoH to [0, 1]; denominators that vanish with their numerators to MIN_DENOMINATOR.

#ifndef PBRCHECK_BRDF_GLSL
#define PBRCHECK_BRDF_GLSL

const float PI = 3.14159265358979;
const float MIN_ROUGHNESS = 0.045;  // Filament's MIN_PERCEPTUAL_ROUGHNESS for fp32
const float MIN_NOV = 1e-4;         // Filament's MIN_N_DOT_V
const float MIN_DENOMINATOR = 1e-20;  // turns 0/0 into 0 where a numerator vanishes too
const float DIELECTRIC_F0 = 0.04;

struct SceneVectors {
  vec3 V;  // towards the viewer
  vec3 L;  // towards the light
  vec3 N;  // shading normal
  vec3 H;  // half vector
  vec3 R;  // mirror direction of V
  float NoL;
  float NoV;
  float NoH;
  float LoH;
};

struct MatProps {
  float ambient_occlusion;
  float opacity;
  float metalness;
  float roughness;  // perceptual; alpha = roughness^2
  vec3 emissive;
  vec3 color;       // base colour, linear
};

struct PointLight {
  vec3 position;
  vec3 color;
  float intensity;  // radiant intensity
  float range;      // attenuation reaches 0 at this distance
};

// N, V, L unit vectors. H falls back to N where V + L vanishes (L = -V; NoL is 0 there).
SceneVectors computeSceneVectors(vec3 N, vec3 V, vec3 L) {
  SceneVectors sv;
  sv.N = N;
  sv.V = V;
  sv.L = L;
  vec3 h = V + L;
  sv.H = dot(h, h) > 1e-12 ? normalize(h) : N;
  sv.R = reflect(-V, N);
  sv.NoL = clamp(dot(N, L), 0.0, 1.0);
  sv.NoV = clamp(dot(N, V), MIN_NOV, 1.0);
  sv.NoH = clamp(dot(N, sv.H), 0.0, 1.0);
  sv.LoH = clamp(dot(L, sv.H), 0.0, 1.0);
  return sv;
}

// Metalness workflow: f0 = mix(0.04, color, metalness) (Karis 2013).
vec3 computeF0(MatProps mat) {
  return mix(vec3(DIELECTRIC_F0), mat.color, mat.metalness);
}

// Metals have no diffuse lobe.
vec3 computeDiffuseColor(MatProps mat) {
  return mat.color * (1.0 - mat.metalness);
}

// GGX / Trowbridge-Reitz NDF, Walter et al. 2007 eq. 33, alpha = roughness^2 (Burley 2012).
float D_GGX(float NoH, float roughness) {
  float r = max(roughness, MIN_ROUGHNESS);
  float alpha = r * r;
  float a2 = alpha * alpha;
  float d = NoH * NoH * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

// Schlick's G1 fitted to GGX (Karis 2013 eq. 4); 0/0 (NoX = k = 0) is 0.
float G_SchlickGGX(float NoX, float k) {
  return NoX / max(NoX * (1.0 - k) + k, MIN_DENOMINATOR);
}

// Karis's k = (r + 1)^2 / 8 for analytic lights (Karis 2013 eq. 4), roughness clamped as in
// D_GGX: a lobe whose D is 0.045-rough must be masked as one.
float schlickK(float roughness) {
  float r = max(roughness, MIN_ROUGHNESS);
  float k = (r + 1.0) * (r + 1.0) / 8.0;
  return k;
}

// Smith G with the Schlick-GGX G1.
float G_Smith(float NoV, float NoL, float roughness) {
  float k = schlickK(roughness);
  return G_SchlickGGX(NoV, k) * G_SchlickGGX(NoL, k);
}

// The same model as a visibility, V = G / (4 NoL NoV) with the denominator cancelled:
// 1 / (4 (NoV (1 - k) + k) (NoL (1 - k) + k)), finite at NoV = 0 and NoL = 0.
float V_Smith(float NoV, float NoL, float roughness) {
  float k = schlickK(roughness);
  return 0.25 / ((NoV * (1.0 - k) + k) * (NoL * (1.0 - k) + k));
}

// Schlick 1994 eq. 15.
vec3 F_Schlick(float LoH, vec3 f0) {
  float p = pow(1.0 - LoH, 5.0);
  return f0 + (vec3(1.0) - f0) * p;
}

// Schlick with a reflectance f90 at grazing angles (Filament's F_Schlick(f0, f90, VoH)):
// f0 + (f90 - f0) (1 - LoH)^5, the fifth power by products.
vec3 F_Schlick(float LoH, vec3 f0, float f90) {
  float x = 1.0 - LoH;
  float x2 = x * x;
  float p5 = x2 * x2 * x;
  return f0 + (vec3(f90) - f0) * p5;
}

// Cook-Torrance specular F G D / (4 NoL NoV) (Walter et al. 2007 eq. 20).
vec3 specularBRDF(SceneVectors sv, MatProps mat) {
  vec3 f0 = computeF0(mat);
  float D = D_GGX(sv.NoH, mat.roughness);
  float G = G_Smith(sv.NoV, sv.NoL, mat.roughness);
  vec3 F = F_Schlick(sv.LoH, f0);
  vec3 numerator = F * (D * G);
  return numerator / max(4.0 * sv.NoL * sv.NoV, MIN_DENOMINATOR);
}

// Lambert.
vec3 diffuseBRDF(SceneVectors sv, MatProps mat) {
  return computeDiffuseColor(mat) / PI;
}

// Reflected radiance for incident light lightIn (colour x intensity x attenuation).
vec3 computeDirect(SceneVectors sv, MatProps mat, vec3 lightIn) {
  vec3 f = diffuseBRDF(sv, mat) + specularBRDF(sv, mat);
  return f * lightIn * sv.NoL;
}

// Inverse-square falloff with a window reaching 0 at range (Karis 2013 eq. 9):
//   A(d) = saturate(1 - (d / range)^4)^2 / max(d^2, 1e-4)
float pointLightAttenuation(float distance, float range) {
  float x = distance / range;
  float x2 = x * x;
  float window = clamp(1.0 - x2 * x2, 0.0, 1.0);
  return window * window / max(distance * distance, 1e-4);
}

vec3 shadePointLight(vec3 P, vec3 N, vec3 V, MatProps mat, PointLight light) {
  vec3 toLight = light.position - P;
  float distance = length(toLight);
  vec3 L = toLight / distance;
  SceneVectors sv = computeSceneVectors(N, V, L);
  vec3 lightIn = light.color * (light.intensity * pointLightAttenuation(distance, light.range));
  return computeDirect(sv, mat, lightIn);
}

#endif  // PBRCHECK_BRDF_GLSL
