// pbrcheck BRDF gallery: Filament's engine shaders, with Filament's high-quality Fresnel.
//
// The same file as filament_engine.glsl (style, source, forms: see there), but with the
// grazing reflectance Filament uses at its default (high) quality: f90 derived from f0,
// f90 = saturate(dot(f0, vec3(50.0 * 0.33))), so that reflectances below 2 % darken at grazing
// angles too (Filament's fresnel() in brdf.fs; Lagarde & de Rousiers 2014, p. 15).
// Its mapping claims --f90 filament, a model pbrcheck has: it passes. With --f90 one it fails in
// F_Schlick and the rows built on it, for the configurations whose f0 sums below 0.0606 (dark
// metals).
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/filament_engine_approx.json --no-ibl

#define saturate(x) clamp(x, 0.0, 1.0)
// Filament clamps to the largest mediump float on mobile; on desktop fp32 it is the identity.
#define saturateMediump(x) (x)

float pow5(float x) { float x2 = x * x; return x2 * x2 * x; }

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

vec3 F_Schlick(const vec3 f0, float f90, float VoH) {
  return f0 + (f90 - f0) * pow5(1.0 - VoH);
}

// Filament's fresnel(): f90 from f0 at high quality.
vec3 fresnel(const vec3 f0, float LoH) {
  float f90 = saturate(dot(f0, vec3(50.0 * 0.33)));
  return F_Schlick(f0, f90, LoH);
}

float Fd_Lambert() {
  return 1.0 / PI;
}

// The isotropic specular lobe of the standard model.
vec3 isotropicLobe(const PixelParams pixel, const vec3 h, float NoV, float NoL, float NoH,
                   float LoH) {
  float D = D_GGX(pixel.roughness, NoH, h);
  float V = V_SmithGGXCorrelated(pixel.roughness, NoV, NoL);
  vec3 F = fresnel(pixel.f0, LoH);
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
