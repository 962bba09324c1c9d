// pbrcheck BRDF gallery: Frostbite, "Moving Frostbite to Physically Based Rendering".
//
// Style imitated: the listings of Lagarde & de Rousiers's SIGGRAPH 2014 course notes (v3.0):
// HLSL-flavoured names (alphaG, NdotV, LdotH, u), F_Schlick(f0, f90, u), the height-correlated
// V_SmithGGXCorrelated(NdotL, NdotV, alphaG) with the factored (-NdotV a2 + NdotV) NdotV + a2
// under the root ("NdotL *" and "NdotV *" crossed on purpose), D_GGX(NdotH, m) without the 1 / pi
// (the BSDF divides D F Vis by pi once), the lobes assembled as Fr and Fd, and the punctual
// light's smoothDistanceAtt / getDistanceAtt on the unnormalised light vector with 1 /
// max(d^2, 0.01^2) and the squared window in d^2 / r^2.
// Learned from: Lagarde & de Rousiers 2014, course_notes_moving_frostbite_to_pbr_v3 (listings 1,
// 2, 3, 8, 9; https://seblagarde.files.wordpress.com/2015/07/course_notes_moving_frostbite_to_pbr_v32.pdf),
// as ported in public code (e.g. zhangdoa/InnocenceEngine Res/Shaders/DX11/common/BRDF.hlsl);
// written for pbrcheck in its own words, no code copied.
//
// Model claimed: --geometry smith-ggx-height-correlated --diffuse lambert --light windowed
//   --light-floor 1e-4 (min roughness 0.045, min NoV 1e-4).
// What differs from the notes to make it exact (kept in frostbite_2014_approx.glsl): the
// diffuse lobe is Lambert, not the renormalised Disney diffuse Fr_DisneyDiffuse; f90 = 1 rather
// than saturate(50 dot(f0, 0.33)).
// Forms exercised: D with (NdotH m2 - NdotH) NdotH + 1 and m = alpha passed in, divided by pi
//   outside; the factored height-correlated sqrt written (-NdotV a2 + NdotV) NdotV + a2; Schlick
//   as f0 + (f90 - f0) pow(1 - u, 5); the specular as D * F * Vis / PI; the window from
//   d^2 * invSqrAttRadius; the d^2 floor as 0.01 * 0.01.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/frostbite_2014.json --no-ibl

#define saturate(x) clamp(x, 0.0, 1.0)

const float PI = 3.14159265358979;

vec3 F_Schlick(vec3 f0, float f90, float u) {
  return f0 + (f90 - f0) * pow(1.0 - u, 5.0);
}

float V_SmithGGXCorrelated(float NdotL, float NdotV, float alphaG) {
  // Original formulation of G_SmithGGX correlated, divided by 4 NdotL NdotV:
  //   lambda_v = (-1 + sqrt(alphaG2 (1 - NdotL2) / NdotL2 + 1)) * 0.5
  //   G = 1 / (1 + lambda_v + lambda_l);  V = G / (4 NdotL NdotV)
  // rearranged so that no division by NdotL or NdotV is left.
  float alphaG2 = alphaG * alphaG;
  float Lambda_GGXV = NdotL * sqrt((-NdotV * alphaG2 + NdotV) * NdotV + alphaG2);
  float Lambda_GGXL = NdotV * sqrt((-NdotL * alphaG2 + NdotL) * NdotL + alphaG2);
  return 0.5 / (Lambda_GGXV + Lambda_GGXL);
}

// GGX with m = alpha; the 1 / pi is applied by the caller.
float D_GGX(float NdotH, float m) {
  float m2 = m * m;
  float f = (NdotH * m2 - NdotH) * NdotH + 1.0;
  return m2 / (f * f);
}

// The specular and diffuse lobes of the BSDF evaluation, for one light.
vec3 FrostbiteSpecular(vec3 f0, float f90, float NdotV, float NdotL, float NdotH, float LdotH,
                       float roughness) {
  float alphaG = roughness * roughness;
  vec3 F = F_Schlick(f0, f90, LdotH);
  float Vis = V_SmithGGXCorrelated(NdotL, NdotV, alphaG);
  float D = D_GGX(NdotH, alphaG);
  return D * F * Vis / PI;
}

vec3 FrostbiteDiffuse(vec3 diffuseColor) {
  float Fd = 1.0 / PI;  // Lambert
  return diffuseColor * Fd;
}

float smoothDistanceAtt(float squaredDistance, float invSqrAttRadius) {
  float factor = squaredDistance * invSqrAttRadius;
  float smoothFactor = saturate(1.0 - factor * factor);
  return smoothFactor * smoothFactor;
}

float getDistanceAtt(vec3 unormalizedLightVector, float invSqrAttRadius) {
  float sqrDist = dot(unormalizedLightVector, unormalizedLightVector);
  float attenuation = 1.0 / max(sqrDist, 0.01 * 0.01);
  attenuation *= smoothDistanceAtt(sqrDist, invSqrAttRadius);
  return attenuation;
}
