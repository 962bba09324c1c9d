// A term's tolerance that does not depend on how a shader orders its arithmetic.
//
// A shader may write a term in any of its standard algebraic forms (Schlick as f0 + (1 - f0) p,
// mix(f0, 1, p) or p + f0 (1 - p); D_GGX with (NoH^2)(a2 - 1) + 1 or (NoH a2 - NoH) NoH + 1; the
// specular as F G D / (4 NoL NoV) or F V D). The forms are equal in real arithmetic; in fp32 each
// has its own rounding, so a bound propagated through one form alone fails another that is as
// correct (docs/TOLERANCES.md, "Forms"). The reference therefore evaluates every standard form
// and, with GlslFloat, keeps the first form's value with the largest bound and bias of all the
// forms that agree with it there:
//
//   bound = max over forms i of (bound_i + |value_i - value_0|),  the same for bias,
//
// where form i takes part only at points where |value_i - value_0| <= bound_i + bound_0: a form
// that is singular where the model is not (the G form's 0 / 0 at NoV = 0, where the visibility
// form has the model's limit) is a different function there, not another rounding of this one;
// so is a form with no finite bound (its divisor's interval reaches 0), which would otherwise
// let any value pass.
// With double or float every form but the first is skipped: the reference value is unchanged.
#pragma once

#include <glm/vec3.hpp>

#include <cmath>
#include <type_traits>

#include "reference/glsl_float.h"

namespace pbrcheck::ref {

// The envelope of form `f` over `e` (which holds the first form's value).
inline void widenByForm(GlslFloat& e, const GlslFloat& first, const GlslFloat& f) {
  const double gap = std::abs(f.value - first.value);
  if (!(gap <= f.bound + first.bound)) return;  // not the same value here (or NaN)
  if (!std::isfinite(f.bound)) return;          // singular within its inputs' interval
  e.bound = std::max(e.bound, f.bound + gap);
  e.bias = std::max(e.bias, std::min(f.bias + gap, e.bound));
}
using GlslVec3 = glm::vec<3, GlslFloat, glm::defaultp>;
inline void widenByForm(GlslVec3& e, const GlslVec3& first, const GlslVec3& f) {
  for (int i = 0; i < 3; ++i) widenByForm(e[i], first[i], f[i]);
}

template <class T>
inline constexpr bool kCarriesBound = std::is_same_v<T, GlslFloat> || std::is_same_v<T, GlslVec3>;

// The value of `first()`; with a bound, the envelope of every form's bound (above).
template <class First, class... Rest>
auto anyForm(First&& first, Rest&&... rest) {
  using R = decltype(first());
  if constexpr (kCarriesBound<R>) {
    const R f0 = first();
    R e = f0;
    (widenByForm(e, f0, rest()), ...);
    return e;
  } else {
    return first();
  }
}

}  // namespace pbrcheck::ref
