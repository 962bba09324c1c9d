// Schlick's Fresnel approximation: twin of both `F_Schlick` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/deviations.h"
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
  // mix(f0, 1, p) written out (glsl_math.h) so that f0 (1 - p) is formed once for it and for the
  // third form, and 1 - f0 once for both weights.
  const Vec3<T> one_minus_f0 = splat(T(1.0)) - f0;
  const auto forms = [&](T p) {
    const Vec3<T> f0_q = f0 * (T(1.0) - p);
    return anyForm([&] { return f0 + one_minus_f0 * p; }, [&] { return f0_q + splat(T(1.0)) * p; },
                   [&] { return splat(p) + f0_q; });
  };
  return anyForm([&] { return forms(by_pow); }, [&] { return forms(schlickWeight(LoH, true)); });
}

// F(LoH) = f0 + (f90 - f0) (1 - LoH)^5 with a grazing reflectance f90 (Filament's
// F_Schlick(f0, f90, VoH); Lagarde & de Rousiers 2014, p. 15), the fifth power by products.
// Forms: f0 + (f90 - f0) p and mix(f0, f90, p), p by products or pow().
template <class T>
Vec3<T> F_Schlick(T LoH, const Vec3<T>& f0, T f90) {
  const T by_products = schlickWeight(LoH, true);
  const Vec3<T> f90_minus_f0 = splat(f90) - f0;  // once for both weights
  const auto forms = [&](T p) {
    return anyForm([&] { return f0 + f90_minus_f0 * p; }, [&] { return mix(f0, splat(f90), p); });
  };
  return anyForm([&] { return forms(by_products); },
                 [&] { return forms(schlickWeight(LoH, false)); });
}

// The model's f90 for a reflectance f0 (BrdfModel::f90): 1, Filament's
// saturate(dot(f0, 50 * 0.33)), or Unreal's saturate(50 f0.g).
template <class T>
T grazingReflectance(const Vec3<T>& f0, GrazingReflectance g) {
  if (g == GrazingReflectance::kFilament)
    return clamp(dot(f0, splat(T(50.0) * T(0.33))), T(0.0), T(1.0));
  if (g == GrazingReflectance::kUnreal) return clamp(T(50.0) * f0.y, T(0.0), T(1.0));
  return T(1.0);
}

// The model's Fresnel term: Schlick with f90 = 1, or with the f90 the model derives from f0.
template <class T>
Vec3<T> F_Model(T LoH, const Vec3<T>& f0, const BrdfModel& model) {
  const Vec3<T> F = model.f90 == GrazingReflectance::kOne
                        ? F_Schlick(LoH, f0)
                        : F_Schlick(LoH, f0, grazingReflectance(f0, model.f90));
  return deviated(F, model, &TermDeviations::F);
}

}  // namespace pbrcheck::ref
