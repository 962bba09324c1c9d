// `pbrcheck validate --brdf-map` end to end: an unmodified file in the glTF viewers' style passes
// the model its mapping claims and fails, in the geometry rows alone, a model it does not
// implement; explicit model options override the mapping's; the result records the mapping;
// mutants apply to the user's file; compile errors name the user's file and line, or the mapping
// file and entry.
#include <gtest/gtest.h>

#include <fstream>

#include "check/brdf_terms.h"
#include "support/fixtures.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;

const std::string kData = std::string(PBRCHECK_SOURCE_DIR) + "/tests/data/brdf/";
const std::string kMap = kData + "gltf_style.json";
const std::string kFast = " --no-ibl --count 100000";

bool tableHas(const std::string& row) {
  for (const auto& t : check::brdfTerms())
    if (t.name == row) return true;
  return false;
}

class BrdfMapCli : public test::TempDirTest {
 protected:
  // A mapping in the test's folder onto `shader`, with `d` as its "D".
  std::string writeMapping(const std::string& shader, const std::string& d) {
    const std::string file = path("map.json");
    std::ofstream(file) << R"j({"shader": ")j" << shader << R"j(", "model": {"geometry":
        "smith-ggx-height-correlated", "light": "khr-range", "light_floor": 0}, "functions": {
        "f0": "specularColor(color, metalness)", "D": ")j"
                        << d << R"j(", "V": "V_GGX(NoL, NoV, alpha)",
        "F": "F_Schlick(f0, vec3(f90), VoH)", "attenuation": "rangeAttenuation(range, distance)"}})j";
    return file;
  }
};

TEST_F(BrdfMapCli, AGltfStyleFilePassesTheModelItsMappingClaims) {
  const auto r = runPbrcheck("validate --brdf-map " + kMap + kFast + " --json " + path("r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("BRDF under test: " + kData + "gltf_style.glsl, mapped by " + kMap),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("geometry smith-ggx-height-correlated, diffuse lambert, light khr-range "
                       "(d^2 floor 0)"),
            std::string::npos)
      << r.out;
  const auto doc = test::readResult(path("r.json"));
  const check::StageResult* brdf = doc.stage("brdf");
  ASSERT_NE(brdf, nullptr);
  EXPECT_EQ(doc.stages.size(), 1u) << "no frame stage: it draws with the shipped shaders";
  const auto& map = brdf->parameters["brdf_map"];
  EXPECT_EQ(map["file"], kMap) << brdf->parameters.dump();
  EXPECT_EQ(map["shader"], kData + "gltf_style.glsl");
  EXPECT_EQ(map["functions"]["V"], "V_GGX(NoL, NoV, alpha)");
  EXPECT_EQ(map["model"]["light"], "khr-range");
  EXPECT_EQ(brdf->parameters["brdf"], kData + "gltf_style.glsl");
  EXPECT_EQ(brdf->row("V_Smith") != nullptr, tableHas("V_Smith"))
      << "checked where the table has it";
  EXPECT_EQ(brdf->row("F_Schlick(f90)"), nullptr);
}

// Explicit --geometry overrides the mapping's: against Smith-Schlick the geometry rows fail, and
// only the rows that G enters.
TEST_F(BrdfMapCli, FailsInTheGeometryRowsAgainstAModelItDoesNotImplement) {
  const auto r = runPbrcheck("validate --brdf-map " + kMap + kFast +
                             " --geometry smith-schlick-direct --json " + path("r.json"));
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("geometry smith-schlick-direct"), std::string::npos) << r.out;
  const check::StageResult brdf = *test::readResult(path("r.json")).stage("brdf");
  for (const char* row : {"G_Smith", "specularBRDF", "computeDirect", "shadePointLight"})
    EXPECT_FALSE(brdf.row(row)->stats.pass()) << row;
  if (tableHas("V_Smith")) {
    EXPECT_FALSE(brdf.row("V_Smith")->stats.pass());
  }
  for (const char* row : {"computeSceneVectors", "computeF0", "computeDiffuseColor", "D_GGX",
                          "F_Schlick", "diffuseBRDF", "pointLightAttenuation"})
    EXPECT_TRUE(brdf.row(row)->stats.pass()) << row;
}

// An unmapped "diffuse" is the model's: under --diffuse burley and burley-alpha the glue's own
// Burley lobe (check/brdf_glue.cpp) passes the reference's (reference/burley.h), and the model is
// recorded.
TEST_F(BrdfMapCli, TheUnmappedDiffuseIsTheModelsBurleyLobe) {
  for (const char* model : {"burley", "burley-alpha"}) {
    const auto r = runPbrcheck("validate --brdf-map " + kMap + kFast + " --diffuse " + model +
                               " --json " + path("r.json"));
    ASSERT_EQ(r.exit_code, 0) << model << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find(std::string("diffuse ") + model + ","), std::string::npos) << r.out;
    const check::StageResult brdf = *test::readResult(path("r.json")).stage("brdf");
    EXPECT_EQ(brdf.parameters["model"]["diffuse"], model);
    EXPECT_TRUE(brdf.row("diffuseBRDF")->pass()) << model;
  }
}

TEST_F(BrdfMapCli, AnUnknownDiffuseModelListsTheChoices) {
  const auto r = runPbrcheck("validate --brdf-map " + kMap + kFast + " --diffuse disney");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lambert, lambert-fresnel-weighted, burley, burley-alpha"),
            std::string::npos)
      << r.err;
}

TEST_F(BrdfMapCli, MutantsApplyToTheUsersFile) {
  std::ofstream(path("mutants.json")) << R"j({"file": "gltf_style.glsl", "mutants": [
      {"id": "visibility-quarter", "description": "0.25 for 0.5", "find": "0.5 / sum",
       "replace": "0.25 / sum"},
      {"id": "fresnel-pow4", "description": "pow 4", "find": "pow(m, 5.0)",
       "replace": "pow(m, 4.0)"}]})j";
  const auto r = runPbrcheck("validate --brdf-map " + kMap + " --no-ibl --count 20000" +
                             " --mutants-file " + path("mutants.json"));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Mutation score: 2/2 caught"), std::string::npos) << r.out;
  const auto own = runPbrcheck("validate --brdf-map " + kMap + " --no-ibl --mutants");
  EXPECT_EQ(own.exit_code, 2);
  EXPECT_NE(own.err.find("give mutants of your own with --mutants-file"), std::string::npos)
      << own.err;
}

TEST_F(BrdfMapCli, AnErrorInAnExpressionNamesTheMappingFileAndTheEntry) {
  const auto r = runPbrcheck("validate --brdf-map " +
                             writeMapping(kData + "gltf_style.glsl", "D_GGX(NoH)") + kFast);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(path("map.json") + ": /functions/D:1:"), std::string::npos) << r.err;
  const auto unknown = runPbrcheck(
      "validate --brdf-map " + writeMapping(kData + "gltf_style.glsl", "D_GGX(NoH, a)") + kFast);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find(path("map.json") + ": /functions/D: unknown name \"a\""),
            std::string::npos)
      << unknown.err;
}

TEST_F(BrdfMapCli, AnErrorInTheUsersFileNamesItsLine) {
  std::ifstream in(kData + "gltf_style.glsl");
  std::ofstream out(path("broken.glsl"));
  std::string line;
  int broken = 0;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find("float lightTerm") != std::string::npos) {
      line = "  float lightTerm = noSuchFunction(NdotV);";
      broken = n;
    }
    out << line << "\n";
  }
  out.close();
  ASSERT_GT(broken, 0);
  const auto r = runPbrcheck("validate --brdf-map " +
                             writeMapping(path("broken.glsl"), "D_GGX(NoH, alpha)") + kFast);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(path("broken.glsl") + ":" + std::to_string(broken) + ":"), std::string::npos)
      << r.err;
}

TEST_F(BrdfMapCli, BrdfAndBrdfMapExcludeEachOther) {
  const auto r =
      runPbrcheck("validate --brdf " + kData + "filament_style.glsl --brdf-map " + kMap + kFast);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pbrcheck
