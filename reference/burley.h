// Burley's diffuse lobe (Burley 2012, "Physically-Based Shading at Disney", §5.3): the twin of
// the diffuseBRDF that the glue generates for --diffuse burley and burley-alpha
// (check/brdf_glue.cpp), and of the engines' Diffuse_Burley (Unreal), DIFFUSE_BURLEY (Godot) and
// Fd_Burley (Filament).
#pragma once

#include "reference/brdf_model.h"
#include "reference/constants.h"
#include "reference/forms.h"
#include "reference/fresnel.h"
#include "reference/glsl_math.h"
#include "reference/scene_vectors.h"

namespace pbrcheck::ref {

inline bool isBurley(DiffuseModel d) {
  return d == DiffuseModel::kBurley || d == DiffuseModel::kBurleyAlpha;
}

// The roughness r of fd90: the perceptual roughness (Unreal, Godot) or alpha = r^2 (Filament,
// which passes pixel.roughness = alpha), r clamped below to model.min_roughness as D_GGX clamps it.
template <class T>
T burleyRoughness(T roughness, const BrdfModel& model) {
  const T r = max(roughness, T(model.min_roughness));
  return model.diffuse == DiffuseModel::kBurleyAlpha ? r * r : r;
}

// fd90 = 0.5 + 2 r LoH^2, the retro-reflection at grazing angles (Burley 2012 §5.3).
template <class T>
T burleyFd90(T LoH, T r) {
  return T(0.5) + T(2.0) * r * LoH * LoH;
}

// F_S(x) = 1 + (fd90 - 1)(1 - x)^5, the light (x = NoL) or view (x = NoV) scatter: Schlick's
// weight between 1 and fd90. Forms (reference/forms.h): 1 + (fd90 - 1) p (Unreal, Godot,
// Filament's F_Schlick(1, f90, x)) and mix(1, fd90, p), each with p by pow() or by products.
template <class T>
T burleyScatter(T x, T fd90) {
  const auto forms = [&](T p) {
    return anyForm([&] { return T(1.0) + (fd90 - T(1.0)) * p; },
                   [&] { return mix(T(1.0), fd90, p); });
  };
  return anyForm([&] { return forms(schlickWeight(x, false)); },
                 [&] { return forms(schlickWeight(x, true)); });
}

// f_d = (diffuse_color / pi) F_S(NoL) F_S(NoV) (Burley 2012 §5.3). Forms: (kd / pi)(ls vs);
// kd (ls vs) / pi; kd (ls vs (1 / pi)) (Filament's Fd_Burley times the diffuse colour);
// kd ((1 / pi) vs ls) (Unreal's and Godot's (1 / PI) * FdV * FdL).
template <class T>
Vec3<T> burleyDiffuse(const SceneVectors<T>& sv, const Vec3<T>& kd, T roughness,
                      const BrdfModel& model) {
  const T fd90 = burleyFd90(sv.LoH, burleyRoughness(roughness, model));
  const T ls = burleyScatter(sv.NoL, fd90);
  const T vs = burleyScatter(sv.NoV, fd90);
  return anyForm([&] { return kd / T(kPi) * (ls * vs); }, [&] { return kd * (ls * vs) / T(kPi); },
                 [&] { return kd * (ls * vs * T(kInvPi)); },
                 [&] { return kd * (T(kInvPi) * vs * ls); });
}

}  // namespace pbrcheck::ref
