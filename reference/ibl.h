// Image-based lighting at shading time: twin of ibl/ibl.glsl.
#pragma once

#include <glm/vec2.hpp>

#include "reference/brdf_model.h"
#include "reference/cube_sampling.h"
#include "reference/material.h"
#include "reference/scene_vectors.h"

namespace pbrcheck::ref {

enum class LodMapping { kLinear = 0, kFilament = 1 };
enum class DfgForm { kSingle = 0, kMultiscatter = 1 };

struct IblEnvironment {
  PyramidLayout prefiltered;
  PyramidLayout irradiance;
  Table2DLayout dfg;
  LodMapping lod_mapping = LodMapping::kLinear;
  DfgForm dfg_form = DfgForm::kSingle;
  bool energy_compensation = false;
};

// lod = r (levels - 1) (linear), or r (2 - r) (levels - 1) (Filament).
template <class T>
T roughnessToLod(T roughness, int levels, LodMapping mapping) {
  const T r = clamp(roughness, T(0.0), T(1.0));
  const T top(double(levels - 1));
  return mapping == LodMapping::kFilament ? r * (T(2.0) - r) * top : r * top;
}

template <class T>
glm::vec<2, T, glm::defaultp> sampleDFG(const EnvTexels& env, const IblEnvironment& ibl, T NoV,
                                        T roughness) {
  const auto t = table2DBilinear(env, ibl.dfg, NoV, roughness);
  if (ibl.dfg_form == DfgForm::kMultiscatter) return {t.y - t.x, t.x};
  return t;
}

template <class T>
Vec3<T> samplePrefiltered(const EnvTexels& env, const IblEnvironment& ibl, const Vec3<T>& R,
                          T roughness) {
  return pyramidTrilinear(env, ibl.prefiltered, R,
                          roughnessToLod(roughness, ibl.prefiltered.levels, ibl.lod_mapping));
}

template <class T>
Vec3<T> sampleIrradiance(const EnvTexels& env, const IblEnvironment& ibl, const Vec3<T>& N) {
  return pyramidSampleLevel(env, ibl.irradiance, N, 0);
}

// f0 A + B, times 1 + f0 (1 / (A + B) - 1) with energy compensation (Fdez-Aguera 2019, Turquin).
template <class T>
Vec3<T> iblSpecularColor(const IblEnvironment& ibl, const Vec3<T>& f0,
                         const glm::vec<2, T, glm::defaultp>& AB) {
  Vec3<T> specular = f0 * AB.x + splat(AB.y);
  if (ibl.energy_compensation)
    specular = specular * (splat(T(1.0)) + f0 * (T(1.0) / (AB.x + AB.y) - T(1.0)));
  return specular;
}

template <class T>
Vec3<T> computeIBL(const EnvTexels& env, const SceneVectors<T>& sv, const MatProps<T>& mat,
                   const IblEnvironment& ibl, const BrdfModel& model) {
  const auto AB = sampleDFG(env, ibl, sv.NoV, mat.roughness);
  const Vec3<T> specular = samplePrefiltered(env, ibl, sv.R, mat.roughness) *
                           iblSpecularColor(ibl, computeF0(mat, model), AB);
  const Vec3<T> diffuse = computeDiffuseColor(mat) * sampleIrradiance(env, ibl, sv.N);
  return (diffuse + specular) * mat.ambient_occlusion;
}

}  // namespace pbrcheck::ref
