// The lab's per-pixel model: twin of ibl/pixel_color.glsl (getPixelColor = computeDirect +
// computeIBL + emissive, alpha the opacity).
#pragma once

#include "reference/ibl.h"
#include "reference/point_light.h"

namespace pbrcheck::ref {

template <class T>
struct PixelLighting {
  Vec3<T> direct, ibl;
  Vec4<T> color;
};

template <class T>
Vec4<T> combineLighting(const Vec3<T>& direct, const Vec3<T>& ibl, const MatProps<T>& mat) {
  const Vec3<T> c = direct + ibl + mat.emissive;
  return {c.x, c.y, c.z, mat.opacity};
}

template <class T>
PixelLighting<T> getPixelColor(const Vec3<T>& P, const Vec3<T>& N, const Vec3<T>& V,
                               const MatProps<T>& mat, bool light_enabled,
                               const PointLight<T>& light, const EnvTexels& env,
                               const IblEnvironment& ibl, T env_intensity, const BrdfModel& model) {
  PixelLighting<T> c;
  c.direct = light_enabled ? shadePointLight(P, N, V, mat, light, model) : splat(T(0.0));
  const SceneVectors<T> sv = computeSceneVectors(N, V, normalize(light.position - P), model);
  c.ibl = computeIBL(env, sv, mat, ibl, model) * env_intensity;
  c.color = combineLighting(c.direct, c.ibl, mat);
  return c;
}

}  // namespace pbrcheck::ref
