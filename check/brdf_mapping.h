// `pbrcheck validate --brdf-map FILE`: a mapping file says which of a user's unchanged GLSL
// functions computes which quantity of the BRDF contract, and pbrcheck generates the contract's
// entry points around the user's file (the glue). The format, field by field, and the traps of
// the contract are in docs/BRING_YOUR_OWN_SHADER.md, "Validate a shader as it is written".
//
// The BRDF under test is then the user's text as it is (so that a mutant's find/replace applies to
// it, and the compiler's lines in it are its own), with the glue around it as source parts
// (gpu::SourcePart): before it, `#define X pbrcheck_user_X` for every contract name the file uses;
// after it, the #undefs and the contract's structs and entry points, each mapped expression a
// source string of its own, so that a compile error in one names the mapping file and the entry.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "check/approximations.h"
#include "check/brdf_check.h"
#include "io/json_reader.h"
#include "reference/brdf_model.h"

namespace pbrcheck::check {

// The model fields the mapping's "model" sets; the CLI's options override each.
struct MappedModel {
  std::optional<ref::GeometryModel> geometry;
  std::optional<ref::DiffuseModel> diffuse;
  std::optional<ref::LightFalloff> falloff;
  std::optional<ref::GrazingReflectance> f90;
  std::optional<double> light_floor, min_roughness, min_NoV;
  std::optional<bool> light_cutoff;
};

struct BrdfMapping {
  std::filesystem::path file;    // the mapping file, as given
  std::filesystem::path shader;  // the user's file: the mapping's folder / "shader"
  std::string shader_text;       // unchanged
  MappedModel model;
  // Entry ("D", "V", "attenuation", ...) -> GLSL expression, as written.
  std::map<std::string, std::string> functions;
  // "scene_vectors": member ("H", "NoL", ...) -> expression; absent members are pbrcheck's.
  std::map<std::string, std::string> scene_vectors;
  // The contract names the user's file (its includes resolved) uses: the glue renames them.
  std::set<std::string> renamed;
  // The optional rows' prototypes that the user's file defines in the contract's own form (as
  // the term table finds them): the glue forwards each to the renamed function.
  std::vector<std::string> contract_overloads;
  // "approximations": terms the shader computes with a known approximation of the model, each
  // measured against it with its threshold instead of checked for equivalence.
  std::vector<Approximation> approximations;
  nlohmann::json json;  // the mapping as read, recorded in the result
};

// An entry of "functions": the contract function it defines and the variables its expression may
// use (the glue declares them; cosines and vectors are those of the contract's SceneVectors).
struct MappingEntry {
  std::string key;       // "D"
  std::string contract;  // "float D_GGX(float NoH, float roughness)"
  std::vector<std::string> variables;
};
const std::vector<MappingEntry>& mappingEntries();
// The members of "scene_vectors", in the order the glue computes them; each member's expression
// may use N, V, L and the members before it.
const std::vector<std::string>& sceneVectorMembers();

// Strict parse of a mapping file and of the shader it names; InputError naming the mapping file
// and the problem: bad JSON, an unknown key, a missing or surplus entry, a bad model value, an
// expression that uses a name neither its variables nor the shader define, a shader that cannot
// be read.
BrdfMapping loadBrdfMapping(const std::filesystem::path& file);
BrdfMapping parseBrdfMapping(const std::string& text, const std::filesystem::path& file);

// `base` with the mapping's model fields set.
ref::BrdfModel withMappedModel(ref::BrdfModel base, const MappedModel& model);

// The user's file with the glue around it for `model` (the guards the glue's own definitions
// apply). Its display name is the shader's path, as compile errors and the watchdog name it.
BrdfUnderTest mappedBrdf(const BrdfMapping& mapping, const ref::BrdfModel& model);

// An expression as the glue compiles it: the renamed contract names substituted.
std::string substituteRenamed(const std::string& expression, const std::set<std::string>& renamed);

// The prefix of a renamed contract name: D_GGX -> pbrcheck_user_D_GGX.
inline constexpr const char* kRenamePrefix = "pbrcheck_user_";

// The stage parameter "brdf_map": the mapping file, the shader and the entries as written.
nlohmann::json toJson(const BrdfMapping& mapping);

// A mapping's "approximations" (and a BRDF stage's parameters, which record them): strict, each
// term with exactly one of max_error and max_relative_error, in approximableTerms() order.
std::vector<Approximation> parseApproximations(const JsonReader& approximations);

}  // namespace pbrcheck::check
