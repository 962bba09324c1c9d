// pbrcheck BRDF gallery: LearnOpenGL's PBR lighting chapter, with the tutorial's own guards.
//
// The same file as learnopengl.glsl (style, source, forms: see there), but keeping four
// choices of the tutorial that pbrcheck's model does not describe:
//   - the specular denominator 4 NdotV NdotL + 0.0001 (an added epsilon, not a max() guard);
//   - NdotV = max(dot(N, V), 0.0): no 1e-4 floor, so G vanishes for a view on the horizon;
//   - NdotH = max(dot(N, H), 0.0): no upper clamp at 1;
//   - the Fresnel cosine dot(H, V), which differs from the contract's LoH where V + L = 0.
// Expected today: FAIL against the model learnopengl.glsl claims (smith-schlick-direct,
// lambert-fresnel-weighted, inverse-square with floor 0) in specularBRDF / computeDirect /
// shadePointLight (the + 0.0001, which is brdf/mutants.json's "4 NoL NoV + 0.0001"), in
// G_Smith where NoV < 1e-4, and in diffuseBRDF / specularBRDF at V + L = 0 (dot(H, V)).
// Validate (exit 1 expected):
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/learnopengl_approx.json --no-ibl

const float PI = 3.14159265359;

// Trowbridge-Reitz GGX normal distribution.
float DistributionGGX(vec3 N, vec3 H, float roughness) {
  float a = roughness * roughness;
  float a2 = a * a;
  float NdotH = max(dot(N, H), 0.0);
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
  float NdotV = max(dot(N, V), 0.0);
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
  vec3 F = fresnelSchlick(clamp(dot(H, V), 0.0, 1.0), F0);

  vec3 numerator = NDF * G * F;
  float denominator = 4.0 * max(dot(N, V), 0.0) * max(dot(N, L), 0.0) + 0.0001;  // + 0.0001 to prevent divide by zero
  return numerator / denominator;
}

// The diffuse lobe: what Fresnel does not reflect (kD = 1 - kS), and nothing for metals.
vec3 lambertDiffuse(vec3 V, vec3 H, vec3 F0, vec3 albedo, float metallic) {
  vec3 kS = fresnelSchlick(clamp(dot(H, V), 0.0, 1.0), F0);
  vec3 kD = vec3(1.0) - kS;
  kD *= 1.0 - metallic;
  return kD * albedo / PI;
}

float inverseSquareAttenuation(float distance) {
  return 1.0 / (distance * distance);
}
