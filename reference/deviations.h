// A model term plus the shader's measured deviation from it (BrdfModel::deviations): how the
// reference evaluates the model around a shader's approximation of one of its terms
// (check/approximations.h, docs/BRING_YOUR_OWN_SHADER.md "Approximations").
#pragma once

#include <array>

#include "reference/brdf_model.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

template <class T>
T deviated(T value, const BrdfModel& model, double TermDeviations::*term) {
  return model.deviations ? value + T(model.deviations->*term) : value;
}

template <class T>
Vec3<T> deviated(const Vec3<T>& value, const BrdfModel& model,
                 std::array<double, 3> TermDeviations::*term) {
  if (!model.deviations) return value;
  const std::array<double, 3>& d = model.deviations->*term;
  return value + Vec3<T>{T(d[0]), T(d[1]), T(d[2])};
}

}  // namespace pbrcheck::ref
