// Reading a BRDF mapping file (check/brdf_mapping.h): the JSON, the shader it names, and the names
// each expression uses. The glue itself is generated in check/brdf_glue.cpp.
#include "check/brdf_mapping.h"

#include <cctype>
#include <regex>

#include "check/brdf_terms.h"
#include "gpu/shader_library.h"
#include "io/error.h"
#include "io/files.h"
#include "io/json_reader.h"

namespace pbrcheck::check {
namespace {

using Names = std::vector<std::string>;

// An identifier of a GLSL expression: where it is, whether it is called (a function or a
// constructor) and whether it follows a '.' (a member or a swizzle, no name of its own).
struct Identifier {
  size_t pos = 0, size = 0;
  bool call = false, member = false;
};

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// A number literal from `i`: digits, '.', suffixes, and a sign only after an exponent's e.
size_t skipNumber(const std::string& e, size_t i) {
  const size_t start = i;
  while (i < e.size() &&
         (identChar(e[i]) || e[i] == '.' ||
          ((e[i] == '+' || e[i] == '-') && i > start && (e[i - 1] == 'e' || e[i - 1] == 'E'))))
    ++i;
  return i;
}

std::vector<Identifier> identifiersOf(const std::string& e) {
  std::vector<Identifier> out;
  for (size_t i = 0; i < e.size();) {
    const bool digit = std::isdigit(static_cast<unsigned char>(e[i])) != 0;
    if (digit ||
        (e[i] == '.' && i + 1 < e.size() && std::isdigit(static_cast<unsigned char>(e[i + 1])))) {
      i = skipNumber(e, i);
    } else if (identStart(e[i])) {
      size_t j = i;
      while (j < e.size() && identChar(e[j])) ++j;
      size_t next = j, before = i;
      while (next < e.size() && space(e[next])) ++next;
      while (before > 0 && space(e[before - 1])) --before;
      out.push_back(
          {i, j - i, next < e.size() && e[next] == '(', before > 0 && e[before - 1] == '.'});
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

// `text` without its comments (line and block), each replaced by a space.
std::string stripComments(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
      out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i + 2);
      if (i == std::string::npos) break;
      out += ' ';
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::set<std::string> namesIn(const std::string& code) {
  std::set<std::string> names;
  for (const auto& id : identifiersOf(code)) names.insert(code.substr(id.pos, id.size));
  return names;
}

// The contract's names: its structs, and every function of the term table (V_Smith included, an
// optional row that the glue defines where "V" is mapped).
std::set<std::string> contractNames() {
  std::set<std::string> names = {"SceneVectors", "MatProps", "PointLight", "V_Smith"};
  static const std::regex head(R"(^\w+\s+(\w+)\s*\()");
  for (const auto& t : brdfTerms()) {
    std::smatch m;
    if (std::regex_search(t.entry.prototype, m, head)) names.insert(m[1].str());
  }
  return names;
}

std::string join(const Names& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// One expression: a single GLSL expression whose every name not called nor a member is one of
// `variables` or a name of the shader (a constant or a macro of its own).
std::string expressionAt(const JsonReader& r, const Names& variables,
                         const std::set<std::string>& shader_names, const std::string& shader) {
  const std::string e = r.string();
  if (e.find_first_not_of(" \t") == std::string::npos) r.fail("the expression is empty");
  if (const auto p = e.find_first_of(";{}#\n\r"); p != std::string::npos)
    r.fail(std::string("one GLSL expression expected: it may not hold '") + e[p] + "'");
  for (const auto& id : identifiersOf(e)) {
    const std::string name = e.substr(id.pos, id.size);
    if (id.call || id.member || name == "true" || name == "false") continue;
    bool known = shader_names.count(name) > 0;
    for (const auto& v : variables) known = known || v == name;
    if (!known)
      r.fail("unknown name \"" + name + "\": the expression may use " + join(variables) +
             ", and the names " + shader + " defines");
  }
  return e;
}

template <class E>
std::optional<E> modelChoice(const std::optional<JsonReader>& r,
                             std::optional<E> (*parse)(std::string_view), const char* choices) {
  if (!r) return std::nullopt;
  const auto e = parse(r->string());
  if (!e) r->fail("unknown value \"" + r->string() + "\" (one of " + choices + ")");
  return e;
}

std::optional<double> modelNumber(const std::optional<JsonReader>& r) {
  if (!r) return std::nullopt;
  return r->number(0.0, 1.0);
}

MappedModel parseModel(const JsonReader& r) {
  r.requireObject({"geometry", "diffuse", "light", "f90", "light_floor", "light_cutoff",
                   "min_roughness", "min_nov"});
  MappedModel m;
  m.geometry = modelChoice(r.optional("geometry"), ref::parseGeometryModel,
                           "smith-schlick-direct, smith-schlick-ibl, smith-ggx-height-correlated");
  m.diffuse = modelChoice(r.optional("diffuse"), ref::parseDiffuseModel,
                          "lambert, lambert-fresnel-weighted, burley, burley-alpha");
  m.falloff = modelChoice(r.optional("light"), ref::parseLightFalloff,
                          "windowed, inverse-square, khr-range, directional");
  m.f90 = modelChoice(r.optional("f90"), ref::parseGrazingReflectance, "one, filament, unreal");
  m.light_floor = modelNumber(r.optional("light_floor"));
  if (const auto c = r.optional("light_cutoff")) m.light_cutoff = c->boolean();
  m.min_roughness = modelNumber(r.optional("min_roughness"));
  m.min_NoV = modelNumber(r.optional("min_nov"));
  return m;
}

// "scene_vectors": an object of member expressions, each over N, V, L and the members before it.
void parseSceneVectors(const JsonReader& r, const std::set<std::string>& names, BrdfMapping& m) {
  r.requireObject({"H", "R", "NoL", "NoV", "NoH", "LoH"});
  Names variables = {"N", "V", "L"};
  for (const auto& member : sceneVectorMembers()) {
    if (const auto e = r.optional(member.c_str()))
      m.scene_vectors[member] = expressionAt(*e, variables, names, m.shader.string());
    variables.push_back(member);
  }
}

void parseFunctions(const JsonReader& r, const std::set<std::string>& names, BrdfMapping& m) {
  r.requireObject({"scene_vectors", "f0", "diffuse_color", "D", "G", "V", "F", "specular",
                   "diffuse", "attenuation"});
  r["D"];  // required: "missing key" where absent
  r["F"];
  if (r.has("G") == r.has("V"))
    r.fail(r.has("G") ? "give one of \"G\" (G itself) and \"V\" (the visibility G / (4 NoL NoV)), "
                        "not both"
                      : "missing key \"G\" or \"V\" (G itself, or the visibility G / (4 NoL NoV))");
  if (const auto sv = r.optional("scene_vectors")) parseSceneVectors(*sv, names, m);
  for (const auto& entry : mappingEntries())
    if (const auto e = r.optional(entry.key.c_str()))
      m.functions[entry.key] = expressionAt(*e, entry.variables, names, m.shader.string());
}

}  // namespace

// "approximations": {"F": {"max_error": 4e-3, "about": "..."}, ...}, each term mapped (or the
// shipped form's), with exactly one of max_error and max_relative_error.
std::vector<Approximation> parseApproximations(const JsonReader& r) {
  r.requireObject({"D", "G", "V", "F", "specular", "diffuse", "attenuation"});
  std::vector<Approximation> out;
  for (const auto& term : approximableTerms()) {
    const auto e = r.optional(term.c_str());
    if (!e) continue;
    e->requireObject({"max_error", "max_relative_error", "about"});
    if (e->has("max_error") == e->has("max_relative_error"))
      e->fail(
          "give one of \"max_error\" (|shader - model|) and \"max_relative_error\" "
          "(|shader - model| / |model|)");
    Approximation a;
    a.term = term;
    a.relative = e->has("max_relative_error");
    a.threshold = (*e)[a.relative ? "max_relative_error" : "max_error"].number(0.0, 1e30);
    if (const auto about = e->optional("about")) a.about = about->string();
    out.push_back(std::move(a));
  }
  return out;
}

namespace {

// The shader named by "shader", relative to the mapping's folder, and the names it uses (its
// includes resolved as the kernel resolves them).
std::set<std::string> readShader(const JsonReader& r, BrdfMapping& m) {
  const std::filesystem::path given = r.string();
  if (given.empty()) r.fail("expected the path of a GLSL file");
  m.shader = given.is_absolute() ? given : (m.file.parent_path() / given).lexically_normal();
  try {
    m.shader_text = readTextFile(m.shader);
  } catch (const InputError& e) {
    r.fail(e.what());
  }
  gpu::IncludeOptions options;
  options.include_dirs = {gpu::shaderRoot()};
  const std::string resolved =
      gpu::loadShaderSourceText(m.shader.string(), m.shader_text,
                                std::filesystem::absolute(m.shader).parent_path(), options)
          .text;
  const std::string code = stripComments(resolved);
  const std::set<std::string> used = namesIn(code);
  for (const auto& name : contractNames())
    if (used.count(name)) m.renamed.insert(name);
  for (const auto& t : brdfTerms())
    if (t.optional && std::regex_search(code, std::regex(t.entry.pattern)))
      m.contract_overloads.push_back(t.entry.prototype);
  return used;
}

}  // namespace

const std::vector<MappingEntry>& mappingEntries() {
  static const Names material = {"color", "metalness"};
  static const Names smith = {"NoV", "NoL", "roughness", "alpha", "alpha2", "N", "V", "L"};
  static const Names brdf = {"N",     "V",      "L",   "H",     "NoL",          "NoV",
                             "NoH",   "LoH",    "VoH", "color", "metalness",    "roughness",
                             "alpha", "alpha2", "f0",  "f90",   "diffuse_color"};
  static const std::vector<MappingEntry> entries = {
      {"f0", "vec3 computeF0(MatProps mat)", material},
      {"diffuse_color", "vec3 computeDiffuseColor(MatProps mat)", material},
      {"D",
       "float D_GGX(float NoH, float roughness)",
       {"NoH", "roughness", "alpha", "alpha2", "N", "H"}},
      {"G", "float G_Smith(float NoV, float NoL, float roughness)", smith},
      {"V", "float V_Smith(float NoV, float NoL, float roughness)", smith},
      {"F", "vec3 F_Schlick(float LoH, vec3 f0)", {"LoH", "VoH", "f0", "f90"}},
      {"specular", "vec3 specularBRDF(SceneVectors sv, MatProps mat)", brdf},
      {"diffuse", "vec3 diffuseBRDF(SceneVectors sv, MatProps mat)", brdf},
      {"attenuation",
       "float pointLightAttenuation(float distance, float range)",
       {"distance", "range"}}};
  return entries;
}

const std::vector<std::string>& sceneVectorMembers() {
  static const Names members = {"H", "R", "NoL", "NoV", "NoH", "LoH"};
  return members;
}

BrdfMapping parseBrdfMapping(const std::string& text, const std::filesystem::path& file) {
  BrdfMapping m;
  m.file = file;
  m.json = parseJson(text, file.string());
  const JsonReader r(m.json, file.string());
  r.requireObject({"shader", "model", "functions", "approximations"});
  const std::set<std::string> names = readShader(r["shader"], m);
  if (const auto model = r.optional("model")) m.model = parseModel(*model);
  parseFunctions(r["functions"], names, m);
  if (const auto a = r.optional("approximations")) m.approximations = parseApproximations(*a);
  return m;
}

BrdfMapping loadBrdfMapping(const std::filesystem::path& file) {
  return parseBrdfMapping(readTextFile(file), file);
}

ref::BrdfModel withMappedModel(ref::BrdfModel base, const MappedModel& m) {
  if (m.geometry) base.geometry = *m.geometry;
  if (m.diffuse) base.diffuse = *m.diffuse;
  if (m.falloff) base.falloff = *m.falloff;
  if (m.f90) base.f90 = *m.f90;
  if (m.light_floor) base.light_distance_floor = *m.light_floor;
  if (m.light_cutoff) base.light_cutoff = *m.light_cutoff;
  if (m.min_roughness) base.min_roughness = *m.min_roughness;
  if (m.min_NoV) base.min_NoV = *m.min_NoV;
  return base;
}

std::string substituteRenamed(const std::string& e, const std::set<std::string>& renamed) {
  std::string out;
  size_t done = 0;
  for (const auto& id : identifiersOf(e)) {
    if (id.member || !renamed.count(e.substr(id.pos, id.size))) continue;
    out += e.substr(done, id.pos - done) + kRenamePrefix;
    done = id.pos;
  }
  return out + e.substr(done);
}

nlohmann::json toJson(const BrdfMapping& m) {
  return {{"file", m.file.string()},
          {"shader", m.shader.string()},
          {"model", m.json.value("model", nlohmann::json::object())},
          {"functions", m.json.at("functions")},
          {"approximations", toJson(m.approximations)}};
}

}  // namespace pbrcheck::check
