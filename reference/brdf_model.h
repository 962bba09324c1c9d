// The BRDF model a shader claims to implement: which standard variant of each term, and the
// numerical guards it applies. The shipped shader (brdf/brdf.glsl) is the default; a user's shader
// is checked against the model it names (pbrcheck validate --geometry ..., --diffuse ...).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace pbrcheck::ref {

enum class GeometryModel {
  // Smith with the Schlick-GGX G1 = NoX / (NoX (1 - k) + k), k = (r + 1)^2 / 8: Karis 2013,
  // "Real Shading in Unreal Engine 4", eq. 4 with the remap for analytic lights.
  kSmithSchlickDirect,
  // The same with k = r^2 / 2 = alpha / 2 (Karis 2013, for image-based lighting).
  kSmithSchlickIbl,
  // Height-correlated Smith GGX, G2 = 1 / (1 + Lambda(v) + Lambda(l)): Heitz 2014,
  // "Understanding the Masking-Shadowing Function", eq. 99; Filament's V_SmithGGXCorrelated.
  kSmithGgxHeightCorrelated,
};

enum class DiffuseModel {
  kLambert,                 // diffuse_color / pi
  kLambertFresnelWeighted,  // (1 - F) diffuse_color / pi (LearnOpenGL's kD = 1 - kS)
  // (diffuse_color / pi) F_S(NoL) F_S(NoV), F_S(x) = 1 + (fd90 - 1)(1 - x)^5,
  // fd90 = 0.5 + 2 r LoH^2 with r the perceptual roughness: Burley 2012, "Physically-Based
  // Shading at Disney", §5.3 (Unreal's Diffuse_Burley, Godot's DIFFUSE_BURLEY).
  kBurley,
  // The same with r = alpha = roughness^2 (Filament's Fd_Burley(pixel.roughness, ...)).
  kBurleyAlpha,
};

// A point light's falloff with distance d (reference/point_light.h).
enum class LightFalloff {
  // saturate(1 - (d / range)^4)^2 / max(d^2, floor): Karis 2013 eq. 9; Filament's
  // getSquareFalloffAttenuation x getDistanceAttenuation.
  kWindowedInverseSquare,
  // 1 / max(d^2, floor): the physical falloff (LearnOpenGL's 1 / (d * d) with floor 0).
  kInverseSquare,
  // clamp(1 - (d / range)^4, 0, 1) / max(d^2, floor): the range window that KHR_lights_punctual
  // recommends (glTF Sample Viewer's getRangeAttenuation), not squared.
  kKhrRange,
  // 1: a directional light, whose intensity arrives unattenuated from the direction of its
  // position (KHR_lights_punctual's "directional"; Filament's directional light).
  kDirectional,
};

// Schlick's grazing reflectance f90.
enum class GrazingReflectance {
  kOne,       // f90 = 1 (Schlick 1994)
  kFilament,  // f90 = saturate(dot(f0, 50 * 0.33)) (Filament; Lagarde & de Rousiers 2014 p. 15)
  kUnreal,    // f90 = saturate(50 f0.g) (Unreal's F_Schlick)
};

// How far a shader's approximated terms lie from the model at one configuration: the GPU's value
// of each minus the model's, on the GPU's own inputs (check/approximations.h). The reference adds
// them where it evaluates those terms, so that the terms built on an approximation (the lobes on
// an approximate Fresnel) are checked exactly around the shader's own values of it.
struct TermDeviations {
  std::array<double, 3> F{}, specular{}, diffuse{};
  double D = 0.0, G = 0.0, V = 0.0, attenuation = 0.0;
};

struct BrdfModel {
  GeometryModel geometry = GeometryModel::kSmithSchlickDirect;
  DiffuseModel diffuse = DiffuseModel::kLambert;
  LightFalloff falloff = LightFalloff::kWindowedInverseSquare;
  GrazingReflectance f90 = GrazingReflectance::kOne;
  // The floor of d^2 in the falloff, which keeps a light at d -> 0 finite (Filament's 1e-4); 0
  // for a shader that divides by d^2 as it is.
  double light_distance_floor = 1e-4;
  // A hard cutoff at the light's range: A(d) = 0 for d >= range, as engines that cull a light by
  // its volume add to a falloff that never reaches 0 (LearnOpenGL's light volumes). The falloff
  // is discontinuous at d = range: configurations there are a robustness class.
  bool light_cutoff = false;
  // D_GGX and G_Smith clamp perceptual roughness from below: a point light in a perfect mirror
  // is a delta that has no pointwise value (0/0 at NoH = 1). Filament's
  // MIN_PERCEPTUAL_ROUGHNESS for fp32.
  double min_roughness = 0.045;
  // NoV is clamped to [min_NoV, 1] (Filament's MIN_N_DOT_V), NoL, NoH and LoH to [0, 1].
  double min_NoV = 1e-4;
  // Denominators that vanish with their numerators (4 NoL NoV at NoL = 0, Schlick's G1 at
  // NoX = k = 0) are clamped to at least this, which turns 0/0 into 0.
  double min_denominator = 1e-20;
  double dielectric_f0 = 0.04;
  // The shader's approximated terms at the configuration being checked; none where null.
  const TermDeviations* deviations = nullptr;
};

std::string_view name(GeometryModel g);
std::string_view name(DiffuseModel d);
std::string_view name(LightFalloff f);
std::string_view name(GrazingReflectance f);
std::optional<GrazingReflectance> parseGrazingReflectance(std::string_view s);
std::optional<LightFalloff> parseLightFalloff(std::string_view s);
std::optional<GeometryModel> parseGeometryModel(std::string_view s);
std::optional<DiffuseModel> parseDiffuseModel(std::string_view s);

}  // namespace pbrcheck::ref
