// The lab's per-pixel model: getPixelColor = computeDirect (the point light, brdf/brdf.glsl) +
// computeIBL (ibl/ibl.glsl) + the emissive colour, with the opacity as alpha. Ambient occlusion
// scales the IBL term only (inside computeIBL); emissive is added as a linear colour, before
// exposure, tone mapping and gamma (brdf/tonemap.glsl). Twin of reference/pixel_color.h.

#ifndef PBRCHECK_PIXEL_COLOR_GLSL
#define PBRCHECK_PIXEL_COLOR_GLSL

#include "brdf/brdf.glsl"
#include "ibl/ibl.glsl"

// The pixel's terms, kept apart for the pixel check.
struct PixelLighting {
  vec3 direct;
  vec3 ibl;
  vec4 color;  // rgb linear radiance, a the opacity
};

vec4 combineLighting(vec3 direct, vec3 ibl, MatProps mat) {
  return vec4(direct + ibl + mat.emissive, mat.opacity);
}

// P the shading position (displaced), N the shading normal (normal-mapped), V towards the eye.
PixelLighting getPixelColor(vec3 P, vec3 N, vec3 V, MatProps mat, bool lightEnabled,
                            PointLight light, IblEnvironment env, float envIntensity) {
  PixelLighting c;
  c.direct = lightEnabled ? shadePointLight(P, N, V, mat, light) : vec3(0.0);
  SceneVectors sv = computeSceneVectors(N, V, normalize(light.position - P));
  c.ibl = computeIBL(sv, mat, env) * envIntensity;
  c.color = combineLighting(c.direct, c.ibl, mat);
  return c;
}

#endif  // PBRCHECK_PIXEL_COLOR_GLSL
