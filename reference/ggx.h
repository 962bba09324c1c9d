// The GGX (Trowbridge-Reitz) normal distribution: twin of `D_GGX` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/constants.h"
#include "reference/deviations.h"
#include "reference/forms.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

// D(h) = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2), alpha = roughness^2:
// Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces", eq. 33, with
// Burley's alpha = roughness^2. Normalised so that the integral of D(h) (n.h) over the hemisphere
// is 1. Roughness is clamped to model.min_roughness (see BrdfModel).
//
// The standard forms (reference/forms.h): Walter's; Unreal's and Frostbite's
// d = (NoH a2 - NoH) NoH + 1; three.js's (1/pi) a2 / d^2; and Filament's
// k = alpha / (1 - NoH^2 + (NoH alpha)^2), D = k^2 / pi (Filament's D_GGX, fp32 path).
// At alpha = 0 every form is 0 for NoH < 1 and 0/0 at NoH = 1: the delta of a mirror, which has
// no pointwise value (a robustness configuration, docs/TOLERANCES.md).
template <class T>
T D_GGX(T NoH, T roughness, const BrdfModel& model) {
  const T r = max(roughness, T(model.min_roughness));
  const T alpha = r * r;
  const T a2 = alpha * alpha;
  // The denominator's first form, shared by the first and the third.
  const T d1 = NoH * NoH * (a2 - T(1.0)) + T(1.0);
  const T D = anyForm([&] { return a2 / (T(kPi) * d1 * d1); },
                      [&] {
                        const T d = (NoH * a2 - NoH) * NoH + T(1.0);
                        return a2 / (T(kPi) * d * d);
                      },
                      [&] { return T(kInvPi) * a2 / (d1 * d1); },
                      [&] {
                        const T a = NoH * alpha;
                        const T k = alpha / (T(1.0) - NoH * NoH + a * a);
                        return k * k * T(kInvPi);
                      });
  return deviated(D, model, &TermDeviations::D);
}

}  // namespace pbrcheck::ref
