// pbrcheck BRDF gallery: LearnOpenGL's PBR lighting chapter.
//
// Style imitated: the Cook-Torrance shader of Joey de Vries's LearnOpenGL "PBR / Lighting"
// chapter: functions that take vectors (N, H, V, L) and form their own cosines with max(),
// perceptual roughness passed everywhere, Schlick-GGX G1 with Karis's k = (r + 1)^2 / 8 for
// direct light, the specular as numerator / denominator, the diffuse weight kD = (1 - kS) times
// (1 - metallic), and a plain 1 / (distance * distance) falloff.
// Learned from: JoeyDeVries/LearnOpenGL src/6.pbr/1.1.lighting/1.1.pbr.fs and the chapter text
// (https://learnopengl.com/PBR/Lighting); written for pbrcheck in its own words, no code copied.
//
// Model claimed: --geometry smith-schlick-direct --diffuse lambert-fresnel-weighted
//   --light inverse-square --light-floor 0 (min roughness 0.045, min NoV 1e-4).
// What differs from the tutorial to make it exact (the tutorial's own choices are kept in
// learnopengl_approx.glsl): the specular denominator is guarded with max(4 NdotV NdotL, 1e-20)
// instead of + 0.0001; NdotV is clamped below at 1e-4 (MIN_NDOTV) instead of 0; NdotH is
// clamped above at 1, since dot(N, H) can round above 1 at a mirror highlight; the Fresnel
// cosine is dot(H, L) instead of dot(H, V): the two are equal wherever H = normalize(V + L), and
// dot(H, L) is the one pbrcheck's contract defines where V + L = 0 and H falls back to N
// (viewed from below with the light overhead, which the sweep includes).
// Forms exercised: D = a2 / (PI denom^2), denom = NdotH2 (a2 - 1) + 1, from perceptual
//   roughness; G as the Schlick product ggx1 * ggx2; Schlick as F0 + (1 - F0) pow(.., 5.0);
//   the specular as (NDF G F) / max(4 NdotV NdotL, tiny); (1 - F)(1 - metallic) albedo / PI;
//   clamps with max(); entries taking vectors N, V, L, H instead of cosines.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/learnopengl.json --no-ibl

const float PI = 3.14159265359;
const float MIN_NDOTV = 1e-4;    // keeps a view on the horizon from zeroing G
const float MIN_DENOM = 1e-20;   // 0 / 0 at NdotL = 0 becomes 0

// Trowbridge-Reitz GGX normal distribution.
float DistributionGGX(vec3 N, vec3 H, float roughness) {
  float a = roughness * roughness;
  float a2 = a * a;
  float NdotH = min(max(dot(N, H), 0.0), 1.0);
  float NdotH2 = NdotH * NdotH;

  float nom = a2;
  float denom = (NdotH2 * (a2 - 1.0) + 1.0);
  denom = PI * denom * denom;

  return nom / denom;
}

// Schlick-GGX approximation of one direction's masking, k remapped for direct lighting.
float GeometrySchlickGGX(float NdotV, float roughness) {
  float r = (roughness + 1.0);
  float k = (r * r) / 8.0;

  float nom = NdotV;
  float denom = NdotV * (1.0 - k) + k;

  return nom / denom;
}

// Smith's method: masking of the view direction times shadowing of the light direction.
float GeometrySmith(vec3 N, vec3 V, vec3 L, float roughness) {
  float NdotV = max(dot(N, V), MIN_NDOTV);
  float NdotL = max(dot(N, L), 0.0);
  float ggx2 = GeometrySchlickGGX(NdotV, roughness);
  float ggx1 = GeometrySchlickGGX(NdotL, roughness);

  return ggx1 * ggx2;
}

vec3 fresnelSchlick(float cosTheta, vec3 F0) {
  return F0 + (1.0 - F0) * pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0);
}

// The metallic workflow's reflectance at normal incidence: 0.04 for dielectrics.
vec3 baseReflectivity(vec3 albedo, float metallic) {
  vec3 F0 = vec3(0.04);
  return mix(F0, albedo, metallic);
}

// Cook-Torrance specular for one light, as the tutorial's light loop computes it.
vec3 cookTorranceSpecular(vec3 N, vec3 V, vec3 L, vec3 H, vec3 F0, float roughness) {
  float NDF = DistributionGGX(N, H, roughness);
  float G = GeometrySmith(N, V, L, roughness);
  vec3 F = fresnelSchlick(clamp(dot(H, L), 0.0, 1.0), F0);

  vec3 numerator = NDF * G * F;
  float denominator = max(4.0 * max(dot(N, V), MIN_NDOTV) * max(dot(N, L), 0.0), MIN_DENOM);
  return numerator / denominator;
}

// The diffuse lobe: what Fresnel does not reflect (kD = 1 - kS), and nothing for metals.
vec3 lambertDiffuse(vec3 L, vec3 H, vec3 F0, vec3 albedo, float metallic) {
  vec3 kS = fresnelSchlick(clamp(dot(H, L), 0.0, 1.0), F0);
  vec3 kD = vec3(1.0) - kS;
  kD *= 1.0 - metallic;
  return kD * albedo / PI;
}

float inverseSquareAttenuation(float distance) {
  return 1.0 / (distance * distance);
}
