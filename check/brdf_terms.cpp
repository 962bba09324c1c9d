#include "check/brdf_terms.h"

#include <cmath>
#include <regex>
#include <stdexcept>

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;

const std::vector<std::string> kRgb = {"r", "g", "b"};

// A function of the contract: its prototype, and the pattern of its definition (return type and
// name; an optional row's pattern also tells its overload by the parameter types).
EntryPoint function(const std::string& prototype) {
  static const std::regex head(R"(^(\w+)\s+(\w+)\s*\()");
  std::smatch m;
  if (!std::regex_search(prototype, m, head)) throw std::logic_error("bad prototype " + prototype);
  return {prototype, "\\b" + m[1].str() + "\\s+" + m[2].str() + "\\s*\\("};
}

// A row's reference (check/brdf_term_rows.h) for one configuration, its own GPU values as floats.
std::function<void(const BrdfTermInputs&, const float*, G*)> scalarReference(const BrdfTerm& t) {
  const RowReference<G> f = rowReference<G>(t.name);
  if (!f) throw std::logic_error("no reference for the row " + t.name);
  const size_t n = t.components.size();
  return [f, n](const BrdfTermInputs& in, const float* gpu, G* r) {
    G own[16];
    for (size_t k = 0; k < n && gpu; ++k) own[k] = G(double(gpu[k]));
    f(in, own, r);
  };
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
               {}});
  t.back().reads = {false, false, false};  // the configuration alone
  t.push_back({"computeF0",
               kRgb,
               function("vec3 computeF0(MatProps mat)"),
               false,
               false,
               "o[0].xyz = t.f0;",
               {}});
  t.back().reads = {false, false, false};  // the configuration alone
  t.push_back({"computeDiffuseColor",
               kRgb,
               function("vec3 computeDiffuseColor(MatProps mat)"),
               false,
               false,
               "o[0].xyz = computeDiffuseColor(t.mat);",
               {}});
  t.back().reads = {false, false, false};  // the configuration alone
  t.push_back({"D_GGX",
               {"D"},
               function("float D_GGX(float NoH, float roughness)"),
               false,
               false,
               "o[0].x = D_GGX(t.sv.NoH, t.mat.roughness);",
               {}});
  t.back().reads = {true, false, false};
  t.push_back({"G_Smith",
               {"G"},
               function("float G_Smith(float NoV, float NoL, float roughness)"),
               false,
               false,
               "o[0].x = G_Smith(t.sv.NoV, t.sv.NoL, t.mat.roughness);",
               {}});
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
               {}});
  t.back().reads = {true, false, false};
  t.push_back({"F_Schlick",
               kRgb,
               function("vec3 F_Schlick(float LoH, vec3 f0)"),
               false,
               false,
               "o[0].xyz = F_Schlick(t.sv.LoH, t.f0);",
               {}});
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
               {}});
  t.back().reads_own_values = true;  // its f90, the GPU's, is the Schlick term's input
  t.back().reads = {true, true, false};
  // The BRDF terms are compared on their domain, NoL > 0: below the horizon a shader may return
  // anything for f (Filament's D V F form does not vanish there), since only f NoL = 0 is seen,
  // and that the radiance row checks.
  t.push_back({"specularBRDF",
               kRgb,
               function("vec3 specularBRDF(SceneVectors sv, MatProps mat)"),
               false,
               true,
               "o[0].xyz = specularBRDF(t.sv, t.mat);",
               {}});
  t.back().reads = {true, false, false};
  t.push_back({"diffuseBRDF",
               kRgb,
               function("vec3 diffuseBRDF(SceneVectors sv, MatProps mat)"),
               false,
               true,
               "o[0].xyz = diffuseBRDF(t.sv, t.mat);",
               {}});
  t.back().reads = {true, false, false};  // its domain; Burley's lobe
  t.push_back({"pointLightAttenuation",
               {"distance", "attenuation", "light_in.r", "light_in.g", "light_in.b"},
               function("float pointLightAttenuation(float distance, float range)"),
               false,
               false,
               "o[0] = vec4(t.distance, t.attenuation, t.lightIn.rg);\n"
               "o[1].x = t.lightIn.b;",
               {}});
  t.back().reads = {false, false, true};  // its own distance and attenuation
  // computeDirect on the GPU's own scene vectors and incident light: well-conditioned even where
  // the end-to-end radiance is not (a light within float error of the horizon).
  t.push_back({"computeDirect",
               kRgb,
               function("vec3 computeDirect(SceneVectors sv, MatProps mat, vec3 lightIn)"),
               false,
               false,
               "o[0].xyz = computeDirect(t.sv, t.mat, t.lightIn);",
               {}});
  t.back().reads = {true, false, true};
  // End to end, from the raw sample.
  t.push_back(
      {"shadePointLight",
       kRgb,
       function("vec3 shadePointLight(vec3 P, vec3 N, vec3 V, MatProps mat, PointLight light)"),
       false,
       false,
       "o[0].xyz = shadePointLight(t.s.P.xyz, t.s.N.xyz, t.s.V.xyz, t.mat, t.light);",
       {}});
  t.back().reads = {false, false, false};  // the configuration alone
  for (BrdfTerm& term : t) term.reference = scalarReference(term);
  return t;
}

std::string stripComments(const std::string& s) {
  static const std::regex comments(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  return std::regex_replace(s, comments, " ");
}

bool defines(const std::string& code, const EntryPoint& e) {
  return std::regex_search(code, std::regex(e.pattern));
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
  const BrdfSample* samples[] = {&s};
  return termInputsOf<G>(samples, &record, layout.intermediates(), model);
}

}  // namespace pbrcheck::check
