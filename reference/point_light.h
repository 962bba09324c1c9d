// A point light: twin of `PointLight`, `pointLightAttenuation` and `shadePointLight` in
// brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/cook_torrance.h"
#include "reference/deviations.h"
#include "reference/glsl_math.h"
#include "reference/material.h"
#include "reference/scene_vectors.h"

namespace pbrcheck::ref {

template <class T>
struct PointLight {
  Vec3<T> position{T(0.0), T(0.0), T(0.0)};
  Vec3<T> color{T(1.0), T(1.0), T(1.0)};
  T intensity{1.0};  // radiant intensity (W/sr) along any direction
  T range{10.0};     // reach: the attenuation is exactly 0 at and beyond this distance
};

// The falloff A(d) of BrdfModel::falloff, with f = model.light_distance_floor:
//   windowed:        saturate(1 - (d / range)^4)^2 / max(d^2, f)   (Karis 2013 eq. 9; Filament's
//                    getSquareFalloffAttenuation / getDistanceAttenuation, f = 1e-4)
//   inverse-square:  1 / max(d^2, f)
//   khr-range:       saturate(1 - (d / range)^4) / max(d^2, f)      (KHR_lights_punctual)
//   directional:     1                                               (no falloff)
// and, with model.light_cutoff, 0 for d >= range (a light culled by its volume).
// Standard forms (reference/forms.h): d^2 as d * d or pow(d, 2) (the glTF Sample Viewer's),
// (d / range)^4 by products or pow(x, 4), and the window over d^2 as a quotient or a product
// with 1 / d^2.
template <class T>
T pointLightAttenuation(T distance, T range, const BrdfModel& model) {
  if (model.falloff == LightFalloff::kDirectional)
    return deviated(T(1.0), model, &TermDeviations::attenuation);
  // d^2 and the falloff's numerator by products, and by pow() where every form is evaluated (a
  // bound, reference/forms.h): each computed once, for the quotient form and the product form.
  struct Parts {
    T d2, numerator;
  };
  const auto parts = [&](bool pows) {
    const T d2 =
        max(pows ? pow(distance, T(2.0)) : distance * distance, T(model.light_distance_floor));
    if (model.falloff == LightFalloff::kInverseSquare) return Parts{d2, T(1.0)};
    const T x = distance / range;
    const T x2 = x * x;
    const T window = clamp(T(1.0) - (pows ? pow(x, T(4.0)) : x2 * x2), T(0.0), T(1.0));
    return Parts{d2, model.falloff == LightFalloff::kKhrRange ? window : window * window};
  };
  const Parts by_products = parts(false);
  const Parts by_pows = kCarriesBound<T> ? parts(true) : by_products;
  const auto quotient = [](const Parts& p) { return p.numerator / p.d2; };
  const auto product = [](const Parts& p) { return p.numerator * (T(1.0) / p.d2); };
  const T A = anyForm([&] { return quotient(by_products); }, [&] { return quotient(by_pows); },
                      [&] { return product(by_products); }, [&] { return product(by_pows); });
  if (!model.light_cutoff) return deviated(A, model, &TermDeviations::attenuation);
  return select(distance >= range, deviated(T(0.0), model, &TermDeviations::attenuation),
                deviated(A, model, &TermDeviations::attenuation));
}

// Radiance reflected towards V by the surface at P with normal N, lit by one point light.
template <class T>
Vec3<T> shadePointLight(const Vec3<T>& P, const Vec3<T>& N, const Vec3<T>& V,
                        const MatProps<T>& mat, const PointLight<T>& light,
                        const BrdfModel& model) {
  const Vec3<T> toLight = light.position - P;
  const T distance = length(toLight);
  // L as toLight / distance or normalize(toLight): the same vector, rounded differently.
  const Vec3<T> L = anyForm([&] { return toLight / distance; }, [&] { return normalize(toLight); });
  const SceneVectors<T> sv = computeSceneVectors(N, V, L, model);
  const Vec3<T> lightIn =
      light.color * (light.intensity * pointLightAttenuation(distance, light.range, model));
  return computeDirect(sv, mat, lightIn, model);
}

}  // namespace pbrcheck::ref
