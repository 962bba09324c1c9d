// Smith masking-shadowing: twin of `G_SchlickGGX` and `G_Smith` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

// Schlick's G1 fitted to GGX: G1(x) = NoX / (NoX (1 - k) + k)  (Karis 2013, eq. 4).
template <class T>
T G_SchlickGGX(T NoX, T k) {
  return NoX / (NoX * (T(1.0) - k) + k);
}

// k for Schlick-GGX. Direct light: k = (r + 1)^2 / 8, Disney's remap "only for analytic light
// sources"; image-based lighting: k = alpha / 2 = r^2 / 2 (Karis 2013).
template <class T>
T schlickK(T roughness, GeometryModel g) {
  if (g == GeometryModel::kSmithSchlickIbl) return roughness * roughness / T(2.0);
  const T r = roughness + T(1.0);
  return r * r / T(8.0);
}

// Height-correlated Smith GGX (Heitz 2014 eq. 99), as G2 = 4 NoL NoV V with Filament's
// V = 0.5 / (NoL sqrt(NoV^2 (1 - a2) + a2) + NoV sqrt(NoL^2 (1 - a2) + a2)).
template <class T>
T G_SmithGgxCorrelated(T NoV, T NoL, T roughness) {
  const T alpha = roughness * roughness;
  const T a2 = alpha * alpha;
  const T lambdaV = NoL * sqrt(NoV * NoV * (T(1.0) - a2) + a2);
  const T lambdaL = NoV * sqrt(NoL * NoL * (T(1.0) - a2) + a2);
  return T(2.0) * NoL * NoV / (lambdaV + lambdaL);
}

// G(l, v) in [0, 1]: the fraction of microfacets both visible and lit.
template <class T>
T G_Smith(T NoV, T NoL, T roughness, const BrdfModel& model) {
  if (model.geometry == GeometryModel::kSmithGgxHeightCorrelated)
    return G_SmithGgxCorrelated(NoV, NoL, roughness);
  const T k = schlickK(roughness, model.geometry);
  return G_SchlickGGX(NoV, k) * G_SchlickGGX(NoL, k);
}

}  // namespace pbrcheck::ref
