// The GGX (Trowbridge-Reitz) normal distribution: twin of `D_GGX` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/constants.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

// D(h) = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2), alpha = roughness^2:
// Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces", eq. 33, with
// Burley's alpha = roughness^2. Normalised so that the integral of D(h) (n.h) over the hemisphere
// is 1. Roughness is clamped to model.min_roughness (see BrdfModel).
template <class T>
T D_GGX(T NoH, T roughness, const BrdfModel& model) {
  const T r = max(roughness, T(model.min_roughness));
  const T alpha = r * r;
  const T a2 = alpha * alpha;
  const T d = NoH * NoH * (a2 - T(1.0)) + T(1.0);
  return a2 / (T(kPi) * d * d);
}

}  // namespace pbrcheck::ref
