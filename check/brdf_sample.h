// One configuration of the BRDF cross-check as the GPU kernels read it (std430; every member a
// vec4 so that C++ and GLSL agree without padding rules; GLSL: check/kernels/sample.glsl), and
// its unpacking into the reference's types: the one place the C++ side reads a sample.
#pragma once

#include <glm/vec4.hpp>

#include "reference/material.h"
#include "reference/point_light.h"

namespace pbrcheck::check {

struct BrdfSample {
  glm::vec4 N;                      // xyz unit normal
  glm::vec4 V;                      // xyz unit direction towards the viewer
  glm::vec4 L;                      // xyz unit direction towards the light
  glm::vec4 color_roughness;        // rgb base colour (linear), w perceptual roughness
  glm::vec4 material;               // x metalness, y ambient occlusion, z opacity
  glm::vec4 P;                      // xyz shaded position
  glm::vec4 light_position_range;   // xyz light position (P + L * distance), w range
  glm::vec4 light_color_intensity;  // rgb colour, w intensity
};
static_assert(sizeof(BrdfSample) == 8 * 16);

// xyz of a float vector, exact (an input's only error is its own rounding, already done).
template <class T>
ref::Vec3<T> vec3Of(const glm::vec4& v) {
  return ref::fromFloat<T>(glm::vec3(v));
}

// sampleMaterial of check/kernels/sample.glsl.
template <class T>
ref::MatProps<T> materialOf(const BrdfSample& s) {
  ref::MatProps<T> m;
  m.metalness = T(double(s.material.x));
  m.ambient_occlusion = T(double(s.material.y));
  m.opacity = T(double(s.material.z));
  m.roughness = T(double(s.color_roughness.w));
  m.emissive = ref::splat(T(0.0));
  m.color = vec3Of<T>(s.color_roughness);
  return m;
}

// sampleLight of check/kernels/sample.glsl.
template <class T>
ref::PointLight<T> lightOf(const BrdfSample& s) {
  ref::PointLight<T> l;
  l.position = vec3Of<T>(s.light_position_range);
  l.range = T(double(s.light_position_range.w));
  l.color = vec3Of<T>(s.light_color_intensity);
  l.intensity = T(double(s.light_color_intensity.w));
  return l;
}

}  // namespace pbrcheck::check
