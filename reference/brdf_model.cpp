#include "reference/brdf_model.h"

namespace pbrcheck::ref {

std::string_view name(GeometryModel g) {
  switch (g) {
    case GeometryModel::kSmithSchlickDirect:
      return "smith-schlick-direct";
    case GeometryModel::kSmithSchlickIbl:
      return "smith-schlick-ibl";
    case GeometryModel::kSmithGgxHeightCorrelated:
      return "smith-ggx-height-correlated";
  }
  return "?";
}

std::string_view name(DiffuseModel d) {
  switch (d) {
    case DiffuseModel::kLambert:
      return "lambert";
    case DiffuseModel::kLambertFresnelWeighted:
      return "lambert-fresnel-weighted";
    case DiffuseModel::kBurley:
      return "burley";
    case DiffuseModel::kBurleyAlpha:
      return "burley-alpha";
  }
  return "?";
}

std::string_view name(LightFalloff f) {
  switch (f) {
    case LightFalloff::kWindowedInverseSquare:
      return "windowed";
    case LightFalloff::kInverseSquare:
      return "inverse-square";
    case LightFalloff::kKhrRange:
      return "khr-range";
    case LightFalloff::kDirectional:
      return "directional";
  }
  return "?";
}

std::string_view name(GrazingReflectance f) {
  switch (f) {
    case GrazingReflectance::kOne:
      return "one";
    case GrazingReflectance::kFilament:
      return "filament";
    case GrazingReflectance::kUnreal:
      return "unreal";
  }
  return "?";
}

std::optional<GrazingReflectance> parseGrazingReflectance(std::string_view s) {
  for (auto f :
       {GrazingReflectance::kOne, GrazingReflectance::kFilament, GrazingReflectance::kUnreal})
    if (name(f) == s) return f;
  return std::nullopt;
}

std::optional<LightFalloff> parseLightFalloff(std::string_view s) {
  for (auto f : {LightFalloff::kWindowedInverseSquare, LightFalloff::kInverseSquare,
                 LightFalloff::kKhrRange, LightFalloff::kDirectional})
    if (name(f) == s) return f;
  return std::nullopt;
}

std::optional<GeometryModel> parseGeometryModel(std::string_view s) {
  for (auto g : {GeometryModel::kSmithSchlickDirect, GeometryModel::kSmithSchlickIbl,
                 GeometryModel::kSmithGgxHeightCorrelated})
    if (name(g) == s) return g;
  return std::nullopt;
}

std::optional<DiffuseModel> parseDiffuseModel(std::string_view s) {
  for (auto d : {DiffuseModel::kLambert, DiffuseModel::kLambertFresnelWeighted,
                 DiffuseModel::kBurley, DiffuseModel::kBurleyAlpha})
    if (name(d) == s) return d;
  return std::nullopt;
}

}  // namespace pbrcheck::ref
