// pbrcheck BRDF gallery: Frostbite 2014, with the course notes' diffuse and grazing reflectance.
//
// The same file as frostbite_2014.glsl (style, source, forms: see there), but with the notes'
// own choices:
//   - the diffuse lobe is Fr_DisneyDiffuse (Burley 2012, renormalised: energyBias =
//     mix(0, 0.5, linearRoughness), energyFactor = mix(1, 1 / 1.51, linearRoughness),
//     fd90 = energyBias + 2 LdotH^2 linearRoughness), divided by pi (listing 1);
//   - f90 = saturate(50 dot(f0, 0.33)) for the specular Fresnel (p. 15).
// Its mapping claims --diffuse burley --f90 filament and declares the diffuse lobe (the
// renormalised Burley, up to 1.0 relative at grazing angles on smooth surfaces) an approximation
// of the model; every other row is checked exactly around it. Without --f90 filament and the
// declaration it fails in specularBRDF (dark metals) and diffuseBRDF.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/frostbite_2014_approx.json --no-ibl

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

// Burley's diffuse with Frostbite's renormalisation, so that it never reflects more than it
// receives (listing 1); linearRoughness is the perceptual roughness.
float Fr_DisneyDiffuse(float NdotV, float NdotL, float LdotH, float linearRoughness) {
  float energyBias = mix(0.0, 0.5, linearRoughness);
  float energyFactor = mix(1.0, 1.0 / 1.51, linearRoughness);
  float fd90 = energyBias + 2.0 * LdotH * LdotH * linearRoughness;
  vec3 f0 = vec3(1.0);
  float lightScatter = F_Schlick(f0, fd90, NdotL).r;
  float viewScatter = F_Schlick(f0, fd90, NdotV).r;
  return lightScatter * viewScatter * energyFactor;
}

vec3 FrostbiteDiffuse(vec3 diffuseColor, float NdotV, float NdotL, float LdotH,
                      float linearRoughness) {
  float Fd = Fr_DisneyDiffuse(NdotV, NdotL, LdotH, linearRoughness) / PI;
  return diffuseColor * Fd;
}

// The grazing reflectance of the notes: below 2 % reflectance, shadowing rather than reflection.
float FrostbiteF90(vec3 f0) {
  return saturate(50.0 * dot(f0, vec3(0.33)));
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
