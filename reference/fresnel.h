// Schlick's Fresnel approximation: twin of both `F_Schlick` in brdf/brdf.glsl.
#pragma once

#include "reference/glsl_math.h"

namespace pbrcheck::ref {

// F(LoH) = f0 + (1 - f0) (1 - LoH)^5  (Schlick 1994, eq. 15). LoH = VoH by symmetry of H.
template <class T>
Vec3<T> F_Schlick(T LoH, const Vec3<T>& f0) {
  const T p = pow(T(1.0) - LoH, T(5.0));
  return f0 + (splat(T(1.0)) - f0) * p;
}

// F(LoH) = f0 + (f90 - f0) (1 - LoH)^5 with a grazing reflectance f90 (Filament's
// F_Schlick(f0, f90, VoH); Lagarde & de Rousiers 2014, p. 15), the fifth power by products.
template <class T>
Vec3<T> F_Schlick(T LoH, const Vec3<T>& f0, T f90) {
  const T x = T(1.0) - LoH;
  const T x2 = x * x;
  const T p5 = x2 * x2 * x;
  return f0 + (splat(f90) - f0) * p5;
}

}  // namespace pbrcheck::ref
