// Schlick's Fresnel approximation: twin of both `F_Schlick` in brdf/brdf.glsl.
#pragma once

#include "reference/forms.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

// (1 - LoH)^5 as pow() or as products, the two ways shaders write it.
template <class T>
T schlickWeight(T LoH, bool by_products) {
  const T x = T(1.0) - LoH;
  if (!by_products) return pow(x, T(5.0));
  const T x2 = x * x;
  return x2 * x2 * x;
}

// F(LoH) = f0 + (1 - f0) (1 - LoH)^5  (Schlick 1994, eq. 15). LoH = VoH by symmetry of H.
// Its standard forms (reference/forms.h): f0 + (1 - f0) p; mix(f0, 1, p) = f0 (1 - p) + p;
// p + f0 (1 - p) (Filament's F_Schlick(f0, VoH)); each with p by pow() or by products.
template <class T>
Vec3<T> F_Schlick(T LoH, const Vec3<T>& f0) {
  const T by_pow = schlickWeight(LoH, false);
  const auto forms = [&](T p) {
    return anyForm([&] { return f0 + (splat(T(1.0)) - f0) * p; },
                   [&] { return mix(f0, splat(T(1.0)), p); },
                   [&] { return splat(p) + f0 * (T(1.0) - p); });
  };
  return anyForm([&] { return forms(by_pow); }, [&] { return forms(schlickWeight(LoH, true)); });
}

// F(LoH) = f0 + (f90 - f0) (1 - LoH)^5 with a grazing reflectance f90 (Filament's
// F_Schlick(f0, f90, VoH); Lagarde & de Rousiers 2014, p. 15), the fifth power by products.
// Forms: f0 + (f90 - f0) p and mix(f0, f90, p), p by products or pow().
template <class T>
Vec3<T> F_Schlick(T LoH, const Vec3<T>& f0, T f90) {
  const T by_products = schlickWeight(LoH, true);
  const auto forms = [&](T p) {
    return anyForm([&] { return f0 + (splat(f90) - f0) * p; },
                   [&] { return mix(f0, splat(f90), p); });
  };
  return anyForm([&] { return forms(by_products); },
                 [&] { return forms(schlickWeight(LoH, false)); });
}

}  // namespace pbrcheck::ref
