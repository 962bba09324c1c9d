// pbrcheck BRDF gallery: Babylon.js's PBRMaterial, with Babylon's minimum variance.
//
// The same file as babylon_pbr.glsl (style, source, forms: see there), but with the slope
// Babylon.js actually uses: alphaG = roughness^2 + MINIMUMVARIANCE (0.0005), which keeps a
// perfectly smooth surface's highlight finite (pbrHelperFunctions convertRoughnessToAverageSlope).
// The mapping feeds D and V through convertRoughnessToAverageSlope(roughness).
// Its mapping declares D and V approximations of the model (alpha = roughness^2 exactly): they
// are measured against it (up to 0.55 relative in D, 0.20 in V, for the smoothest surfaces, where
// alpha 0.002 at the 0.045 floor becomes 0.0025), and every other row is checked exactly around
// the shader's own D and V. Without the declaration it fails in D_GGX, G_Smith and every composed
// row.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/babylon_pbr_approx.json --no-ibl

#define PI 3.1415926535897932384626433832795
#define RECIPROCAL_PI 0.3183098861837907
#define saturate(x) clamp(x, 0.0, 1.0)

const float Epsilon = 0.0000001;
const float MINIMUMVARIANCE = 0.0005;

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

// The average slope of the microfacets: perceptual roughness squared, plus a minimum variance.
float convertRoughnessToAverageSlope(float roughness) {
  return square(roughness) + MINIMUMVARIANCE;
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
