// GGX importance sampling over the shared sample sequence: twin of ibl/sampling.glsl.
#pragma once

#include <glm/vec4.hpp>

#include "reference/glsl_math.h"

namespace pbrcheck::ref {

// One entry of the sample sequence as both sides read it: u, cos(phi), sin(phi) (floats).
template <class T>
struct SequenceSample {
  T u, cos_phi, sin_phi;
};

template <class T>
SequenceSample<T> sequenceSample(const glm::vec4& xi) {
  return {T(double(xi.x)), T(double(xi.y)), T(double(xi.z))};
}

// A GGX half vector in tangent space (N = +z): cos^2 theta_h = (1 - u) / (1 + (alpha^2 - 1) u)
// (Walter et al. 2007 eqs. 35-36), alpha = roughness^2.
template <class T>
Vec3<T> importanceSampleGGX(const SequenceSample<T>& xi, T roughness) {
  const T alpha = roughness * roughness;
  const T a2 = alpha * alpha;
  const T cos2 = (T(1.0) - xi.u) / (T(1.0) + (a2 - T(1.0)) * xi.u);
  const T cos_theta = sqrt(cos2);
  const T sin_theta = sqrt(max(T(1.0) - cos2, T(0.0)));
  return {sin_theta * xi.cos_phi, sin_theta * xi.sin_phi, cos_theta};
}

// Orthonormal basis around unit N (Duff et al. 2017).
template <class T>
void tangentFrame(const Vec3<T>& N, Vec3<T>& Tv, Vec3<T>& B) {
  const T sign = valueOf(N.z) >= 0.0 ? T(1.0) : T(-1.0);
  const T a = T(-1.0) / (sign + N.z);
  const T b = N.x * N.y * a;
  Tv = {T(1.0) + sign * N.x * N.x * a, sign * b, -sign * N.x};
  B = {b, sign + N.y * N.y * a, -N.y};
}

}  // namespace pbrcheck::ref
