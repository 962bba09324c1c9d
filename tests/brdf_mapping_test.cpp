// The mapping file of `validate --brdf-map` (check/brdf_mapping.h), without a GPU: the glue
// renames the contract's names the user's file uses and calls them by their new names, defines
// every entry point of the contract, keeps the compiler's lines those of the user's file and of
// the mapping's entries, leaves a mutant to the user's text; and every bad mapping is an
// InputError that names the mapping file.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "check/brdf_mapping.h"
#include "check/brdf_terms.h"
#include "check/mutant.h"
#include "gpu/shader_library.h"
#include "gpu/shader_source.h"
#include "io/error.h"
#include "io/files.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(PBRCHECK_SOURCE_DIR) / "tests/data/brdf";
const fs::path kMap = kData / "gltf_style.json";

BrdfUnderTest gltfStyle() {
  const BrdfMapping m = loadBrdfMapping(kMap);
  return mappedBrdf(m, withMappedModel({}, m.model));
}

const gpu::SourcePart* part(const std::vector<gpu::SourcePart>& parts, const std::string& name) {
  for (const auto& p : parts)
    if (p.display_name == name) return &p;
  return nullptr;
}

gpu::ShaderSource assembled(const BrdfUnderTest& brdf) {
  gpu::IncludeOptions options;
  options.include_dirs = {gpu::shaderRoot()};
  return gpu::loadShaderSourceText(brdf, options);
}

// Where the compiler places each line of an assembled source: (file, line), by its #line
// directives.
std::pair<std::string, int> placeOf(const gpu::ShaderSource& s, const std::string& needle) {
  std::istringstream in(s.text);
  static const std::regex directive(R"(^#line (\d+) (\d+)$)");
  std::string line;
  int file = 0, number = 1;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, directive)) {
      number = std::stoi(m[1]) % 1'000'000;  // the string's number carried in the line
      file = std::stoi(m[2]);
      continue;
    }
    if (line.find(needle) != std::string::npos)
      return {s.files.at(static_cast<size_t>(file)), number};
    ++number;
  }
  return {"", 0};
}

int lineInFile(const fs::path& file, const std::string& needle) {
  std::istringstream in(readTextFile(file));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return 0;
}

TEST(BrdfMapping, GlueRenamesTheUsersContractNamesAndCallsThemByTheirNewNames) {
  const BrdfMapping m = loadBrdfMapping(kMap);
  EXPECT_EQ(m.renamed, (std::set<std::string>{"D_GGX", "F_Schlick"}))
      << "the contract's names the file uses, and no other (V_GGX is none)";
  const BrdfUnderTest b = gltfStyle();
  EXPECT_EQ(b.text, readTextFile(kData / "gltf_style.glsl")) << "the user's file, unchanged";
  EXPECT_EQ(b.display_name, (kData / "gltf_style.glsl").string());
  ASSERT_EQ(b.before.size(), 1u);
  EXPECT_NE(b.before[0].text.find("#define D_GGX pbrcheck_user_D_GGX\n"), std::string::npos);
  EXPECT_NE(b.before[0].text.find("#define F_Schlick pbrcheck_user_F_Schlick\n"),
            std::string::npos);
  const std::string map = kMap.string() + ": /functions/";
  ASSERT_NE(part(b.after, map + "D"), nullptr);
  EXPECT_EQ(part(b.after, map + "D")->text, "  return pbrcheck_user_D_GGX(NoH, alpha);\n");
  EXPECT_EQ(part(b.after, map + "F")->text,
            "  return pbrcheck_user_F_Schlick(f0, vec3(f90), VoH);\n");
  EXPECT_EQ(part(b.after, map + "V")->text, "  return V_GGX(NoL, NoV, alpha);\n");
  EXPECT_NE(b.after.front().text.find("#undef D_GGX\n"), std::string::npos);
}

TEST(BrdfMapping, SubstitutionRenamesWholeNamesThatAreNoMembers) {
  EXPECT_EQ(substituteRenamed("D_GGX(NoH, s.D_GGX) + D_GGXs * D_GGX (x)", {"D_GGX"}),
            "pbrcheck_user_D_GGX(NoH, s.D_GGX) + D_GGXs * pbrcheck_user_D_GGX (x)");
  EXPECT_EQ(substituteRenamed("1e-4 + F_Schlick(f0, 1.0)", {"F_Schlick"}),
            "1e-4 + pbrcheck_user_F_Schlick(f0, 1.0)");
}

TEST(BrdfMapping, GlueDefinesEveryEntryPointAndTheVisibilityRowWhereTheTableHasIt) {
  const std::string text = assembled(gltfStyle()).text;
  EXPECT_TRUE(missingEntryPoints(text).empty());
  const BrdfTermLayout layout = brdfTermLayout(text);
  bool table_has_v = false;
  for (const auto& t : brdfTerms()) table_has_v = table_has_v || t.name == "V_Smith";
  EXPECT_EQ(layout.index("V_Smith") >= 0, table_has_v) << "\"V\" mapped: V_Smith is defined";
  EXPECT_LT(layout.index("F_Schlick(f90)"), 0)
      << "the user's F_Schlick(vec3, vec3, float) is no contract overload";
}

// The shipped file, mapped onto itself: its F_Schlick(float, vec3, float), the optional row's own
// form, is renamed with the rest and forwarded under its name, so that the row is still checked.
TEST(BrdfMapping, ContractFormOverloadsOfTheUsersFileAreForwarded) {
  const fs::path map = fs::temp_directory_path() / "pbrcheck_mapping_forward.json";
  std::ofstream(map) << R"j({"shader": ")j" << (gpu::shaderRoot() / "brdf/brdf.glsl").string()
                     << R"j(", "functions": {"D": "D_GGX(NoH, roughness)",
                     "G": "G_Smith(NoV, NoL, roughness)", "F": "F_Schlick(LoH, f0)"}})j";
  const BrdfMapping m = loadBrdfMapping(map);
  fs::remove(map);
  const std::string text = assembled(mappedBrdf(m, {})).text;
  EXPECT_TRUE(missingEntryPoints(text).empty());
  EXPECT_NE(text.find("vec3 F_Schlick(float LoH, vec3 f0, float f90) {\n"
                      "  return pbrcheck_user_F_Schlick(LoH, f0, f90);"),
            std::string::npos);
  EXPECT_GE(brdfTermLayout(text).index("F_Schlick(f90)"), 0);
}

TEST(BrdfMapping, CompilerLinesAreThoseOfTheUsersFileAndOfTheMappingsEntries) {
  const BrdfUnderTest b = gltfStyle();
  const gpu::ShaderSource s = assembled(b);
  const std::string shader = (kData / "gltf_style.glsl").string();
  for (const char* line : {"float D_GGX(float NdotH", "return sum > 0.0", "float window ="})
    EXPECT_EQ(placeOf(s, line), std::make_pair(shader, lineInFile(shader, line))) << line;
  EXPECT_EQ(placeOf(s, "pbrcheck_user_D_GGX(NoH, alpha)"),
            std::make_pair(kMap.string() + ": /functions/D", 1));
  EXPECT_EQ(placeOf(s, "rangeAttenuation(range, distance)"),
            std::make_pair(kMap.string() + ": /functions/attenuation", 1));
  // A compiler's "string:line" is reported as the mapping file and entry.
  size_t d = 0;
  while (s.files[d] != kMap.string() + ": /functions/D") ++d;
  EXPECT_EQ(gpu::mapCompilerLog(std::to_string(d) + ":1(10): error: no matching function", s.files),
            kMap.string() + ": /functions/D:1:10: error: no matching function\n");
  EXPECT_EQ(
      gpu::mapCompilerLog("0:" + std::to_string(d * 1'000'000 + 1) + "(10): error: x", s.files),
      kMap.string() + ": /functions/D:1:10: error: x\n")
      << "Mesa reports some errors with string 0: the line names the entry";
}

TEST(BrdfMapping, AMutantChangesTheUsersTextAndKeepsTheGlue) {
  const BrdfUnderTest b = gltfStyle();
  const BrdfUnderTest m = applyMutant(b, {"half", "", "0.5 / sum", "0.25 / sum", "", "gross"});
  EXPECT_NE(m.text.find("0.25 / sum"), std::string::npos);
  EXPECT_EQ(m.before.size(), b.before.size());
  EXPECT_EQ(m.after.size(), b.after.size());
  EXPECT_THROW(applyMutant(b, {"glue", "", "pbrcheck_user_D_GGX", "x", "", "gross"}), InputError)
      << "a mutant's text is looked for in the user's file only";
}

TEST(BrdfMapping, TheMappingsModelSetsOnlyTheFieldsItNames) {
  const BrdfMapping m = loadBrdfMapping(kMap);
  const ref::BrdfModel model = withMappedModel({}, m.model);
  EXPECT_EQ(model.geometry, ref::GeometryModel::kSmithGgxHeightCorrelated);
  EXPECT_EQ(model.falloff, ref::LightFalloff::kKhrRange);
  EXPECT_EQ(model.light_distance_floor, 0.0);
  EXPECT_EQ(model.diffuse, ref::DiffuseModel::kLambert);
  EXPECT_EQ(model.min_roughness, ref::BrdfModel{}.min_roughness);
  const nlohmann::json j = toJson(m);
  EXPECT_EQ(j["file"], kMap.string());
  EXPECT_EQ(j["functions"]["D"], "D_GGX(NoH, alpha)");
  EXPECT_EQ(j["model"]["light"], "khr-range");
}

TEST(BrdfMapping, ApproximationsAreReadWithTheirMeasureAndRecordedInTheResult) {
  const std::string text = R"j({"shader": ")j" + (kData / "gltf_style.glsl").string() +
                           R"j(", "functions": {"D": "D_GGX(NoH, alpha)", )j"
                           R"j("V": "V_GGX(NoL, NoV, alpha)", "F": "F_Schlick(f0, vec3(f90), VoH)"},
      "approximations": {"F": {"max_error": 0.004, "about": "exp2 fit"},
                         "V": {"max_relative_error": 0.3}}})j";
  const BrdfMapping m = parseBrdfMapping(text, "map.json");
  ASSERT_EQ(m.approximations.size(), 2u);
  // In the order of approximableTerms(), whatever the file's order.
  EXPECT_EQ(m.approximations[0].term, "F");
  EXPECT_FALSE(m.approximations[0].relative);
  EXPECT_EQ(m.approximations[0].threshold, 0.004);
  EXPECT_EQ(m.approximations[0].about, "exp2 fit");
  EXPECT_EQ(m.approximations[1].term, "V");
  EXPECT_TRUE(m.approximations[1].relative);
  EXPECT_EQ(rowsOf(m.approximations[1]), (std::vector<std::string>{"V_Smith", "G_Smith"}));
  EXPECT_EQ(toJson(m)["approximations"]["V"]["max_relative_error"], 0.3);
}

// Every bad mapping: an InputError whose message starts with the mapping file and says `what`.
class BadMapping : public test::TempDirTest {
 protected:
  void expectError(const std::string& json, const std::string& what) {
    const std::string file = path("map.json");
    std::ofstream(file) << json;
    try {
      loadBrdfMapping(file);
      ADD_FAILURE() << "no error for " << json;
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(file + ":", 0), 0u) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  }
  std::string mapping(const std::string& functions, const std::string& extra = "") {
    return R"j({"shader": ")j" + (kData / "gltf_style.glsl").string() + R"j(", "functions": {)j" +
           functions + "}" + extra + "}";
  }
  const std::string dvf_ = R"j("D": "D_GGX(NoH, alpha)", "V": "V_GGX(NoL, NoV, alpha)", )j"
                           R"j("F": "F_Schlick(f0, vec3(f90), VoH)")j";
};

TEST_F(BadMapping, BadJsonNamesTheFileLineAndColumn) {
  expectError("{\"shader\": ", "JSON syntax error");
}

TEST_F(BadMapping, UnknownKeysAreNamed) {
  expectError(mapping(dvf_, R"j(, "shaders": "x.glsl")j"), "/shaders: unknown key");
  expectError(mapping(dvf_ + R"j(, "Fresnel": "x")j"), "/functions/Fresnel: unknown key");
  expectError(mapping(dvf_, R"j(, "model": {"roughness": 0.1})j"), "/model/roughness: unknown key");
  expectError(mapping(dvf_ + R"j(, "scene_vectors": {"X": "N"})j"),
              "/functions/scene_vectors/X: unknown key");
}

TEST_F(BadMapping, RequiredEntriesAreNamed) {
  expectError(mapping(R"j("V": "V_GGX(NoL, NoV, alpha)", "F": "F_Schlick(f0, vec3(f90), VoH)")j"),
              "/functions: missing key \"D\"");
  expectError(mapping(R"j("D": "D_GGX(NoH, alpha)", "V": "V_GGX(NoL, NoV, alpha)")j"),
              "/functions: missing key \"F\"");
  expectError(mapping(R"j("D": "D_GGX(NoH, alpha)", "F": "F_Schlick(f0, vec3(f90), VoH)")j"),
              "missing key \"G\" or \"V\"");
  expectError(mapping(dvf_ + R"j(, "G": "1.0")j"), "not both");
  expectError(R"j({"functions": {}})j", "/: missing key \"shader\"");
}

TEST_F(BadMapping, AMissingShaderIsNamedWithTheMapping) {
  expectError(R"j({"shader": "no_such_shader.glsl", "functions": {}})j",
              "/shader: " + path("no_such_shader.glsl") + ": cannot read");
}

TEST_F(BadMapping, BadModelValuesAreNamed) {
  expectError(mapping(dvf_, R"j(, "model": {"geometry": "cubic"})j"),
              "/model/geometry: unknown value \"cubic\"");
  expectError(mapping(dvf_, R"j(, "model": {"min_roughness": 2})j"),
              "/model/min_roughness: value 2");
  expectError(mapping(dvf_, R"j(, "model": {"diffuse": "disney"})j"),
              "/model/diffuse: unknown value \"disney\" (one of lambert, "
              "lambert-fresnel-weighted, burley, burley-alpha)");
}

TEST_F(BadMapping, BadApproximationsAreNamed) {
  expectError(mapping(dvf_, R"j(, "approximations": {"H": {"max_error": 1}})j"),
              "/approximations/H: unknown key");
  expectError(mapping(dvf_, R"j(, "approximations": {"F": {"max_error": 1, )j"
                            R"j("max_relative_error": 1}})j"),
              "/approximations/F: give one of \"max_error\"");
  expectError(mapping(dvf_, R"j(, "approximations": {"F": {"about": "x"}})j"),
              "/approximations/F: give one of");
  expectError(mapping(dvf_, R"j(, "approximations": {"F": {"max_error": -1}})j"),
              "/approximations/F/max_error: value -1");
}

TEST_F(BadMapping, AnExpressionMayUseItsVariablesAndTheShadersNamesOnly) {
  expectError(mapping(R"j("D": "D_GGX(NoL, alpha)", "V": "V_GGX(NoL, NoV, alpha)", )j"
                      R"j("F": "F_Schlick(f0, vec3(f90), VoH)")j"),
              "/functions/D: unknown name \"NoL\": the expression may use NoH, roughness");
  expectError(mapping(dvf_ + R"j(, "attenuation": "1.0 / d")j"), "/functions/attenuation");
  expectError(mapping(dvf_ + R"j(, "f0": "vec3(0.04); discard")j"), "one GLSL expression");
  expectError(mapping(dvf_ + R"j(, "f0": " ")j"), "empty");
  expectError(mapping(dvf_ + R"j(, "f0": 0.04)j"), "/functions/f0: expected a string");
}

}  // namespace
}  // namespace pbrcheck::check
