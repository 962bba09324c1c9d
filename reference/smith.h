// Smith masking-shadowing: twin of `G_SchlickGGX` and `G_Smith` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

// Schlick's G1 fitted to GGX: G1(x) = NoX / (NoX (1 - k) + k)  (Karis 2013, eq. 4). With the
// IBL k = 0 at roughness 0 a light on the horizon would be 0/0; the guard makes it 0.
template <class T>
T G_SchlickGGX(T NoX, T k, const BrdfModel& model) {
  return NoX / max(NoX * (T(1.0) - k) + k, T(model.min_denominator));
}

// k for Schlick-GGX. Direct light: k = (r + 1)^2 / 8, Disney's remap "only for analytic light
// sources"; image-based lighting: k = alpha / 2 = r^2 / 2 (Karis 2013).
template <class T>
T schlickK(T roughness, GeometryModel g) {
  if (g == GeometryModel::kSmithSchlickIbl) return roughness * roughness / T(2.0);
  return (roughness + T(1.0)) * (roughness + T(1.0)) / T(8.0);
}

// Height-correlated Smith GGX (Heitz 2014 eq. 99), as G2 = 4 NoL NoV V with Filament's
// V = 0.5 / (NoL sqrt(NoV^2 (1 - a2) + a2) + NoV sqrt(NoL^2 (1 - a2) + a2)).
template <class T>
T G_SmithGgxCorrelated(T NoV, T NoL, T roughness, const BrdfModel& model) {
  const T alpha = roughness * roughness;
  const T a2 = alpha * alpha;
  const T lambdaV = NoL * sqrt(NoV * NoV * (T(1.0) - a2) + a2);
  const T lambdaL = NoV * sqrt(NoL * NoL * (T(1.0) - a2) + a2);
  return T(2.0) * NoL * NoV / max(lambdaV + lambdaL, T(model.min_denominator));
}

// G(l, v) in [0, 1]: the fraction of microfacets both visible and lit. Roughness is clamped as
// in D_GGX, so that D and G describe the same surface (a 0.045-rough D with the masking of a
// mirror would reflect more than it receives at grazing angles).
template <class T>
T G_Smith(T NoV, T NoL, T roughness, const BrdfModel& model) {
  const T r = max(roughness, T(model.min_roughness));
  if (model.geometry == GeometryModel::kSmithGgxHeightCorrelated)
    return G_SmithGgxCorrelated(NoV, NoL, r, model);
  const T k = schlickK(r, model.geometry);
  return G_SchlickGGX(NoV, k, model) * G_SchlickGGX(NoL, k, model);
}

}  // namespace pbrcheck::ref
