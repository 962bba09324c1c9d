// GGX prefiltering of a radiance cube for the split sum (Karis 2013), with N = V = R, weighted by
// NoL, and filtered importance sampling (Krivanek & Colbert 2008, "Real-time Shading with
// Filtered Importance Sampling"): each sample reads the source mip whose texels subtend the
// sample's solid angle, lod = 0.5 log2(Omega_s / Omega_p) + 0.5 log2(K). Twin of
// reference/prefilter.h.

#ifndef PBRCHECK_PREFILTER_GLSL
#define PBRCHECK_PREFILTER_GLSL

#include "brdf/brdf.glsl"
#include "ibl/cubemap.glsl"
#include "ibl/sampling.glsl"

// One entry of a level's sample table: tangent-space L (xyz) and its source lod (w), for the
// level's roughness; built by prefilterSample and compacted to NoL > 0.
vec4 prefilterSample(vec4 xi, float roughness, float sampleCount, float sourceSize, float fisK) {
  vec3 H = importanceSampleGGX(xi, roughness);
  float NoH = H.z;
  vec3 L = vec3(2.0 * NoH * H.x, 2.0 * NoH * H.y, 2.0 * NoH * NoH - 1.0);  // reflect(-N, H)
  // pdf(l) = D(h) NoH / (4 VoH) = D / 4 with V = N.
  float pdf = D_GGX(NoH, roughness) / 4.0;
  float omegaS = 1.0 / (sampleCount * pdf);
  float omegaP = 4.0 * PBR_PI / (6.0 * sourceSize * sourceSize);
  float lod = max(0.5 * log2(omegaS / omegaP) + 0.5 * log2(fisK), 0.0);
  return vec4(L, lod);
}

// The prefiltered radiance towards N: sum of L(l) NoL / sum of NoL over the table's samples, the
// table's `count` entries from texel `first` of envTexels on.
vec3 prefilterRadiance(CubePyramid source, vec3 N, int first, int count) {
  vec3 T;
  vec3 B;
  tangentFrame(N, T, B);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int k = first; k < first + count; ++k) {
    vec4 s = envTexel(k);
    vec3 L = T * s.x + B * s.y + N * s.z;
    float NoL = s.z;
    sum += pyramidTrilinear(source, L, s.w) * NoL;
    weight += NoL;
  }
  return sum / weight;
}

#endif  // PBRCHECK_PREFILTER_GLSL
