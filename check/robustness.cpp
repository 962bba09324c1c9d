#include "check/robustness.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace pbrcheck::check {

Singularity singularityOf(const BrdfSample& s, const ref::BrdfModel& model) {
  const glm::dvec3 N(s.N), V(s.V), L(s.L), P(s.P), light(s.light_position_range);
  const double d = glm::length(light - P), range = s.light_position_range.w;
  if (d == 0.0) return Singularity::kLightAtPoint;
  // fp32 d is within a few ULP of the exact distance: at the cutoff its side is not defined.
  // (Only the inverse square jumps there: the windows reach 0 at the range by themselves.)
  if (model.light_cutoff && model.falloff == ref::LightFalloff::kInverseSquare &&
      std::abs(d - range) <= 1e-5 * range)
    return Singularity::kAtCutoff;
  const glm::dvec3 h = V + L;
  const double hh = glm::dot(h, h);
  // The shipped guard's threshold (brdf/brdf.glsl): below it fp32 H is noise or NaN.
  if (hh <= 1e-12) return Singularity::kHalfVectorUndefined;
  const double r = std::max(double(s.color_roughness.w), model.min_roughness);
  // alpha = r^2 = 0: D = 0 / 0 at NoH = 1, and fp32 NoH rounds to 1 within 2^-24 of it.
  if (r == 0.0 && glm::dot(N, h) / std::sqrt(hh) >= 1.0 - 1e-6) return Singularity::kMirrorDelta;
  const double NoV = std::max(glm::dot(N, V), model.min_NoV);
  if (NoV <= 0.0 && glm::dot(N, L) <= 0.0) return Singularity::kHorizon;
  return Singularity::kNone;
}

std::string_view describe(Singularity c) {
  switch (c) {
    case Singularity::kNone:
      return "none";
    case Singularity::kHalfVectorUndefined:
      return "half vector undefined (V + L = 0)";
    case Singularity::kMirrorDelta:
      return "mirror delta (roughness 0 at NoH = 1)";
    case Singularity::kHorizon:
      return "view and light on the horizon (NoV = NoL = 0)";
    case Singularity::kLightAtPoint:
      return "light at the shaded point";
    case Singularity::kAtCutoff:
      return "distance at the light's hard cutoff (the falloff is discontinuous there)";
  }
  return "unknown";
}

}  // namespace pbrcheck::check
