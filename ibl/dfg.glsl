// The split-sum BRDF integral, "DFG" (Karis 2013): with Fc = (1 - VoH)^5,
//   int f_s NoL dl = f0 A + B,  A = int (1 - Fc) G_vis,  B = int Fc G_vis,
// estimated with GGX importance sampling, where G_vis = G VoH / (NoH NoV) is the sample weight.
// G is Smith-Schlick with Karis's IBL k = r^2 / 2, or the height-correlated Smith GGX
// (DFG_GEOMETRY 1). Twin of reference/dfg.h.

#ifndef PBRCHECK_DFG_GLSL
#define PBRCHECK_DFG_GLSL

#include "brdf/brdf.glsl"
#include "ibl/sampling.glsl"

#ifndef DFG_GEOMETRY
#define DFG_GEOMETRY 0
#endif

float G_SmithIBL(float NoV, float NoL, float roughness) {
#if DFG_GEOMETRY == 1
  float alpha = roughness * roughness;
  float a2 = alpha * alpha;
  float lambdaV = NoL * sqrt(NoV * NoV * (1.0 - a2) + a2);
  float lambdaL = NoV * sqrt(NoL * NoL * (1.0 - a2) + a2);
  return 2.0 * NoL * NoV / max(lambdaV + lambdaL, MIN_DENOMINATOR);
#else
  float k = roughness * roughness / 2.0;
  return G_SchlickGGX(NoV, k) * G_SchlickGGX(NoL, k);
#endif
}

// (A, B) for one (NoV, roughness) over `count` samples of the sequence.
vec2 integrateDFG(float NoV, float roughness, int count) {
  vec3 V = vec3(sqrt(max(1.0 - NoV * NoV, 0.0)), 0.0, NoV);
  float A = 0.0;
  float B = 0.0;
  for (int i = 0; i < count; ++i) {
    vec3 H = importanceSampleGGX(sequence[i], roughness);
    float VoH = dot(V, H);
    vec3 L = H * (2.0 * VoH) - V;
    float NoL = L.z;
    if (NoL > 0.0 && VoH > 0.0) {
      float NoH = H.z;
      float G = G_SmithIBL(NoV, NoL, roughness);
      float Gvis = G * VoH / (NoH * NoV);
      float Fc = pow(1.0 - VoH, 5.0);
      A += (1.0 - Fc) * Gvis;
      B += Fc * Gvis;
    }
  }
  return vec2(A, B) / float(count);
}

#endif  // PBRCHECK_DFG_GLSL
