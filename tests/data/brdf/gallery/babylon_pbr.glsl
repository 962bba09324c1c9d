// pbrcheck BRDF gallery: Babylon.js's PBRMaterial.
//
// Style imitated: Babylon.js's PBR shader includes (pbrBRDFFunctions, pbrDirectLightingFunctions,
// pbrDirectLightingSetupFunctions, pbrDirectLightingFalloffFunctions, helperFunctions): long
// descriptive names (normalDistributionFunction_TrowbridgeReitzGGX, smithVisibility_GGXCorrelated,
// fresnelSchlickGGX), alphaG for alpha, reflectance0 / reflectance90, a preLightingInfo struct
// filled per light, square()/pow5()/maxEps() helpers with Epsilon = 1e-7, a saturate() macro,
// and the physical falloff 1 / maxEps(lightDistanceSquared).
// Learned from: BabylonJS/Babylon.js packages/dev/core/src/Shaders/ShadersInclude/
// pbrBRDFFunctions.fx and pbrDirectLightingFalloffFunctions.fx (https://github.com/BabylonJS/
// Babylon.js); written for pbrcheck in its own words, no code copied.
//
// Model claimed: --geometry smith-ggx-height-correlated --diffuse lambert --light inverse-square
//   --light-floor 1e-7 (min roughness 0.045, min NoV 1e-4).
// What differs from Babylon.js to make it exact (kept in babylon_pbr_approx.glsl):
// alphaG = roughness^2 without Babylon's MINIMUMVARIANCE (0.0005) added to it.
// Forms exercised: D = a2 / (PI d^2), d = NdotH NdotH (a2 - 1) + 1, alphaG passed in; the
//   height-correlated sqrt written NdotV (NdotV - a2 NdotV) + a2; Schlick as
//   reflectance0 + (reflectance90 - reflectance0) pow5(1 - VdotH) by products; the specular as
//   fresnel * distribution * smithVisibility; inverse square with a 1e-7 floor; a struct of
//   per-light cosines; saturate macro.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/babylon_pbr.json --no-ibl

#define PI 3.1415926535897932384626433832795
#define RECIPROCAL_PI 0.3183098861837907
#define saturate(x) clamp(x, 0.0, 1.0)

const float Epsilon = 0.0000001;

float square(float value) { return value * value; }
float pow5(float value) { float sq = value * value; return sq * sq * value; }
float maxEps(float x) { return max(x, Epsilon); }

// What the direct-lighting functions know about one light at one point.
struct preLightingInfo {
  float lightDistanceSquared;
  float NdotV;
  float NdotL;
  float NdotH;
  float VdotH;
  float roughness;
  float attenuation;
};

preLightingInfo makePreLightingInfo(float NdotV, float NdotL, float NdotH, float VdotH,
                                    float roughness) {
  preLightingInfo info;
  info.lightDistanceSquared = 0.0;
  info.NdotV = NdotV;
  info.NdotL = NdotL;
  info.NdotH = NdotH;
  info.VdotH = VdotH;
  info.roughness = roughness;
  info.attenuation = 1.0;
  return info;
}

// Metallic workflow: dielectric reflectance 0.04, metals tint it.
vec3 computeReflectance0(vec3 surfaceAlbedo, float metallic) {
  return mix(vec3(0.04), surfaceAlbedo, metallic);
}

vec3 computeDiffuseAlbedo(vec3 surfaceAlbedo, float metallic) {
  return surfaceAlbedo * (1.0 - metallic);
}

// The average slope of the microfacets: perceptual roughness squared.
float convertRoughnessToAverageSlope(float roughness) {
  return square(roughness);
}

vec3 fresnelSchlickGGX(float VdotH, vec3 reflectance0, vec3 reflectance90) {
  return reflectance0 + (reflectance90 - reflectance0) * pow5(1.0 - VdotH);
}

// Trowbridge-Reitz (GGX): generalised Trowbridge-Reitz with gamma = 2.
float normalDistributionFunction_TrowbridgeReitzGGX(float NdotH, float alphaG) {
  float a2 = square(alphaG);
  float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

// GGX masking-shadowing, height-correlated [Heitz 2014], with the Cook-Torrance denominator.
float smithVisibility_GGXCorrelated(float NdotL, float NdotV, float alphaG) {
  float a2 = alphaG * alphaG;
  float GGXV = NdotL * sqrt(NdotV * (NdotV - a2 * NdotV) + a2);
  float GGXL = NdotV * sqrt(NdotL * (NdotL - a2 * NdotL) + a2);
  return 0.5 / (GGXV + GGXL);
}

float diffuseBRDF_Lambert() {
  return RECIPROCAL_PI;
}

// The specular term of one light, before the light's colour, attenuation and NdotL.
vec3 computeSpecularTerm(preLightingInfo info, vec3 reflectance0, vec3 reflectance90) {
  float alphaG = convertRoughnessToAverageSlope(info.roughness);
  vec3 fresnel = fresnelSchlickGGX(info.VdotH, reflectance0, reflectance90);
  float distribution = normalDistributionFunction_TrowbridgeReitzGGX(info.NdotH, alphaG);
  float smithVisibility = smithVisibility_GGXCorrelated(info.NdotL, info.NdotV, alphaG);
  return fresnel * distribution * smithVisibility;
}

float computeDistanceLightFalloff_Physical(float lightDistanceSquared) {
  return 1.0 / maxEps(lightDistanceSquared);
}
