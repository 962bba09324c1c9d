// Smith masking-shadowing: twin of `G_SchlickGGX`, `G_Smith` and `V_Smith` in brdf/brdf.glsl.
//
// Each model is given twice: as G, the fraction of microfacets both visible and lit, and as the
// visibility V = G / (4 NoL NoV) with that denominator cancelled analytically, which keeps the
// model's finite limit at NoV = 0 and NoL = 0 where G / (4 NoL NoV) is 0 / 0 (docs/TOLERANCES.md,
// "Limits"). The standard forms of each (reference/forms.h) share one bound.
#pragma once

#include "reference/brdf_model.h"
#include "reference/deviations.h"
#include "reference/forms.h"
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
T schlickK(T roughness, const BrdfModel& model) {
  // Twin of brdf/brdf.glsl's schlickK: the roughness clamped as in D_GGX, inside.
  const T r = max(roughness, T(model.min_roughness));
  if (model.geometry == GeometryModel::kSmithSchlickIbl) return r * r / T(2.0);
  return (r + T(1.0)) * (r + T(1.0)) / T(8.0);
}

// The height-correlated Lambda terms NoL sqrt(NoV^2 (1 - a2) + a2) and NoV sqrt(NoL^2 (1 - a2) +
// a2) (Heitz 2014 eq. 99, as Filament's V_SmithGGXCorrelated), in one of their two sqrt forms:
// NoV^2 (1 - a2) + a2, or (NoV - a2 NoV) NoV + a2 (Filament's, Frostbite's).
template <class T>
T lambdaSum(T NoV, T NoL, T a2, bool factored) {
  const auto s = [&](T x) {
    return factored ? sqrt((x - a2 * x) * x + a2) : sqrt(x * x * (T(1.0) - a2) + a2);
  };
  return NoL * s(NoV) + NoV * s(NoL);
}

// Height-correlated Smith GGX as G2 = 2 NoL NoV / (Lambda sums) = 4 NoL NoV V.
template <class T>
T G_SmithGgxCorrelated(T NoV, T NoL, T roughness, const BrdfModel& model) {
  const T alpha = roughness * roughness;
  const T a2 = alpha * alpha;
  const T eps(model.min_denominator);
  const auto g = [&](bool factored) {
    return T(2.0) * NoL * NoV / max(lambdaSum(NoV, NoL, a2, factored), eps);
  };
  const auto viaV = [&](bool factored) {
    return T(4.0) * NoL * NoV * (T(0.5) / max(lambdaSum(NoV, NoL, a2, factored), eps));
  };
  return anyForm([&] { return g(false); }, [&] { return g(true); }, [&] { return viaV(false); },
                 [&] { return viaV(true); });
}

// V = 0.5 / (Lambda sums): finite at NoV = 0 for NoL > 0 (0.5 / (NoL alpha)).
template <class T>
T V_SmithGgxCorrelated(T NoV, T NoL, T roughness, const BrdfModel& model) {
  const T alpha = roughness * roughness;
  const T a2 = alpha * alpha;
  const T eps(model.min_denominator);
  return anyForm([&] { return T(0.5) / max(lambdaSum(NoV, NoL, a2, false), eps); },
                 [&] { return T(0.5) / max(lambdaSum(NoV, NoL, a2, true), eps); });
}

// Schlick-GGX: G = G1(NoV) G1(NoL); as one fraction; as 4 NoL NoV V.

template <class T>
T G_SmithSchlick(T NoV, T NoL, T k, const BrdfModel& model) {
  // The forms' parts once each: x (1 - k) + k of both angles, as G_SchlickGGX forms it.
  const T eps(model.min_denominator), one_minus_k = T(1.0) - k;
  const T dV = NoV * one_minus_k + k, dL = NoL * one_minus_k + k, dVL = max(dV * dL, eps);
  return anyForm([&] { return NoV / max(dV, eps) * (NoL / max(dL, eps)); },
                 [&] { return NoV * NoL / dVL; },
                 [&] { return T(4.0) * NoL * NoV * (T(0.25) / dVL); });
}

template <class T>
T V_SmithSchlick(T NoV, T NoL, T k, const BrdfModel& model) {
  const T eps(model.min_denominator), one_minus_k = T(1.0) - k;
  const T dV = NoV * one_minus_k + k, dL = NoL * one_minus_k + k;
  return anyForm(
      [&] { return T(0.25) / max(dV * dL, eps); },
      [&] { return T(1.0) / max(T(4.0) * dV * dL, eps); },
      [&] { return NoV / max(dV, eps) * (NoL / max(dL, eps)) / max(T(4.0) * NoL * NoV, eps); });
}

// G(l, v) in [0, 1]: the fraction of microfacets both visible and lit. Roughness is clamped as
// in D_GGX, so that D and G describe the same surface (a 0.045-rough D with the masking of a
// mirror would reflect more than it receives at grazing angles).
template <class T>
T G_Smith(T NoV, T NoL, T roughness, const BrdfModel& model) {
  const T r = max(roughness, T(model.min_roughness));
  const T G = model.geometry == GeometryModel::kSmithGgxHeightCorrelated
                  ? G_SmithGgxCorrelated(NoV, NoL, r, model)
                  : G_SmithSchlick(NoV, NoL, schlickK(r, model), model);
  return deviated(G, model, &TermDeviations::G);
}

// The visibility V = G / (4 NoL NoV) of the same model, in its cancelled form.
template <class T>
T V_Smith(T NoV, T NoL, T roughness, const BrdfModel& model) {
  const T r = max(roughness, T(model.min_roughness));
  const T V = model.geometry == GeometryModel::kSmithGgxHeightCorrelated
                  ? V_SmithGgxCorrelated(NoV, NoL, r, model)
                  : V_SmithSchlick(NoV, NoL, schlickK(r, model), model);
  return deviated(V, model, &TermDeviations::V);
}

}  // namespace pbrcheck::ref
