// The Cook-Torrance microfacet BRDF with a Lambert diffuse lobe, and the light it reflects:
// twin of `specularBRDF`, `diffuseBRDF` and `computeDirect` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/burley.h"
#include "reference/constants.h"
#include "reference/deviations.h"
#include "reference/fresnel.h"
#include "reference/ggx.h"
#include "reference/glsl_math.h"
#include "reference/material.h"
#include "reference/scene_vectors.h"
#include "reference/smith.h"

namespace pbrcheck::ref {

// f_s = F G D / (4 NoL NoV) = F D V  (Cook & Torrance 1982; Walter et al. 2007 eq. 20), evaluated
// in the visibility form F (D V), whose value at NoV = 0 and NoL = 0 is the model's limit (the G
// form is 0 / 0 there). The G form F (D G) / max(4 NoL NoV, eps) is a standard form where it
// agrees (reference/forms.h).
//
// specularLobe takes D and, as callables evaluated only for the forms that read them, V_Smith and
// G_Smith at sv (for a caller that holds them already); specularBRDF forms its own.
template <class T, class VisibilityOf, class GeometryOf>
Vec3<T> specularLobe(const SceneVectors<T>& sv, const MatProps<T>& mat, const BrdfModel& model,
                     const T& D, VisibilityOf V, GeometryOf G) {
  const Vec3<T> f0 = computeF0(mat, model);
  // Fresnel at LoH, or at VoH = dot(V, H) as a lobe that forms its own half vector reads it: equal
  // in real arithmetic, apart by |V - L| |dH| where V and L are nearly opposite.
  const Vec3<T> F =
      anyForm([&] { return F_Model(sv.LoH, f0, model); },
              [&] { return F_Model(clamp(dot(sv.V, sv.H), T(0.0), T(1.0)), f0, model); });
  const Vec3<T> fs =
      anyForm([&] { return F * (D * V()); },
              [&] {
                const T g = G();
                return F * (D * g) / max(T(4.0) * sv.NoL * sv.NoV, T(model.min_denominator));
              });
  return deviated(fs, model, &TermDeviations::specular);
}

template <class T>
Vec3<T> specularBRDF(const SceneVectors<T>& sv, const MatProps<T>& mat, const BrdfModel& model) {
  return specularLobe(
      sv, mat, model, D_GGX(sv.NoH, mat.roughness, model),
      [&] { return V_Smith(sv.NoV, sv.NoL, mat.roughness, model); },
      [&] { return G_Smith(sv.NoV, sv.NoL, mat.roughness, model); });
}

// f_d = diffuse_color / pi (Lambert), optionally weighted by (1 - F) (BrdfModel::diffuse); the
// 1 / pi as a division or as a product with the literal 1 / pi. Or Burley's lobe
// (reference/burley.h).
template <class T>
Vec3<T> diffuseBRDF(const SceneVectors<T>& sv, const MatProps<T>& mat, const BrdfModel& model) {
  Vec3<T> kd = computeDiffuseColor(mat);
  if (isBurley(model.diffuse))
    return deviated(burleyDiffuse(sv, kd, mat.roughness, model), model, &TermDeviations::diffuse);
  if (model.diffuse == DiffuseModel::kLambertFresnelWeighted)
    kd = kd * (splat(T(1.0)) - F_Model(sv.LoH, computeF0(mat, model), model));
  const Vec3<T> fd = anyForm([&] { return kd / T(kPi); }, [&] { return kd * T(kInvPi); });
  return deviated(fd, model, &TermDeviations::diffuse);
}

// Reflected radiance L_o = (f_d + f_s) E_l NoL for incident light E_l (the light's colour times
// its intensity and attenuation at the shaded point).
// The reflected radiance of the lobes f_d and f_s (diffuseBRDF, specularBRDF) lit by lightIn.
template <class T>
Vec3<T> computeDirect(const Vec3<T>& fd, const Vec3<T>& fs, const SceneVectors<T>& sv,
                      const Vec3<T>& lightIn) {
  // Forms: (f_d + f_s) E NoL grouped either way, or the lobes lit separately and summed (as the
  // glTF Sample Viewer accumulates f_diffuse and f_specular).
  const Vec3<T> f = fd + fs, E = lightIn * sv.NoL;  // each once, for the forms that share it
  return anyForm([&] { return f * lightIn * sv.NoL; }, [&] { return f * E; },
                 [&] { return fd * E + fs * E; });
}

template <class T>
Vec3<T> computeDirect(const SceneVectors<T>& sv, const MatProps<T>& mat, const Vec3<T>& lightIn,
                      const BrdfModel& model) {
  return computeDirect(diffuseBRDF(sv, mat, model), specularBRDF(sv, mat, model), sv, lightIn);
}

}  // namespace pbrcheck::ref
