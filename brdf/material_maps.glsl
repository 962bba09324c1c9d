// A material's properties at a shaded point, from its factors and its maps' texel values.
// Twin of reference/material_maps.h.
//
// A map that is disabled contributes its neutral texel: 1 for albedo, roughness, metalness, ao,
// emissive and opacity; (0.5, 0.5, 1) (the unperturbed normal) for the normal map.

#ifndef PBRCHECK_MATERIAL_MAPS_GLSL
#define PBRCHECK_MATERIAL_MAPS_GLSL

#include "brdf/brdf.glsl"

struct MaterialFactors {
  vec3 color;
  float roughness;
  float metalness;
  vec3 emissive;  // emissive colour times strength
  float opacity;
  float normal_scale;
};

// The maps' values at the point, as sampled (linear: sRGB maps are decoded by the sampler).
struct MapTexels {
  vec3 albedo;
  vec3 normal;  // tangent space, stored (n + 1) / 2
  float roughness;
  float metalness;
  float ao;
  vec3 emissive;
  float opacity;
};

MatProps setupMaterial(MaterialFactors f, MapTexels t) {
  MatProps m;
  m.color = f.color * t.albedo;
  m.roughness = clamp(f.roughness * t.roughness, 0.0, 1.0);
  m.metalness = clamp(f.metalness * t.metalness, 0.0, 1.0);
  m.ambient_occlusion = t.ao;
  m.emissive = f.emissive * t.emissive;
  m.opacity = clamp(f.opacity * t.opacity, 0.0, 1.0);
  return m;
}

#endif  // PBRCHECK_MATERIAL_MAPS_GLSL
