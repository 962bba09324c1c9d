// GGX prefiltering with filtered importance sampling: twin of ibl/prefilter.glsl.
#pragma once

#include <glm/vec4.hpp>

#include <vector>

#include "reference/brdf_model.h"
#include "reference/constants.h"
#include "reference/cube_sampling.h"
#include "reference/ggx.h"
#include "reference/ggx_sampling.h"

namespace pbrcheck::ref {

// Tangent-space L = reflect(-N, H) and the FIS source lod
// max(0.5 log2(Omega_s / Omega_p) + 0.5 log2(K), 0), Omega_s = 1 / (N pdf), pdf = D / 4,
// Omega_p = 4 pi / (6 size^2) (Krivanek & Colbert 2008).
template <class T>
glm::vec<4, T, glm::defaultp> prefilterSample(const SequenceSample<T>& xi, T roughness,
                                              T sample_count, T source_size, T fis_k,
                                              const BrdfModel& model) {
  const Vec3<T> H = importanceSampleGGX(xi, roughness);
  const T NoH = H.z;
  const Vec3<T> L{T(2.0) * NoH * H.x, T(2.0) * NoH * H.y, T(2.0) * NoH * NoH - T(1.0)};
  const T pdf = D_GGX(NoH, roughness, model) / T(4.0);
  const T omega_s = T(1.0) / (sample_count * pdf);
  const T omega_p = T(4.0) * T(kPi) / (T(6.0) * source_size * source_size);
  const T lod = max(T(0.5) * log2(omega_s / omega_p) + T(0.5) * log2(fis_k), T(0.0));
  return {L.x, L.y, L.z, lod};
}

// sum L(l) NoL / sum NoL over table entries [first, first + count) (tangent L, lod).
template <class T>
Vec3<T> prefilterRadiance(const EnvTexels& env, const PyramidLayout& source, const Vec3<T>& N,
                          const std::vector<glm::vec4>& table, int first, int count) {
  Vec3<T> Tv, B;
  tangentFrame(N, Tv, B);
  Vec3<T> sum = splat(T(0.0));
  T weight(0.0);
  for (int k = first; k < first + count; ++k) {
    const glm::vec4& s = table[static_cast<size_t>(k)];
    const T sx(double(s.x)), sy(double(s.y)), sz(double(s.z)), lod(double(s.w));
    const Vec3<T> L = Tv * sx + B * sy + N * sz;
    sum = sum + pyramidTrilinear(env, source, L, lod) * sz;
    weight = weight + sz;
  }
  return sum / weight;
}

}  // namespace pbrcheck::ref
