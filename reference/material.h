// Material properties and the metalness workflow: twin of `MatProps`, `computeF0` and
// `computeDiffuseColor` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

template <class T>
struct MatProps {
  T ambient_occlusion{1.0};
  T opacity{1.0};
  T metalness{0.0};
  T roughness{0.5};  // perceptual roughness; alpha = roughness^2 (Burley 2012)
  Vec3<T> emissive{T(0.0), T(0.0), T(0.0)};
  Vec3<T> color{T(1.0), T(1.0), T(1.0)};  // base colour, linear
};

// Specular reflectance at normal incidence: f0 = mix(0.04, color, metalness) (Karis 2013).
template <class T>
Vec3<T> computeF0(const MatProps<T>& mat, const BrdfModel& model) {
  return mix(splat(T(model.dielectric_f0)), mat.color, mat.metalness);
}

// Metals have no diffuse lobe: diffuse_color = (1 - metalness) color.
template <class T>
Vec3<T> computeDiffuseColor(const MatProps<T>& mat) {
  return mat.color * (T(1.0) - mat.metalness);
}

}  // namespace pbrcheck::ref
