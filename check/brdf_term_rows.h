// The reference of each BRDF row (check/brdf_terms.h), written once for any bounded scalar T:
// GlslFloat, one configuration, or GlslFloatLanes (reference/glsl_float_lanes.h), several
// configurations in SIMD lanes, bit for bit the same per lane. A row reads its inputs (the sample's
// floats, exact, and the GPU's intermediates from its record) and, for a row that says so
// (BrdfTerm::reads_own_values), its own GPU values `own`; it writes its components to `r`.
#pragma once

#include <glm/vec4.hpp>

#include <array>
#include <cmath>
#include <optional>
#include <string_view>
#include <utility>

#include "check/brdf_sample.h"
#include "reference/brdf_model.h"
#include "reference/cook_torrance.h"
#include "reference/fresnel.h"
#include "reference/glsl_float.h"
#include "reference/point_light.h"
#include "reference/scene_vectors.h"

namespace pbrcheck::check {

// What the GPU computed on the way to the terms, read back from its record (the rows
// computeSceneVectors, computeF0 and pointLightAttenuation): each term is compared on these, its
// own inputs, so that a row's error is its own arithmetic.
template <class T>
struct GpuIntermediatesOf {
  ref::SceneVectors<T> sv;  // N, V, L exact; H, R and the dot products the GPU's
  ref::Vec3<T> f0;
  T distance, attenuation;
  ref::Vec3<T> light_in;
};

// What several rows of one evaluation form alike, kept by the first and read by the others (the
// same function of the same inputs, so the same bits): the exact scene vectors of N, V, L
// (termInputsOf forms them for H's bound; the row computeSceneVectors is they), and on the GPU's
// scene vectors D, G and V (their rows; the specular lobe reads them) and the lobes (the rows
// specularBRDF and diffuseBRDF; computeDirect lights them).
// Only for an evaluation of the rows under one model: not around approximations, whose model
// changes between rows.
template <class T>
struct SharedTerms {
  std::optional<ref::SceneVectors<T>> exact_sv;
  std::optional<T> D, G, V;  // on the GPU's scene vectors: the rows, and the specular lobe's
  std::optional<ref::Vec3<T>> specular, diffuse;
};

// Everything a row's reference may read, for one configuration (or one per lane).
template <class T>
struct TermInputsOf {
  const BrdfSample* sample = nullptr;  // the first lane's
  ref::Vec3<T> N, V, L, P;             // the sample's floats, exact
  ref::MatProps<T> mat;
  ref::PointLight<T> light;
  GpuIntermediatesOf<T> gpu;
  const ref::BrdfModel* model = nullptr;
  SharedTerms<T>* shared = nullptr;  // none: every row forms its own
};

// Where the intermediates lie in a record (BrdfTermLayout's first slots of their rows).
struct IntermediateSlots {
  int vectors = 0, f0 = 0, light = 0;
};

namespace lanes_of {

// Lane j of T from the float at `at(j)`, an input: T(double(float)) of each configuration.
template <class T, class F>
T fromFloat(F at) {
  if constexpr (T::kLanes == 1) {
    return T(static_cast<double>(*at(0)));
  } else {
    const float* p[T::kLanes];
    for (size_t j = 0; j < T::kLanes; ++j) p[j] = at(j);
    return T::fromFloats(p);
  }
}

}  // namespace lanes_of

// The sample's floats of configurations s[j], j < T::kLanes, exact: N, V, L, P, the material and
// the light (the rest of TermInputsOf left as it is), as vec3Of, materialOf and lightOf
// (check/brdf_sample.h) form them, each float read into its lane directly.
template <class T>
void sampleInputsOf(const BrdfSample* const* s, TermInputsOf<T>& in) {
  // The float `member` of `field` (a vec4 of BrdfSample) in each lane.
  const auto scalar = [&](glm::vec4 BrdfSample::*field, int member) {
    return lanes_of::fromFloat<T>([&](size_t j) { return &(s[j]->*field)[member]; });
  };
  const auto vec = [&](glm::vec4 BrdfSample::*field) {
    return ref::Vec3<T>{scalar(field, 0), scalar(field, 1), scalar(field, 2)};
  };
  in.sample = s[0];
  in.N = vec(&BrdfSample::N);
  in.V = vec(&BrdfSample::V);
  in.L = vec(&BrdfSample::L);
  in.P = vec(&BrdfSample::P);
  in.mat.metalness = scalar(&BrdfSample::material, 0);
  in.mat.ambient_occlusion = scalar(&BrdfSample::material, 1);
  in.mat.opacity = scalar(&BrdfSample::material, 2);
  in.mat.roughness = scalar(&BrdfSample::color_roughness, 3);
  in.mat.emissive = ref::splat(T(0.0));
  in.mat.color = vec(&BrdfSample::color_roughness);
  in.light.position = vec(&BrdfSample::light_position_range);
  in.light.color = vec(&BrdfSample::light_color_intensity);
  in.light.intensity = scalar(&BrdfSample::light_color_intensity, 3);
  in.light.range = scalar(&BrdfSample::light_position_range, 3);
}

// The GPU's intermediates from records record[j] (their rows' slots), on the exact N, V, L; H
// carries the bound of the exact H, `exact_H`.
template <class T>
GpuIntermediatesOf<T> gpuIntermediatesOf(const glm::vec4* const* record, IntermediateSlots slots,
                                         const TermInputsOf<T>& in, const ref::Vec3<T>& exact_H) {
  const auto value = [&](int first, int k) {
    return lanes_of::fromFloat<T>([&](size_t j) { return &record[j][first + k / 4][k % 4]; });
  };
  const auto vec = [&](int first, int k) {
    return ref::Vec3<T>{value(first, k), value(first, k + 1), value(first, k + 2)};
  };
  GpuIntermediatesOf<T> g;
  g.sv.N = in.N;
  g.sv.V = in.V;
  g.sv.L = in.L;
  g.sv.NoL = value(slots.vectors, 0);
  g.sv.NoV = value(slots.vectors, 1);
  g.sv.NoH = value(slots.vectors, 2);
  g.sv.LoH = value(slots.vectors, 3);
  // The GPU's H is one evaluation of normalize(V + L); a lobe that forms its own is another, within
  // the bound of the exact H: H carries that bound (its distance to the exact H and the exact H's
  // own), so that a form reading dot(V, H) for LoH is bounded where H is ill-conditioned.
  g.sv.H = vec(slots.vectors, 4);
  for (int k = 0; k < 3; ++k) {
    using std::abs;
    T& h = g.sv.H[k];
    const T& e = exact_H[k];
    h = T::withBound(h.value, e.bound + abs(h.value - e.value));
  }
  g.sv.R = vec(slots.vectors, 7);
  g.f0 = vec(slots.f0, 0);
  g.distance = value(slots.light, 0);
  g.attenuation = value(slots.light, 1);
  g.light_in = vec(slots.light, 2);
  return g;
}

// The inputs of configurations `s[j]` with GPU records `record[j]`, j < T::kLanes (termInputs of
// check/brdf_terms.h for one); `shared`, where given, keeps the exact scene vectors formed here.
template <class T>
TermInputsOf<T> termInputsOf(const BrdfSample* const* s, const glm::vec4* const* record,
                             IntermediateSlots slots, const ref::BrdfModel& model,
                             SharedTerms<T>* shared = nullptr) {
  TermInputsOf<T> in;
  sampleInputsOf(s, in);
  in.model = &model;
  in.shared = shared;
  const ref::SceneVectors<T> exact = ref::computeSceneVectors(in.N, in.V, in.L, model);
  if (shared) shared->exact_sv = exact;
  in.gpu = gpuIntermediatesOf(record, slots, in, exact.H);
  return in;
}

// The rows' references, in check/brdf_terms.cpp's order; each row's comment is there.
namespace rows {

template <class T>
void store3(T* out, const ref::Vec3<T>& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

// `f()`, or the value `shared` holds of it (and then holds), where the evaluation shares.
template <class T, class V, class F>
V sharedOr(const TermInputsOf<T>& in, std::optional<V> SharedTerms<T>::*shared, F f) {
  if (!in.shared) return f();
  std::optional<V>& kept = in.shared->*shared;
  if (!kept) kept = f();
  return *kept;
}

template <class T>
void computeSceneVectors(const TermInputsOf<T>& in, const T*, T* r) {
  const auto sv = sharedOr(in, &SharedTerms<T>::exact_sv,
                           [&] { return ref::computeSceneVectors(in.N, in.V, in.L, *in.model); });
  r[0] = sv.NoL;
  r[1] = sv.NoV;
  r[2] = sv.NoH;
  r[3] = sv.LoH;
  store3(r + 4, sv.H);
  store3(r + 7, sv.R);
}
template <class T>
void computeF0(const TermInputsOf<T>& in, const T*, T* r) {
  store3(r, ref::computeF0(in.mat, *in.model));
}
template <class T>
void computeDiffuseColor(const TermInputsOf<T>& in, const T*, T* r) {
  store3(r, ref::computeDiffuseColor(in.mat));
}
template <class T>
T distribution(const TermInputsOf<T>& in) {
  return sharedOr(in, &SharedTerms<T>::D,
                  [&] { return ref::D_GGX(in.gpu.sv.NoH, in.mat.roughness, *in.model); });
}
template <class T>
T geometry(const TermInputsOf<T>& in) {
  return sharedOr(in, &SharedTerms<T>::G, [&] {
    return ref::G_Smith(in.gpu.sv.NoV, in.gpu.sv.NoL, in.mat.roughness, *in.model);
  });
}
template <class T>
T visibility(const TermInputsOf<T>& in) {
  return sharedOr(in, &SharedTerms<T>::V, [&] {
    return ref::V_Smith(in.gpu.sv.NoV, in.gpu.sv.NoL, in.mat.roughness, *in.model);
  });
}

template <class T>
void D_GGX(const TermInputsOf<T>& in, const T*, T* r) {
  r[0] = distribution(in);
}
template <class T>
void G_Smith(const TermInputsOf<T>& in, const T*, T* r) {
  r[0] = geometry(in);
}
template <class T>
void V_Smith(const TermInputsOf<T>& in, const T*, T* r) {
  r[0] = visibility(in);
}
template <class T>
void F_Schlick(const TermInputsOf<T>& in, const T*, T* r) {
  store3(r, ref::F_Model(in.gpu.sv.LoH, in.gpu.f0, *in.model));
}
// own[3]: the GPU's f90, the Schlick term's input.
template <class T>
void F_SchlickF90(const TermInputsOf<T>& in, const T* own, T* r) {
  store3(r, ref::F_Schlick(in.gpu.sv.LoH, in.gpu.f0, own[3]));
  r[3] = ref::clamp(ref::dot(in.gpu.f0, ref::splat(T(50.0) * T(0.33))), T(0.0), T(1.0));
}
template <class T>
ref::Vec3<T> specularLobe(const TermInputsOf<T>& in) {
  return sharedOr(in, &SharedTerms<T>::specular, [&] {
    return ref::specularLobe(
        in.gpu.sv, in.mat, *in.model, distribution(in), [&] { return visibility(in); },
        [&] { return geometry(in); });
  });
}
template <class T>
ref::Vec3<T> diffuseLobe(const TermInputsOf<T>& in) {
  return sharedOr(in, &SharedTerms<T>::diffuse,
                  [&] { return ref::diffuseBRDF(in.gpu.sv, in.mat, *in.model); });
}

template <class T>
void specularBRDF(const TermInputsOf<T>& in, const T*, T* r) {
  store3(r, specularLobe(in));
}
template <class T>
void diffuseBRDF(const TermInputsOf<T>& in, const T*, T* r) {
  store3(r, diffuseLobe(in));
}
template <class T>
void pointLightAttenuation(const TermInputsOf<T>& in, const T*, T* r) {
  r[0] = ref::length(in.light.position - in.P);
  r[1] = ref::pointLightAttenuation(in.gpu.distance, in.light.range, *in.model);
  store3(r + 2, in.light.color * (in.light.intensity * in.gpu.attenuation));
}
template <class T>
void computeDirect(const TermInputsOf<T>& in, const T*, T* r) {
  store3(r, ref::computeDirect(diffuseLobe(in), specularLobe(in), in.gpu.sv, in.gpu.light_in));
}
template <class T>
void shadePointLight(const TermInputsOf<T>& in, const T*, T* r) {
  store3(r, ref::shadePointLight(in.P, in.N, in.V, in.mat, in.light, *in.model));
}

}  // namespace rows

template <class T>
using RowReference = void (*)(const TermInputsOf<T>& in, const T* own, T* values);

// The reference of the row named `row` (BrdfTerm::name); null for a name that is no row.
template <class T>
RowReference<T> rowReference(std::string_view row) {
  static constexpr std::pair<std::string_view, RowReference<T>> kRows[] = {
      {"computeSceneVectors", &rows::computeSceneVectors<T>},
      {"computeF0", &rows::computeF0<T>},
      {"computeDiffuseColor", &rows::computeDiffuseColor<T>},
      {"D_GGX", &rows::D_GGX<T>},
      {"G_Smith", &rows::G_Smith<T>},
      {"V_Smith", &rows::V_Smith<T>},
      {"F_Schlick", &rows::F_Schlick<T>},
      {"F_Schlick(f90)", &rows::F_SchlickF90<T>},
      {"specularBRDF", &rows::specularBRDF<T>},
      {"diffuseBRDF", &rows::diffuseBRDF<T>},
      {"pointLightAttenuation", &rows::pointLightAttenuation<T>},
      {"computeDirect", &rows::computeDirect<T>},
      {"shadePointLight", &rows::shadePointLight<T>},
  };
  for (const auto& [name, f] : kRows)
    if (name == row) return f;
  return nullptr;
}

}  // namespace pbrcheck::check
