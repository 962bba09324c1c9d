// The split-sum DFG integral: twin of ibl/dfg.glsl.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <vector>

#include "reference/brdf_model.h"
#include "reference/ggx_sampling.h"
#include "reference/smith.h"

namespace pbrcheck::ref {

enum class DfgGeometry { kSmithSchlickIbl, kSmithGgxHeightCorrelated };

template <class T>
T G_SmithIBL(T NoV, T NoL, T roughness, DfgGeometry g, const BrdfModel& model) {
  if (g == DfgGeometry::kSmithGgxHeightCorrelated)
    return G_SmithGgxCorrelated(NoV, NoL, roughness, model);
  const T k = roughness * roughness / T(2.0);
  return G_SchlickGGX(NoV, k, model) * G_SchlickGGX(NoL, k, model);
}

// (A, B) with f0 A + B = int f_s NoL dl (Karis 2013), over the first `count` sequence samples.
template <class T>
glm::vec<2, T, glm::defaultp> integrateDFG(T NoV, T roughness, const std::vector<glm::vec4>& seq,
                                           int count, DfgGeometry g, const BrdfModel& model) {
  const Vec3<T> V{sqrt(max(T(1.0) - NoV * NoV, T(0.0))), T(0.0), NoV};
  T A(0.0), B(0.0);
  for (int i = 0; i < count; ++i) {
    const Vec3<T> H =
        importanceSampleGGX(sequenceSample<T>(seq[static_cast<size_t>(i)]), roughness);
    const T VoH = dot(V, H);
    const Vec3<T> L = H * (T(2.0) * VoH) - V;
    const T NoL = L.z;
    // The GPU branches on its own NoL and VoH; the reference takes the branch of its value (a
    // sample within rounding of the horizon has weight ~0 either way).
    if (valueOf(NoL) > 0.0 && valueOf(VoH) > 0.0) {
      const T NoH = H.z;
      const T G = G_SmithIBL(NoV, NoL, roughness, g, model);
      const T Gvis = G * VoH / (NoH * NoV);
      const T Fc = pow(T(1.0) - VoH, T(5.0));
      A += (T(1.0) - Fc) * Gvis;
      B += Fc * Gvis;
    }
  }
  return {A / T(double(count)), B / T(double(count))};
}

}  // namespace pbrcheck::ref
