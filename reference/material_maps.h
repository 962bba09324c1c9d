// A material's properties from its factors and map texels: twin of brdf/material_maps.glsl.
#pragma once

#include "reference/glsl_math.h"
#include "reference/material.h"

namespace pbrcheck::ref {

template <class T>
struct MaterialFactors {
  Vec3<T> color{T(1.0), T(1.0), T(1.0)};
  T roughness{0.5}, metalness{0.0};
  Vec3<T> emissive{T(0.0), T(0.0), T(0.0)};
  T opacity{1.0}, normal_scale{1.0};
};

// The maps' sampled values; disabled maps hold the neutral texel (1, or (0.5, 0.5, 1)).
template <class T>
struct MapTexels {
  Vec3<T> albedo{T(1.0), T(1.0), T(1.0)};
  Vec3<T> normal{T(0.5), T(0.5), T(1.0)};
  T roughness{1.0}, metalness{1.0}, ao{1.0};
  Vec3<T> emissive{T(1.0), T(1.0), T(1.0)};
  T opacity{1.0};
};

template <class T>
MatProps<T> setupMaterial(const MaterialFactors<T>& f, const MapTexels<T>& t) {
  MatProps<T> m;
  m.color = f.color * t.albedo;
  m.roughness = clamp(f.roughness * t.roughness, T(0.0), T(1.0));
  m.metalness = clamp(f.metalness * t.metalness, T(0.0), T(1.0));
  m.ambient_occlusion = t.ao;
  m.emissive = f.emissive * t.emissive;
  m.opacity = clamp(f.opacity * t.opacity, T(0.0), T(1.0));
  return m;
}

}  // namespace pbrcheck::ref
