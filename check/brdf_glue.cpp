// The glue of a mapped BRDF (check/brdf_mapping.h): the contract's structs and entry points
// around a user's unchanged file, each mapped entry `return <expression>;` and every other one
// pbrcheck's standard definition, the shipped brdf/brdf.glsl's form with the model's guards.
#include <cstdio>
#include <regex>
#include <utility>

#include "check/brdf_mapping.h"
#include "check/brdf_terms.h"
#include "reference/burley.h"

namespace pbrcheck::check {
namespace {

// A GLSL float literal that reads back as the float nearest x.
std::string literal(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  std::string s = buf;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

// The glue as it is written: code goes into chunks that share one source string (numbered on,
// so that its lines are those of one generated file); each mapped expression is a source string
// of its own, named after the mapping file and the entry's JSON path.
class GlueWriter {
 public:
  explicit GlueWriter(const BrdfMapping& m)
      : glue_(m.file.string() + " (generated glue)"), map_(m.file.string()), renamed_(m.renamed) {}

  void code(const std::string& text) { chunk_ += text; }
  // `prefix expression suffix` on one line of its own source string.
  void expression(const std::string& path, const std::string& prefix, const std::string& e,
                  const std::string& suffix) {
    flush();
    parts_.push_back({map_ + ": " + path, prefix + substituteRenamed(e, renamed_) + suffix + "\n"});
  }
  // The parts written since the last call.
  std::vector<gpu::SourcePart> take() {
    flush();
    return std::exchange(parts_, {});
  }

 private:
  void flush() {
    if (chunk_.empty()) return;
    parts_.push_back({glue_, chunk_, next_line_});
    for (char c : chunk_) next_line_ += c == '\n';
    chunk_.clear();
  }

  std::string glue_, map_;
  std::set<std::string> renamed_;
  std::string chunk_;
  int next_line_ = 1;
  std::vector<gpu::SourcePart> parts_;
};

const char* kStructs =
    "struct SceneVectors {\n  vec3 V;\n  vec3 L;\n  vec3 N;\n  vec3 H;\n  vec3 R;\n  float NoL;\n"
    "  float NoV;\n  float NoH;\n  float LoH;\n};\n\n"
    "struct MatProps {\n  float ambient_occlusion;\n  float opacity;\n  float metalness;\n"
    "  float roughness;\n  vec3 emissive;\n  vec3 color;\n};\n\n"
    "struct PointLight {\n  vec3 position;\n  vec3 color;\n  float intensity;\n  float "
    "range;\n};\n\n"
    "// The scene vectors of the configuration: where D, G and V read N, H, V and L (the kernel\n"
    "// computes them first; specularBRDF, diffuseBRDF and computeDirect set them from theirs).\n"
    "SceneVectors pbrcheck_sv;\n\n";

const char* kMaterial = "  vec3 color = mat.color;\n  float metalness = mat.metalness;\n";

// roughness (perceptual, clamped), alpha and alpha2 from `perceptual`, in that order.
std::string roughnessLocals(const std::string& perceptual) {
  return "  float roughness = max(" + perceptual + ", pbrcheck_MIN_ROUGHNESS);\n" +
         "  float alpha = roughness * roughness;\n  float alpha2 = alpha * alpha;\n";
}

std::string vectorLocals(const std::string& from, const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += "  vec3 " + n + " = " + from + "." + n + ";\n";
  return s;
}

// The variables of "specular" and "diffuse".
std::string brdfLocals() {
  std::string s = "  pbrcheck_sv = sv;\n" + vectorLocals("sv", {"N", "V", "L", "H"});
  for (const char* c : {"NoL", "NoV", "NoH", "LoH"})
    s += std::string("  float ") + c + " = sv." + c + ";\n";
  return s + "  float VoH = sv.LoH;\n" + kMaterial + roughnessLocals("mat.roughness") +
         "  vec3 f0 = computeF0(mat);\n  float f90 = pbrcheck_f90(f0);\n"
         "  vec3 diffuse_color = computeDiffuseColor(mat);\n";
}

// The variable f90 of the "F", "specular" and "diffuse" entries: the model's (reference/fresnel.h).
std::string grazingReflectance(const ref::BrdfModel& model) {
  std::string s = "float pbrcheck_f90(vec3 f0) {\n";
  if (model.f90 == ref::GrazingReflectance::kFilament)
    return s + "  return clamp(dot(f0, vec3(50.0 * 0.33)), 0.0, 1.0);\n}\n\n";
  if (model.f90 == ref::GrazingReflectance::kUnreal)
    return s + "  return clamp(50.0 * f0.g, 0.0, 1.0);\n}\n\n";
  return s + "  return 1.0;\n}\n\n";
}

std::string constants(const ref::BrdfModel& model) {
  return "const float pbrcheck_PI = 3.14159265358979;\n"
         "const float pbrcheck_MIN_ROUGHNESS = " +
         literal(model.min_roughness) + ";\n" +
         "const float pbrcheck_MIN_NOV = " + literal(model.min_NoV) + ";\n" +
         "const float pbrcheck_MIN_DENOMINATOR = " + literal(model.min_denominator) + ";\n" +
         "const float pbrcheck_DIELECTRIC_F0 = " + literal(model.dielectric_f0) + ";\n" +
         "const float pbrcheck_LIGHT_FLOOR = " + literal(model.light_distance_floor) + ";\n\n" +
         grazingReflectance(model);
}

// One entry point: `head`, `locals`, then the mapped expression of `key` or `standard`.
void entryPoint(GlueWriter& w, const BrdfMapping& m, const std::string& key,
                const std::string& head, const std::string& locals, const std::string& standard) {
  const auto it = m.functions.find(key);
  w.code(head + " {\n" + (it == m.functions.end() ? "" : locals));
  if (it != m.functions.end())
    w.expression("/functions/" + key, "  return ", it->second, ";");
  else
    w.code(standard);
  w.code("}\n\n");
}

void sceneVectors(GlueWriter& w, const BrdfMapping& m) {
  static const std::map<std::string, std::pair<std::string, std::string>> standard = {
      {"H", {"vec3", "dot(V + L, V + L) > 1e-12 ? normalize(V + L) : N"}},
      {"R", {"vec3", "reflect(-V, N)"}},
      {"NoL", {"float", "clamp(dot(N, L), 0.0, 1.0)"}},
      {"NoV", {"float", "clamp(dot(N, V), pbrcheck_MIN_NOV, 1.0)"}},
      {"NoH", {"float", "clamp(dot(N, H), 0.0, 1.0)"}},
      {"LoH", {"float", "clamp(dot(L, H), 0.0, 1.0)"}}};
  w.code("SceneVectors computeSceneVectors(vec3 N, vec3 V, vec3 L) {\n");
  for (const auto& member : sceneVectorMembers()) {
    const auto& [type, expression] = standard.at(member);
    const std::string declaration = "  " + type + " " + member + " = ";
    if (const auto it = m.scene_vectors.find(member); it != m.scene_vectors.end())
      w.expression("/functions/scene_vectors/" + member, declaration, it->second, ";");
    else
      w.code(declaration + expression + ";\n");
  }
  w.code(
      "  pbrcheck_sv = SceneVectors(V, L, N, H, R, NoL, NoV, NoH, LoH);\n  return pbrcheck_sv;\n"
      "}\n\n");
}

void material(GlueWriter& w, const BrdfMapping& m) {
  entryPoint(w, m, "f0", "vec3 computeF0(MatProps mat)", kMaterial,
             "  return mix(vec3(pbrcheck_DIELECTRIC_F0), mat.color, mat.metalness);\n");
  entryPoint(w, m, "diffuse_color", "vec3 computeDiffuseColor(MatProps mat)", kMaterial,
             "  return mat.color * (1.0 - mat.metalness);\n");
}

// D, G (or V and G = 4 NoL NoV V) and F: always mapped.
void terms(GlueWriter& w, const BrdfMapping& m) {
  const std::string smith =
      roughnessLocals("pbrcheck_roughness") + vectorLocals("pbrcheck_sv", {"N", "V", "L"});
  entryPoint(w, m, "D", "float D_GGX(float NoH, float pbrcheck_roughness)",
             roughnessLocals("pbrcheck_roughness") + vectorLocals("pbrcheck_sv", {"N", "H"}), "");
  const std::string args = "(float NoV, float NoL, float pbrcheck_roughness)";
  if (m.functions.count("V")) {
    entryPoint(w, m, "V", "float V_Smith" + args, smith, "");
    w.code("float G_Smith" + args + " {\n" +
           "  return 4.0 * NoL * NoV * V_Smith(NoV, NoL, pbrcheck_roughness);\n}\n\n");
  } else {
    entryPoint(w, m, "G", "float G_Smith" + args, smith, "");
  }
  entryPoint(w, m, "F", "vec3 F_Schlick(float LoH, vec3 f0)",
             "  float VoH = LoH;\n  float f90 = pbrcheck_f90(f0);\n", "");
}

std::string standardSpecular(const BrdfMapping& m) {
  const std::string fd =
      "  vec3 F = F_Schlick(sv.LoH, computeF0(mat));\n  float D = D_GGX(sv.NoH, mat.roughness);\n";
  if (m.functions.count("V"))
    return "  pbrcheck_sv = sv;\n" + fd +
           "  float Vis = V_Smith(sv.NoV, sv.NoL, mat.roughness);\n  return F * (D * Vis);\n";
  return "  pbrcheck_sv = sv;\n" + fd +
         "  float G = G_Smith(sv.NoV, sv.NoL, mat.roughness);\n"
         "  return F * (D * G) / max(4.0 * sv.NoL * sv.NoV, pbrcheck_MIN_DENOMINATOR);\n";
}

// Burley 2012 §5.3, in the reference's order of operations (reference/burley.h): r the clamped
// perceptual roughness, or alpha = r^2 for burley-alpha.
std::string burleyDiffuse(const ref::BrdfModel& model) {
  std::string s = "  float r = max(mat.roughness, pbrcheck_MIN_ROUGHNESS);\n";
  if (model.diffuse == ref::DiffuseModel::kBurleyAlpha) s += "  r = r * r;\n";
  return s +
         "  float fd90 = 0.5 + 2.0 * r * sv.LoH * sv.LoH;\n"
         "  float light_scatter = 1.0 + (fd90 - 1.0) * pow(1.0 - sv.NoL, 5.0);\n"
         "  float view_scatter = 1.0 + (fd90 - 1.0) * pow(1.0 - sv.NoV, 5.0);\n"
         "  return computeDiffuseColor(mat) / pbrcheck_PI * (light_scatter * view_scatter);\n";
}

std::string standardDiffuse(const ref::BrdfModel& model) {
  if (ref::isBurley(model.diffuse)) return burleyDiffuse(model);
  if (model.diffuse == ref::DiffuseModel::kLambertFresnelWeighted)
    return "  pbrcheck_sv = sv;\n  return computeDiffuseColor(mat) *\n"
           "         (vec3(1.0) - F_Schlick(sv.LoH, computeF0(mat))) / pbrcheck_PI;\n";
  return "  return computeDiffuseColor(mat) / pbrcheck_PI;\n";
}

// The falloff of the model, in the reference's order of operations (reference/point_light.h).
std::string standardAttenuation(const ref::BrdfModel& model) {
  if (model.falloff == ref::LightFalloff::kDirectional) return "  return 1.0;\n";
  std::string s = model.light_cutoff ? "  if (distance >= range) return 0.0;\n" : "";
  s += "  float d2 = max(distance * distance, pbrcheck_LIGHT_FLOOR);\n";
  if (model.falloff == ref::LightFalloff::kInverseSquare) return s + "  return 1.0 / d2;\n";
  s += "  float x = distance / range;\n  float x2 = x * x;\n"
       "  float window = clamp(1.0 - x2 * x2, 0.0, 1.0);\n";
  if (model.falloff == ref::LightFalloff::kKhrRange) return s + "  return window / d2;\n";
  return s + "  return window * window / d2;\n";
}

const char* kComposition =
    "vec3 computeDirect(SceneVectors sv, MatProps mat, vec3 lightIn) {\n"
    "  pbrcheck_sv = sv;\n"
    "  vec3 f = diffuseBRDF(sv, mat) + specularBRDF(sv, mat);\n"
    "  return f * lightIn * sv.NoL;\n}\n\n"
    "vec3 shadePointLight(vec3 P, vec3 N, vec3 V, MatProps mat, PointLight light) {\n"
    "  vec3 toLight = light.position - P;\n"
    "  float distance = length(toLight);\n"
    "  SceneVectors sv = computeSceneVectors(N, V, toLight / distance);\n"
    "  vec3 lightIn = light.color * (light.intensity * pointLightAttenuation(distance, "
    "light.range));\n"
    "  return computeDirect(sv, mat, lightIn);\n}\n";

// An optional row's function that the user's file defines in the contract's own form (the
// overload F_Schlick(float, vec3, float)): renamed with the rest, so forwarded under its name,
// where the term table finds it.
void forwardedOverloads(GlueWriter& w, const BrdfMapping& m) {
  static const std::regex head(R"(^(\w+)\s+(\w+)\s*\((.*)\)$)");
  static const std::regex param(R"((\w+)\s*(,|$))");
  for (const auto& prototype : m.contract_overloads) {
    std::smatch h;
    if (!std::regex_match(prototype, h, head)) continue;
    if (h[2] == "V_Smith" && m.functions.count("V")) continue;  // the glue's own
    std::string args;
    const std::string list = h[3];
    for (auto it = std::sregex_iterator(list.begin(), list.end(), param);
         it != std::sregex_iterator(); ++it)
      args += (args.empty() ? "" : ", ") + (*it)[1].str();
    w.code(prototype + " {\n  return " + kRenamePrefix + h[2].str() + "(" + args + ");\n}\n\n");
  }
}

std::string prologue(const BrdfMapping& m) {
  std::string s = "// Generated by pbrcheck from " + m.file.string() +
                  " (check/brdf_glue.cpp): the contract's names that " + m.shader.string() +
                  " uses are renamed, so that the contract's entry points can stand beside them.\n";
  for (const auto& n : m.renamed) s += "#define " + n + " " + kRenamePrefix + n + "\n";
  return s;
}

}  // namespace

BrdfUnderTest mappedBrdf(const BrdfMapping& m, const ref::BrdfModel& model) {
  GlueWriter w(m);
  // Guarded as brdf/brdf.glsl is: the frame's shaders include it through two files.
  w.code("#ifndef PBRCHECK_BRDF_GLSL\n#define PBRCHECK_BRDF_GLSL\n" + prologue(m));
  BrdfUnderTest b{m.shader.string(),
                  m.shader_text,
                  std::filesystem::absolute(m.shader).parent_path(),
                  w.take(),
                  {}};
  std::string undefs;
  for (const auto& n : m.renamed) undefs += "#undef " + n + "\n";
  w.code(undefs + "\n" + constants(model) + kStructs);
  sceneVectors(w, m);
  material(w, m);
  terms(w, m);
  forwardedOverloads(w, m);
  entryPoint(w, m, "specular", "vec3 specularBRDF(SceneVectors sv, MatProps mat)", brdfLocals(),
             standardSpecular(m));
  entryPoint(w, m, "diffuse", "vec3 diffuseBRDF(SceneVectors sv, MatProps mat)", brdfLocals(),
             standardDiffuse(model));
  entryPoint(w, m, "attenuation", "float pointLightAttenuation(float distance, float range)", "",
             standardAttenuation(model));
  w.code(std::string(kComposition) + "\n#endif  // PBRCHECK_BRDF_GLSL\n");
  b.after = w.take();
  return b;
}

}  // namespace pbrcheck::check
