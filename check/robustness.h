// Configurations where the model says nothing: the half vector of V = -L, the delta of a mirror
// (roughness 0 at NoH = 1), both directions on the horizon, a light at the shaded point. There
// a shader may return anything finite; a NaN or an Inf is a robustness finding (another GPU may
// propagate what llvmpipe's clamp hides), reported in a row of its own ("robustness"), never as
// a failure of the model's terms (docs/TOLERANCES.md, "Robustness").
#pragma once

#include <string_view>

#include "check/brdf_sample.h"
#include "reference/brdf_model.h"

namespace pbrcheck::check {

enum class Singularity {
  kNone,
  kHalfVectorUndefined,  // |V + L|^2 <= 1e-12: H = (V + L) / |V + L| has no value
  kMirrorDelta,          // alpha = 0 and NoH within 1e-6 of 1: D is a delta (0 / 0)
  kHorizon,              // NoV = 0 (min NoV 0) and NoL = 0: the lobe has no limit there
  kLightAtPoint,         // the light at the shaded point: L has no direction
  kAtCutoff,             // d within 1e-5 of the range of a light with a hard cutoff: A jumps
};

// The class of configuration `s` under `model`, from its exact (float) inputs.
Singularity singularityOf(const BrdfSample& s, const ref::BrdfModel& model);

// "half vector undefined (V + L = 0)", for the row's inputs.
std::string_view describe(Singularity c);

// The robustness row's name.
inline constexpr std::string_view kRobustnessRow = "robustness";

}  // namespace pbrcheck::check
