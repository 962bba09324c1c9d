// A BRDF written the way Filament writes it (shaders/src/brdf.fs): the specular lobe as D V F
// with the height-correlated Smith visibility V = G / (4 NoL NoV), evaluated without dividing by
// NoL NoV. Validate it against the model it claims:
//   pbrcheck validate --brdf tests/data/brdf/filament_style.glsl \
//                     --geometry smith-ggx-height-correlated
// Against the default reference (Smith-Schlick with k = (r + 1)^2 / 8) it fails, as it should.

const float PI = 3.14159265358979;
const float MIN_PERCEPTUAL_ROUGHNESS = 0.045;
const float MIN_N_DOT_V = 1e-4;

struct SceneVectors { vec3 V; vec3 L; vec3 N; vec3 H; vec3 R; float NoL; float NoV; float NoH; float LoH; };
struct MatProps { float ambient_occlusion; float opacity; float metalness; float roughness; vec3 emissive; vec3 color; };
struct PointLight { vec3 position; vec3 color; float intensity; float range; };

SceneVectors computeSceneVectors(vec3 N, vec3 V, vec3 L) {
  SceneVectors s;
  s.N = N; s.V = V; s.L = L;
  vec3 h = V + L;
  s.H = dot(h, h) > 1e-12 ? normalize(h) : N;
  s.R = reflect(-V, N);
  s.NoL = clamp(dot(N, L), 0.0, 1.0);
  s.NoV = clamp(dot(N, V), MIN_N_DOT_V, 1.0);
  s.NoH = clamp(dot(N, s.H), 0.0, 1.0);
  s.LoH = clamp(dot(L, s.H), 0.0, 1.0);
  return s;
}

vec3 computeF0(MatProps m) { return mix(vec3(0.04), m.color, m.metalness); }
vec3 computeDiffuseColor(MatProps m) { return m.color * (1.0 - m.metalness); }

float D_GGX(float NoH, float roughness) {
  float a = max(roughness, MIN_PERCEPTUAL_ROUGHNESS);
  a *= a;
  float a2 = a * a;
  float f = NoH * NoH * (a2 - 1.0) + 1.0;
  return a2 / (PI * f * f);
}

float V_SmithGGXCorrelated(float NoV, float NoL, float roughness) {
  float a = max(roughness, MIN_PERCEPTUAL_ROUGHNESS);
  float a2 = a * a * a * a;
  float GGXV = NoL * sqrt(NoV * NoV * (1.0 - a2) + a2);
  float GGXL = NoV * sqrt(NoL * NoL * (1.0 - a2) + a2);
  return 0.5 / (GGXV + GGXL);
}

// The optional entry point V_Smith is the visibility itself (the row V_Smith); G_Smith is G = 4 NoL NoV V.
float V_Smith(float NoV, float NoL, float roughness) { return V_SmithGGXCorrelated(NoV, NoL, roughness); }

float G_Smith(float NoV, float NoL, float roughness) {
  return 4.0 * NoL * NoV * V_SmithGGXCorrelated(NoV, NoL, roughness);
}

vec3 F_Schlick(float LoH, vec3 f0) {
  float f = pow(1.0 - LoH, 5.0);
  return f0 + (vec3(1.0) - f0) * f;
}

vec3 specularBRDF(SceneVectors s, MatProps m) {
  float D = D_GGX(s.NoH, m.roughness);
  float V = V_SmithGGXCorrelated(s.NoV, s.NoL, m.roughness);
  return (D * V) * F_Schlick(s.LoH, computeF0(m));
}

vec3 diffuseBRDF(SceneVectors s, MatProps m) { return computeDiffuseColor(m) * (1.0 / PI); }

vec3 computeDirect(SceneVectors s, MatProps m, vec3 lightIn) {
  return (diffuseBRDF(s, m) + specularBRDF(s, m)) * lightIn * s.NoL;
}

float pointLightAttenuation(float distance, float range) {
  float x = distance / range;
  float smoothFactor = clamp(1.0 - x * x * x * x, 0.0, 1.0);
  return smoothFactor * smoothFactor / max(distance * distance, 1e-4);
}

vec3 shadePointLight(vec3 P, vec3 N, vec3 V, MatProps m, PointLight light) {
  vec3 toLight = light.position - P;
  float distance = length(toLight);
  SceneVectors s = computeSceneVectors(N, V, toLight / distance);
  return computeDirect(s, m, light.color * (light.intensity * pointLightAttenuation(distance, light.range)));
}
