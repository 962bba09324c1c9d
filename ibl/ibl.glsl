// Image-based lighting at shading time: the split sum (Karis 2013) with the baked DFG table, the
// prefiltered radiance pyramid and the irradiance cube. Twin of reference/ibl.h.

#ifndef PBRCHECK_IBL_GLSL
#define PBRCHECK_IBL_GLSL

#include "brdf/brdf.glsl"
#include "ibl/cubemap.glsl"
#include "ibl/dfg_form.glsl"

const int LOD_MAPPING_LINEAR = 0;    // lod = r (levels - 1): level l holds roughness l / (levels - 1)
const int LOD_MAPPING_FILAMENT = 1;  // lod = r (2 - r) (levels - 1) (Filament's perceptualRoughnessToLod)

struct IblEnvironment {
  CubePyramid prefiltered;
  CubePyramid irradiance;  // E / pi, one level
  Table2D dfg;             // x: NoV, y: perceptual roughness
  int lodMapping;
  int dfgForm;
  bool energyCompensation;  // multiple-scattering compensation 1 + f0 (1 / E_ss - 1)
};

float roughnessToLod(float roughness, int levels, int mapping) {
  float r = clamp(roughness, 0.0, 1.0);
  float top = float(levels - 1);
  return mapping == LOD_MAPPING_FILAMENT ? r * (2.0 - r) * top : r * top;
}

// (A, B) at (NoV, roughness), whichever form the table holds.
vec2 sampleDFG(IblEnvironment env, float NoV, float roughness) {
  vec2 t = table2DBilinear(env.dfg, vec2(NoV, roughness));
  return env.dfgForm == DFG_FORM_MULTISCATTER ? vec2(t.y - t.x, t.x) : t;
}

vec3 samplePrefiltered(IblEnvironment env, vec3 R, float roughness) {
  return pyramidTrilinear(env.prefiltered, R,
                          roughnessToLod(roughness, env.prefiltered.levels, env.lodMapping));
}

vec3 sampleIrradiance(IblEnvironment env, vec3 N) {
  return pyramidSampleLevel(env.irradiance, N, 0);
}

// Specular reflectance of the split sum, f0 A + B, with the energy compensation of Fdez-Aguera
// 2019 / Filament (Turquin 2019): f_ss (1 + f0 (1 / (A + B) - 1)).
vec3 iblSpecularColor(IblEnvironment env, vec3 f0, vec2 AB) {
  vec3 specular = f0 * AB.x + AB.y;
  if (env.energyCompensation) specular *= vec3(1.0) + f0 * (1.0 / (AB.x + AB.y) - 1.0);
  return specular;
}

// Reflected radiance from the environment; ambient occlusion scales it (and only it).
vec3 computeIBL(SceneVectors sv, MatProps mat, IblEnvironment env) {
  vec2 AB = sampleDFG(env, sv.NoV, mat.roughness);
  vec3 specular = samplePrefiltered(env, sv.R, mat.roughness) * iblSpecularColor(env, computeF0(mat), AB);
  vec3 diffuse = computeDiffuseColor(mat) * sampleIrradiance(env, sv.N);
  return (diffuse + specular) * mat.ambient_occlusion;
}

#endif  // PBRCHECK_IBL_GLSL
