// pbrcheck BRDF gallery: Filament's engine shaders.
//
// Style imitated: Filament's standard surface model as its engine shaders write it (not the
// simplified D V F of tests/data/brdf/filament_style.glsl): roughness parameters that are
// already alpha (pixel.roughness = perceptualRoughness^2), D_GGX(roughness, NoH, h) in the
// k = alpha / (1 - NoH^2 + (NoH alpha)^2) form, V_SmithGGXCorrelated(roughness, NoV, NoL) with
// the factored (NoV - a2 NoV) NoV + a2 under the root, F_Schlick(f0, VoH) as f + f0 (1 - f),
// Fd_Lambert(), a PixelParams struct, saturate() as a macro, and the punctual light's
// squared-falloff window with the 1 cm floor max(d^2, 1e-4).
// Learned from: google/filament shaders/src/brdf.fs, shading_model_standard.fs,
// light_punctual.fs and common_math.fs (https://github.com/google/filament) and the Filament
// documentation (https://google.github.io/filament/Filament.html); written for pbrcheck in its
// own words, no code copied.
//
// Model claimed: --geometry smith-ggx-height-correlated --diffuse lambert --light windowed
//   --light-floor 1e-4 (min roughness 0.045, min NoV 1e-4).
// Forms exercised: D by Filament's k form with alpha passed in; the factored height-correlated
//   sqrt; Schlick as f + f0 (1 - f) with pow(x, 5.0); the specular as (D * V) * F; the window
//   from d^2 times falloff = 1 / range^2; functions named D_GGX and F_Schlick with Filament's
//   own signatures (the glue renames them).
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/filament_engine.json --no-ibl

#define saturate(x) clamp(x, 0.0, 1.0)
// Filament clamps to the largest mediump float on mobile; on desktop fp32 it is the identity.
#define saturateMediump(x) (x)

const float PI = 3.14159265359;
const float MIN_PERCEPTUAL_ROUGHNESS = 0.045;
const float MIN_N_DOT_V = 1e-4;

// The per-pixel state the lighting loop reads (a subset of Filament's PixelParams).
struct PixelParams {
  vec3 diffuseColor;
  float perceptualRoughness;
  float roughness;  // alpha
  vec3 f0;
};

// Material set-up: clamp the perceptual roughness, square it, split the base colour.
PixelParams getPixelParams(vec3 baseColor, float metallic, float perceptualRoughness) {
  PixelParams pixel;
  pixel.diffuseColor = baseColor * (1.0 - metallic);
  pixel.f0 = mix(vec3(0.04), baseColor, metallic);
  pixel.perceptualRoughness = clamp(perceptualRoughness, MIN_PERCEPTUAL_ROUGHNESS, 1.0);
  pixel.roughness = pixel.perceptualRoughness * pixel.perceptualRoughness;
  return pixel;
}

// Walter et al. 2007 GGX, rearranged so that 1 - NoH^2 stays a separate term (Filament computes
// it from a cross product on mobile; here it is the fp32 desktop path).
float D_GGX(float roughness, float NoH, const vec3 h) {
  float oneMinusNoHSquared = 1.0 - NoH * NoH;
  float a = NoH * roughness;
  float k = roughness / (oneMinusNoHSquared + a * a);
  float d = k * k * (1.0 / PI);
  return saturateMediump(d);
}

// Heitz 2014 height-correlated Smith, as a visibility G / (4 NoL NoV).
float V_SmithGGXCorrelated(float roughness, float NoV, float NoL) {
  float a2 = roughness * roughness;
  float lambdaV = NoL * sqrt((NoV - a2 * NoV) * NoV + a2);
  float lambdaL = NoV * sqrt((NoL - a2 * NoL) * NoL + a2);
  float v = 0.5 / (lambdaV + lambdaL);
  return saturateMediump(v);
}

// Schlick 1994 with a white grazing reflectance, written as f + f0 (1 - f).
vec3 F_Schlick(const vec3 f0, float VoH) {
  float f = pow(1.0 - VoH, 5.0);
  return f + f0 * (1.0 - f);
}

float Fd_Lambert() {
  return 1.0 / PI;
}

// The isotropic specular lobe of the standard model.
vec3 isotropicLobe(const PixelParams pixel, const vec3 h, float NoV, float NoL, float NoH,
                   float LoH) {
  float D = D_GGX(pixel.roughness, NoH, h);
  float V = V_SmithGGXCorrelated(pixel.roughness, NoV, NoL);
  vec3 F = F_Schlick(pixel.f0, LoH);
  return (D * V) * F;
}

vec3 diffuseLobe(const PixelParams pixel) {
  return pixel.diffuseColor * Fd_Lambert();
}

// The smooth window of the punctual light's influence: falloff is 1 / radius^2, so
// factor = (d / radius)^2; the division by d^2 happens in getDistanceAttenuation.
float getSquareFalloffAttenuation(float distanceSquare, float falloff) {
  float factor = distanceSquare * falloff;
  float smoothFactor = saturate(1.0 - factor * factor);
  return smoothFactor * smoothFactor;
}

// Inverse-square falloff; the light is taken to fill a 1 cm ball, so d^2 never falls below 1e-4.
float getDistanceAttenuation(const vec3 posToLight, float falloff) {
  float distanceSquare = dot(posToLight, posToLight);
  float attenuation = getSquareFalloffAttenuation(distanceSquare, falloff);
  return attenuation / max(distanceSquare, 1e-4);
}
