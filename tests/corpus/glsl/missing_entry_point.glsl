// valid_brdf.glsl without shadePointLight: one entry point missing.
#ifndef CORPUS_MISSING_ENTRY_POINT
#define CORPUS_MISSING_ENTRY_POINT

const float PI = 3.14159265358979;

struct SceneVectors { vec3 V; vec3 L; vec3 N; vec3 H; vec3 R; float NoL; float NoV; float NoH; float LoH; };
struct MatProps { float ambient_occlusion; float opacity; float metalness; float roughness; vec3 emissive; vec3 color; };
struct PointLight { vec3 position; vec3 color; float intensity; float range; };

SceneVectors computeSceneVectors(vec3 N, vec3 V, vec3 L) {
  SceneVectors sv;
  sv.N = N; sv.V = V; sv.L = L;
  vec3 h = V + L;
  sv.H = dot(h, h) > 1e-12 ? normalize(h) : N;
  sv.R = reflect(-V, N);
  sv.NoL = clamp(dot(N, L), 0.0, 1.0);
  sv.NoV = clamp(dot(N, V), 1e-4, 1.0);
  sv.NoH = clamp(dot(N, sv.H), 0.0, 1.0);
  sv.LoH = clamp(dot(L, sv.H), 0.0, 1.0);
  return sv;
}

vec3 computeF0(MatProps mat) { return mix(vec3(0.04), mat.color, mat.metalness); }
vec3 computeDiffuseColor(MatProps mat) { return mat.color * (1.0 - mat.metalness); }

float D_GGX(float NoH, float roughness) {
  float r = max(roughness, 0.045);
  float a2 = r * r * r * r;
  float d = NoH * NoH * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

float G_SchlickGGX(float NoX, float k) { return NoX / max(NoX * (1.0 - k) + k, 1e-20); }

float G_Smith(float NoV, float NoL, float roughness) {
  float r = max(roughness, 0.045);
  float k = (r + 1.0) * (r + 1.0) / 8.0;
  return G_SchlickGGX(NoV, k) * G_SchlickGGX(NoL, k);
}

vec3 F_Schlick(float LoH, vec3 f0) { return f0 + (vec3(1.0) - f0) * pow(1.0 - LoH, 5.0); }

vec3 specularBRDF(SceneVectors sv, MatProps mat) {
  vec3 F = F_Schlick(sv.LoH, computeF0(mat));
  float DG = D_GGX(sv.NoH, mat.roughness) * G_Smith(sv.NoV, sv.NoL, mat.roughness);
  return F * DG / max(4.0 * sv.NoL * sv.NoV, 1e-20);
}

vec3 diffuseBRDF(SceneVectors sv, MatProps mat) { return computeDiffuseColor(mat) / PI; }

vec3 computeDirect(SceneVectors sv, MatProps mat, vec3 lightIn) {
  return (diffuseBRDF(sv, mat) + specularBRDF(sv, mat)) * lightIn * sv.NoL;
}

float pointLightAttenuation(float distance, float range) {
  float x = distance / range;
  float window = clamp(1.0 - x * x * x * x, 0.0, 1.0);
  return window * window / max(distance * distance, 1e-4);
}

#endif  // CORPUS_MISSING_ENTRY_POINT
