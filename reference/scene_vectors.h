// The shading frame of one point: twin of `SceneVectors` / `computeSceneVectors` in brdf/brdf.glsl.
#pragma once

#include "reference/brdf_model.h"
#include "reference/glsl_math.h"

namespace pbrcheck::ref {

template <class T>
struct SceneVectors {
  Vec3<T> V, L, N, H, R;
  T NoL, NoV, NoH, LoH;
};

// N, V, L are unit vectors (V towards the viewer, L towards the light). H is the half vector
// (Walter et al. 2007 eq. 13); where V + L vanishes (L = -V) it falls back to N, and NoL is 0
// there anyway. R is the mirror direction of V, used by image-based lighting.
// Standard forms (reference/forms.h): H by either evaluation of normalize (glsl_math.h); R as
// reflect(-V, N) or renormalised; LoH as dot(L, H) or VoH = dot(V, H), equal in real arithmetic.
template <class T>
SceneVectors<T> computeSceneVectors(const Vec3<T>& N, const Vec3<T>& V, const Vec3<T>& L,
                                    const BrdfModel& model) {
  SceneVectors<T> sv;
  sv.N = N;
  sv.V = V;
  sv.L = L;
  const Vec3<T> h = V + L;
  sv.H = select(dot(h, h) > T(1e-12), normalize(h), N);
  const Vec3<T> r = reflect(-V, N);
  sv.R = anyForm([&] { return r; }, [&] { return normalize(r); });
  sv.NoL = clamp(dot(N, L), T(0.0), T(1.0));
  sv.NoV = clamp(dot(N, V), T(model.min_NoV), T(1.0));
  sv.NoH = clamp(dot(N, sv.H), T(0.0), T(1.0));
  sv.LoH = anyForm([&] { return clamp(dot(L, sv.H), T(0.0), T(1.0)); },
                   [&] { return clamp(dot(V, sv.H), T(0.0), T(1.0)); });
  return sv;
}

}  // namespace pbrcheck::ref
