// Schlick's Fresnel approximation: twin of `F_Schlick` in brdf/brdf.glsl.
#pragma once

#include "reference/glsl_math.h"

namespace pbrcheck::ref {

// F(LoH) = f0 + (1 - f0) (1 - LoH)^5  (Schlick 1994, eq. 15). LoH = VoH by symmetry of H.
template <class T>
Vec3<T> F_Schlick(T LoH, const Vec3<T>& f0) {
  const T p = pow(T(1.0) - LoH, T(5.0));
  return f0 + (splat(T(1.0)) - f0) * p;
}

}  // namespace pbrcheck::ref
