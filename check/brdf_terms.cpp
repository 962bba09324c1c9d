#include "check/brdf_terms.h"

#include <cmath>
#include <regex>
#include <stdexcept>

#include "reference/cook_torrance.h"
#include "reference/fresnel.h"
#include "reference/point_light.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;
using ref::Vec3;

void store3(G* out, const Vec3<G>& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

const std::vector<std::string> kRgb = {"r", "g", "b"};

// A function of the contract: its prototype, and the pattern of its definition (return type and
// name; an optional row's pattern also tells its overload by the parameter types).
EntryPoint function(const std::string& prototype) {
  static const std::regex head(R"(^(\w+)\s+(\w+)\s*\()");
  std::smatch m;
  if (!std::regex_search(prototype, m, head)) throw std::logic_error("bad prototype " + prototype);
  return {prototype, "\\b" + m[1].str() + "\\s+" + m[2].str() + "\\s*\\("};
}

std::vector<BrdfTerm> makeTerms() {
  std::vector<BrdfTerm> t;
  t.push_back({"computeSceneVectors",
               {"NoL", "NoV", "NoH", "LoH", "H.x", "H.y", "H.z", "R.x", "R.y", "R.z"},
               function("SceneVectors computeSceneVectors(vec3 N, vec3 V, vec3 L)"),
               false,
               false,
               "o[0] = vec4(t.sv.NoL, t.sv.NoV, t.sv.NoH, t.sv.LoH);\n"
               "o[1] = vec4(t.sv.H, t.sv.R.x);\n"
               "o[2] = vec4(t.sv.R.yz, 0.0, 0.0);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 const auto sv = ref::computeSceneVectors(in.N, in.V, in.L, *in.model);
                 r[0] = sv.NoL;
                 r[1] = sv.NoV;
                 r[2] = sv.NoH;
                 r[3] = sv.LoH;
                 store3(r + 4, sv.H);
                 store3(r + 7, sv.R);
               }});
  t.back().reads = {false, false, false};  // the configuration alone
  t.push_back({"computeF0", kRgb, function("vec3 computeF0(MatProps mat)"), false, false,
               "o[0].xyz = t.f0;", [](const BrdfTermInputs& in, const float*, G* r) {
                 store3(r, ref::computeF0(in.mat, *in.model));
               }});
  t.back().reads = {false, false, false};  // the configuration alone
  t.push_back({"computeDiffuseColor", kRgb, function("vec3 computeDiffuseColor(MatProps mat)"),
               false, false, "o[0].xyz = computeDiffuseColor(t.mat);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 store3(r, ref::computeDiffuseColor(in.mat));
               }});
  t.back().reads = {false, false, false};  // the configuration alone
  t.push_back({"D_GGX",
               {"D"},
               function("float D_GGX(float NoH, float roughness)"),
               false,
               false,
               "o[0].x = D_GGX(t.sv.NoH, t.mat.roughness);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 r[0] = ref::D_GGX(in.gpu.sv.NoH, in.mat.roughness, *in.model);
               }});
  t.back().reads = {true, false, false};
  t.push_back({"G_Smith",
               {"G"},
               function("float G_Smith(float NoV, float NoL, float roughness)"),
               false,
               false,
               "o[0].x = G_Smith(t.sv.NoV, t.sv.NoL, t.mat.roughness);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 r[0] = ref::G_Smith(in.gpu.sv.NoV, in.gpu.sv.NoL, in.mat.roughness, *in.model);
               }});
  t.back().reads = {true, false, false};
  // The visibility V = G / (4 NoL NoV) (Filament's V_SmithGGXCorrelated, Unreal's Vis_*): a row
  // only where the shader under test defines it; the reference is the cancelled form, finite at
  // NoV = 0 (reference/smith.h).
  t.push_back({"V_Smith",
               {"V"},
               function("float V_Smith(float NoV, float NoL, float roughness)"),
               true,
               false,
               "o[0].x = V_Smith(t.sv.NoV, t.sv.NoL, t.mat.roughness);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 r[0] = ref::V_Smith(in.gpu.sv.NoV, in.gpu.sv.NoL, in.mat.roughness, *in.model);
               }});
  t.back().reads = {true, false, false};
  t.push_back({"F_Schlick", kRgb, function("vec3 F_Schlick(float LoH, vec3 f0)"), false, false,
               "o[0].xyz = F_Schlick(t.sv.LoH, t.f0);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 store3(r, ref::F_Model(in.gpu.sv.LoH, in.gpu.f0, *in.model));
               }});
  t.back().reads = {true, true, false};
  // Schlick with a grazing reflectance f90, where f90 is Filament's saturate(dot(f0, 50 * 0.33))
  // (Lagarde & de Rousiers 2014, "Moving Frostbite to PBR", p. 15): a row only where the shader
  // under test defines the overload.
  t.push_back({"F_Schlick(f90)",
               {"r", "g", "b", "f90"},
               {"vec3 F_Schlick(float LoH, vec3 f0, float f90)",
                R"(\bvec3\s+F_Schlick\s*\(\s*float\s+\w+\s*,\s*vec3\s+\w+\s*,\s*float\b)"},
               true,
               false,
               "float f90 = clamp(dot(t.f0, vec3(50.0 * 0.33)), 0.0, 1.0);\n"
               "o[0] = vec4(F_Schlick(t.sv.LoH, t.f0, f90), f90);",
               [](const BrdfTermInputs& in, const float* gpu, G* r) {
                 store3(r, ref::F_Schlick(in.gpu.sv.LoH, in.gpu.f0, G(double(gpu[3]))));
                 r[3] =
                     ref::clamp(ref::dot(in.gpu.f0, ref::splat(G(50.0) * G(0.33))), G(0.0), G(1.0));
               }});
  t.back().reads_own_values = true;  // its f90, the GPU's, is the Schlick term's input
  t.back().reads = {true, true, false};
  // The BRDF terms are compared on their domain, NoL > 0: below the horizon a shader may return
  // anything for f (Filament's D V F form does not vanish there), since only f NoL = 0 is seen,
  // and that the radiance row checks.
  t.push_back({"specularBRDF", kRgb, function("vec3 specularBRDF(SceneVectors sv, MatProps mat)"),
               false, true, "o[0].xyz = specularBRDF(t.sv, t.mat);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 store3(r, ref::specularBRDF(in.gpu.sv, in.mat, *in.model));
               }});
  t.back().reads = {true, false, false};
  t.push_back({"diffuseBRDF", kRgb, function("vec3 diffuseBRDF(SceneVectors sv, MatProps mat)"),
               false, true, "o[0].xyz = diffuseBRDF(t.sv, t.mat);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 store3(r, ref::diffuseBRDF(in.gpu.sv, in.mat, *in.model));
               }});
  t.back().reads = {true, false, false};  // its domain; Burley's lobe
  t.push_back({"pointLightAttenuation",
               {"distance", "attenuation", "light_in.r", "light_in.g", "light_in.b"},
               function("float pointLightAttenuation(float distance, float range)"),
               false,
               false,
               "o[0] = vec4(t.distance, t.attenuation, t.lightIn.rg);\n"
               "o[1].x = t.lightIn.b;",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 r[0] = ref::length(in.light.position - in.P);
                 r[1] = ref::pointLightAttenuation(in.gpu.distance, in.light.range, *in.model);
                 store3(r + 2, in.light.color * (in.light.intensity * in.gpu.attenuation));
               }});
  t.back().reads = {false, false, true};  // its own distance and attenuation
  // computeDirect on the GPU's own scene vectors and incident light: well-conditioned even where
  // the end-to-end radiance is not (a light within float error of the horizon).
  t.push_back({"computeDirect", kRgb,
               function("vec3 computeDirect(SceneVectors sv, MatProps mat, vec3 lightIn)"), false,
               false, "o[0].xyz = computeDirect(t.sv, t.mat, t.lightIn);",
               [](const BrdfTermInputs& in, const float*, G* r) {
                 store3(r, ref::computeDirect(in.gpu.sv, in.mat, in.gpu.light_in, *in.model));
               }});
  t.back().reads = {true, false, true};
  // End to end, from the raw sample.
  t.push_back(
      {"shadePointLight", kRgb,
       function("vec3 shadePointLight(vec3 P, vec3 N, vec3 V, MatProps mat, PointLight light)"),
       false, false, "o[0].xyz = shadePointLight(t.s.P.xyz, t.s.N.xyz, t.s.V.xyz, t.mat, t.light);",
       [](const BrdfTermInputs& in, const float*, G* r) {
         store3(r, ref::shadePointLight(in.P, in.N, in.V, in.mat, in.light, *in.model));
       }});
  t.back().reads = {false, false, false};  // the configuration alone
  return t;
}

std::string stripComments(const std::string& s) {
  static const std::regex comments(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  return std::regex_replace(s, comments, " ");
}

bool defines(const std::string& code, const EntryPoint& e) {
  return std::regex_search(code, std::regex(e.pattern));
}

float component(const glm::vec4* record, int first_slot, int k) {
  return record[first_slot + k / 4][k % 4];
}

// The row `name`'s first slot; the rows the intermediates come from are required.
int requiredSlot(const BrdfTermLayout& layout, const std::string& name) {
  const int k = layout.index(name);
  if (k < 0) throw std::logic_error("the BRDF term table lacks " + name);
  return layout.first_slot[static_cast<size_t>(k)];
}

}  // namespace

const std::vector<BrdfTerm>& brdfTerms() {
  static const std::vector<BrdfTerm> terms = makeTerms();
  return terms;
}

const std::vector<EntryPoint>& brdfEntryPoints() {
  static const std::vector<EntryPoint> entries = [] {
    std::vector<EntryPoint> v = {
        {"struct SceneVectors { vec3 V, L, N, H, R; float NoL, NoV, NoH, LoH; }",
         R"(\bstruct\s+SceneVectors\b)"},
        {"struct MatProps { float ambient_occlusion, opacity, metalness, roughness; vec3 "
         "emissive, color; }",
         R"(\bstruct\s+MatProps\b)"},
        {"struct PointLight { vec3 position, color; float intensity, range; }",
         R"(\bstruct\s+PointLight\b)"}};
    for (const auto& t : brdfTerms())
      if (!t.optional) v.push_back(t.entry);
    return v;
  }();
  return entries;
}

int BrdfTermLayout::index(const std::string& name) const {
  for (size_t k = 0; k < terms.size(); ++k)
    if (terms[k]->name == name) return static_cast<int>(k);
  return -1;
}

BrdfTermLayout brdfTermLayout(const std::string& source) {
  const std::string code = stripComments(source);
  BrdfTermLayout layout;
  for (const auto& t : brdfTerms()) {
    if (t.optional && !defines(code, t.entry)) continue;
    layout.terms.push_back(&t);
    layout.first_slot.push_back(layout.slots);
    layout.slots += t.slots();
  }
  layout.vectors_slot = requiredSlot(layout, "computeSceneVectors");
  layout.f0_slot = requiredSlot(layout, "computeF0");
  layout.light_slot = requiredSlot(layout, "pointLightAttenuation");
  return layout;
}

std::string termStoresGlsl(const BrdfTermLayout& layout) {
  std::string s =
      "// Generated by check/brdf_terms.cpp from its table of terms.\nconst uint TERM_SLOTS = " +
      std::to_string(layout.slots) + "u;\n\nvoid storeTerms(uint i, TermInputs t) {\n";
  for (size_t k = 0; k < layout.terms.size(); ++k) {
    const BrdfTerm& t = *layout.terms[k];
    const std::string n = std::to_string(t.slots());
    std::string body = "    " + t.glsl;
    for (size_t p = body.find('\n'); p != std::string::npos; p = body.find('\n', p + 1))
      body.insert(p + 1, "    ");
    s += "  {  // " + t.name + "\n    vec4 o[" + n + "];\n    for (int k = 0; k < " + n +
         "; ++k) o[k] = vec4(0.0);\n" + body + "\n    for (uint k = 0u; k < " + n +
         "u; ++k) results[i * TERM_SLOTS + " + std::to_string(layout.first_slot[k]) +
         "u + k] = o[k];\n  }\n";
  }
  return s + "}\n";
}

std::vector<std::string> missingEntryPoints(const std::string& source) {
  const std::string code = stripComments(source);
  std::vector<std::string> missing;
  for (const auto& e : brdfEntryPoints())
    if (!defines(code, e)) missing.push_back(e.prototype);
  return missing;
}

BrdfTermInputs termInputs(const BrdfSample& s, const glm::vec4* record,
                          const BrdfTermLayout& layout, const ref::BrdfModel& model) {
  BrdfTermInputs in;
  in.sample = &s;
  in.N = vec3Of<G>(s.N);
  in.V = vec3Of<G>(s.V);
  in.L = vec3Of<G>(s.L);
  in.P = vec3Of<G>(s.P);
  in.mat = materialOf<G>(s);
  in.light = lightOf<G>(s);
  in.model = &model;
  const int sv = layout.vectors_slot;
  auto value = [&](int first, int k) { return G(double(component(record, first, k))); };
  auto vec = [&](int first, int k) {
    return Vec3<G>{value(first, k), value(first, k + 1), value(first, k + 2)};
  };
  GpuIntermediates& g = in.gpu;
  g.sv.N = in.N;
  g.sv.V = in.V;
  g.sv.L = in.L;
  g.sv.NoL = value(sv, 0);
  g.sv.NoV = value(sv, 1);
  g.sv.NoH = value(sv, 2);
  g.sv.LoH = value(sv, 3);
  // The GPU's H is one evaluation of normalize(V + L); a lobe that forms its own is another, within
  // the bound of the exact H: H carries that bound (its distance to the exact H and the exact H's
  // own), so that a form reading dot(V, H) for LoH is bounded where H is ill-conditioned.
  const Vec3<G> exact_H = ref::computeSceneVectors(in.N, in.V, in.L, model).H;
  g.sv.H = vec(sv, 4);
  for (int k = 0; k < 3; ++k) {
    G& h = k == 0 ? g.sv.H.x : (k == 1 ? g.sv.H.y : g.sv.H.z);
    const G& e = k == 0 ? exact_H.x : (k == 1 ? exact_H.y : exact_H.z);
    h = G::withBound(h.value, e.bound + std::abs(h.value - e.value));
  }
  g.sv.R = vec(sv, 7);
  g.f0 = vec(layout.f0_slot, 0);
  const int light = layout.light_slot;
  g.distance = value(light, 0);
  g.attenuation = value(light, 1);
  g.light_in = vec(light, 2);
  return in;
}

}  // namespace pbrcheck::check
