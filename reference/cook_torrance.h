// The Cook-Torrance microfacet BRDF with a Lambert diffuse lobe, and the light it reflects:
// twin of `specularBRDF`, `diffuseBRDF` and `computeDirect` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/constants.h"
#include "reference/fresnel.h"
#include "reference/ggx.h"
#include "reference/glsl_math.h"
#include "reference/material.h"
#include "reference/scene_vectors.h"
#include "reference/smith.h"

namespace pbrcheck::ref {

// f_s = F G D / (4 NoL NoV)  (Cook & Torrance 1982; Walter et al. 2007 eq. 20).
template <class T>
Vec3<T> specularBRDF(const SceneVectors<T>& sv, const MatProps<T>& mat, const BrdfModel& model) {
  const Vec3<T> f0 = computeF0(mat, model);
  const T D = D_GGX(sv.NoH, mat.roughness, model);
  const T G = G_Smith(sv.NoV, sv.NoL, mat.roughness, model);
  const Vec3<T> F = F_Schlick(sv.LoH, f0);
  const Vec3<T> numerator = F * (D * G);
  return numerator / max(T(4.0) * sv.NoL * sv.NoV, T(model.min_denominator));
}

// f_d = diffuse_color / pi (Lambert), optionally weighted by (1 - F) (BrdfModel::diffuse).
template <class T>
Vec3<T> diffuseBRDF(const SceneVectors<T>& sv, const MatProps<T>& mat, const BrdfModel& model) {
  Vec3<T> kd = computeDiffuseColor(mat);
  if (model.diffuse == DiffuseModel::kLambertFresnelWeighted)
    kd = kd * (splat(T(1.0)) - F_Schlick(sv.LoH, computeF0(mat, model)));
  return kd / T(kPi);
}

// Reflected radiance L_o = (f_d + f_s) E_l NoL for incident light E_l (the light's colour times
// its intensity and attenuation at the shaded point).
template <class T>
Vec3<T> computeDirect(const SceneVectors<T>& sv, const MatProps<T>& mat, const Vec3<T>& lightIn,
                      const BrdfModel& model) {
  const Vec3<T> f = diffuseBRDF(sv, mat, model) + specularBRDF(sv, mat, model);
  return f * lightIn * sv.NoL;
}

}  // namespace pbrcheck::ref
