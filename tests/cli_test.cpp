// `pbrcheck validate` and `pbrcheck devices` as a user runs them: exit codes 0 (pass), 1 (a check
// fails), 2 (usage or input error), the messages, and the files written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "check/brdf_stage.h"
#include "check/brdf_terms.h"
#include "check/sweep.h"
#include "io/files.h"
#include "support/fixtures.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;

const std::string kData = std::string(PBRCHECK_SOURCE_DIR) + "/tests/data/";
const std::string kFast = " --count 20000 --no-ibl --no-frame";

class Cli : public test::TempDirTest {
 protected:
  size_t filesIn() const {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
};

TEST_F(Cli, ValidatePassesAndPrintsTheTable) {
  const auto r = runPbrcheck("validate" + kFast);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("GPU: "), std::string::npos);
  for (const char* row : {"computeSceneVectors", "D_GGX ", "G_Smith ", "F_Schlick ", "specularBRDF",
                          "diffuseBRDF", "shadePointLight"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row;
  EXPECT_NE(r.out.find("Worst value of each row"), std::string::npos);
  EXPECT_NE(r.out.find("validate: PASS"), std::string::npos);
}

TEST_F(Cli, JsonResultIsWrittenWhole) {
  const auto r = runPbrcheck("validate" + kFast + " --json " + path("result.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::readResult(path("result.json"));
  EXPECT_TRUE(doc.pass());
  ASSERT_EQ(doc.stages.size(), 1u) << "--no-ibl --no-frame: the BRDF stage alone";
  const auto& brdf = doc.stages[0];
  EXPECT_EQ(brdf.id, "brdf");
  EXPECT_EQ(brdf.rows.size(), check::brdfTerms().size() + 1);
  EXPECT_EQ(brdf.parameters["sweep"]["count"].get<int>(), 20000);
  EXPECT_FALSE(doc.provenance.gpu.renderer.empty());
  EXPECT_FALSE(doc.provenance.invocation.command.empty());
  EXPECT_TRUE(brdf.images.empty()) << "--json writes no images";
  EXPECT_EQ(filesIn(), 1u) << "no temporary file left behind";
}

// Without --no-frame, validate also checks a whole frame pixel by pixel and reports it.
TEST_F(Cli, ValidateChecksAWholeFrame) {
  const auto r = runPbrcheck("validate --count 20000 --no-ibl --json " + path("result.json"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("== Frame =="), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frame "), std::string::npos) << r.out;
  const auto doc = test::readResult(path("result.json"));
  const check::StageResult* frame = doc.stage("frame");
  ASSERT_NE(frame, nullptr);
  EXPECT_TRUE(frame->pass());
  EXPECT_EQ(frame->rows.size(), 8u);
  EXPECT_EQ(frame->parameters["pixels"].get<int>(), 192 * 108);
}

TEST_F(Cli, MutantsAreAllCaught) {
  const auto r = runPbrcheck("validate --mutants" + kFast);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string n =
      std::to_string(check::loadMutants(check::shippedMutantsFile()).mutants.size());
  EXPECT_NE(r.out.find("Mutation score: " + n + "/"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(n + "/" + n + " mutants caught"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("SURVIVED"), std::string::npos);
}

TEST_F(Cli, UserShaderAgainstItsClaimedModelPassesAndAgainstAnotherFails) {
  const std::string brdf = " --brdf " + kData + "brdf/filament_style.glsl";
  EXPECT_EQ(
      runPbrcheck("validate" + kFast + brdf + " --geometry smith-ggx-height-correlated").exit_code,
      0);
  const auto r = runPbrcheck("validate" + kFast + brdf);
  EXPECT_EQ(r.exit_code, 1) << "a check that fails exits with 1";
  EXPECT_NE(r.out.find("FAIL"), std::string::npos);
}

TEST_F(Cli, ShaderThatDoesNotCompileNamesFileAndLine) {
  const auto r =
      runPbrcheck("validate --brdf " + kData + "brdf/syntax_error.glsl --json " + path("r.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("syntax_error.glsl:3:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("r.json"))) << "no result file for a failed run";
}

TEST_F(Cli, MissingEntryPointIsNamed) {
  const auto r = runPbrcheck("validate --brdf " + kData + "brdf/missing_entry_points.glsl");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing entry points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("float G_Smith(float NoV, float NoL, float roughness)"), std::string::npos);
  EXPECT_EQ(r.err.find("D_GGX"), std::string::npos) << "D_GGX is defined";
}

TEST_F(Cli, BadSweepFileNamesPathAndProblemAndWritesNothing) {
  std::ofstream(path("sweep.json")) << R"({"count": 100, "roughness": {"max": 2}})";
  const auto r =
      runPbrcheck("validate --sweep " + path("sweep.json") + " --json " + path("r.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sweep.json: /roughness/max: value 2 is out of range [0, 1]"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("r.json")));
  EXPECT_EQ(runPbrcheck("validate --sweep " + path("absent.json")).exit_code, 2);
}

TEST_F(Cli, PrintedSweepIsAValidSweepFile) {
  const auto r = runPbrcheck("validate --print-sweep");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NO_THROW(check::parseSweep(r.out, "printed"));
}

// --light names the falloff the shader claims; the result records it in the stage's parameters.
TEST_F(Cli, LightFalloffIsAModelOptionRecordedWithTheResult) {
  const auto r = runPbrcheck("validate" + kFast + " --light khr-range --light-floor 0 --json " +
                             path("result.json"));
  EXPECT_EQ(r.exit_code, 1) << "the shipped shader's falloff is the windowed one";
  EXPECT_NE(r.out.find("light khr-range (d^2 floor 0)"), std::string::npos) << r.out;
  const auto doc = test::readResult(path("result.json"));
  const check::StageResult* brdf = doc.stage("brdf");
  ASSERT_NE(brdf, nullptr);
  EXPECT_FALSE(brdf->row("pointLightAttenuation")->pass());
  EXPECT_EQ(brdf->parameters["model"]["light"], "khr-range") << brdf->parameters.dump();
  const auto bad = runPbrcheck("validate --light quadratic");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--light quadratic: unknown falloff"), std::string::npos) << bad.err;
}

TEST_F(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runPbrcheck("validate --no-such-option").exit_code, 2);
  EXPECT_EQ(runPbrcheck("").exit_code, 2);
  EXPECT_EQ(runPbrcheck("validate --geometry cubic").exit_code, 2);
  EXPECT_EQ(
      runPbrcheck("validate --brdf " + kData + "brdf/filament_style.glsl --mutants").exit_code, 2);
  EXPECT_EQ(runPbrcheck("validate --json /nonexistent-folder/r.json").exit_code, 2);
}

TEST_F(Cli, NoEglGivesOneClearLine) {
  const auto r = runPbrcheck("validate", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("EGL"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(Cli, OpenGlOlderThanNeededGivesOneClearLine) {
  const auto r = runPbrcheck("validate", "MESA_GL_VERSION_OVERRIDE=3.3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("OpenGL 4.5 core is needed"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(Cli, UnknownGpuDeviceIsAnInputError) {
  const auto r = runPbrcheck("validate --gpu-device 99");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no EGL device 99"), std::string::npos) << r.err;
}

TEST_F(Cli, DevicesAreListed) {
  const auto r = runPbrcheck("devices");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("0: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("surfaceless"), std::string::npos) << r.out;
}

// The progress bar (cli/progress.h) draws on a terminal only: piped, stderr has none of it;
// PBRCHECK_PROGRESS=1 draws it through the pipe too, on stderr, and --quiet silences it still.
TEST_F(Cli, ProgressBarOnlyOnATerminalOrWhenForced) {
  const auto piped = runPbrcheck("validate" + kFast, "env -u PBRCHECK_PROGRESS");
  EXPECT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err.find('\r'), std::string::npos) << piped.err;
  const auto forced = runPbrcheck("validate" + kFast, "PBRCHECK_PROGRESS=1");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("\rBRDF sweep ["), std::string::npos) << forced.err;
  EXPECT_NE(forced.err.find("100% 20000/20000"), std::string::npos) << forced.err;
  EXPECT_EQ(forced.out.find('\r'), std::string::npos) << "the bar stays off stdout";
  const auto quiet = runPbrcheck("validate --quiet" + kFast, "PBRCHECK_PROGRESS=1");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find('\r'), std::string::npos) << quiet.err;
}

}  // namespace
}  // namespace pbrcheck

namespace pbrcheck {
namespace {

// A shader that returns NaN only where the model is undefined (its half vector unguarded, NaN at
// V = -L) gets a robustness warning with exit 0, and fails the run under --strict; the terms pass.
TEST_F(Cli, ANanWhereTheModelIsUndefinedIsARobustnessWarningUnlessStrict) {
  std::string glsl = readTextFile(std::string(PBRCHECK_SOURCE_DIR) + "/brdf/brdf.glsl");
  const std::string guarded = "sv.H = dot(h, h) > 1e-12 ? normalize(h) : N;";
  ASSERT_NE(glsl.find(guarded), std::string::npos);
  glsl.replace(glsl.find(guarded), guarded.size(), "sv.H = normalize(h);");
  std::ofstream(path("unguarded.glsl")) << glsl;
  const std::string cmd = "validate --brdf " + path("unguarded.glsl") + " --no-ibl --count 20000";
  const auto warned = runPbrcheck(cmd + " --json " + path("r.json"));
  EXPECT_EQ(warned.exit_code, 0) << warned.out << warned.err;
  EXPECT_NE(warned.out.find("Warning: robustness:"), std::string::npos) << warned.out;
  const auto doc = test::readResult(path("r.json"));
  const check::Row* robustness = doc.stage("brdf")->row("robustness");
  ASSERT_NE(robustness, nullptr);
  EXPECT_TRUE(robustness->warning());
  EXPECT_GT(robustness->stats.gpu_nan, 0);
  EXPECT_NE(robustness->inputs.find("half vector undefined"), std::string::npos);
  for (const auto& row : doc.stage("brdf")->rows)
    if (!row.robustness) {
      EXPECT_TRUE(row.stats.pass()) << row.name();
    }
  const auto strict = runPbrcheck(cmd + " --strict");
  EXPECT_EQ(strict.exit_code, 1) << strict.out;
}

// PBRCHECK_REFERENCE_ISA chooses how the reference is evaluated (docs/VALIDATE.md): the scalar
// one gives the verdict the default does, and a name that is none is an input error that names it,
// before any output.
TEST(CliReference, TheIsaCanBeChosenAndAWrongOneIsAnInputError) {
  const auto scalar = runPbrcheck("validate" + kFast, "PBRCHECK_REFERENCE_ISA=scalar");
  EXPECT_EQ(scalar.exit_code, 0) << scalar.err;
  const auto bad = runPbrcheck("validate" + kFast, "PBRCHECK_REFERENCE_ISA=sse9");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("PBRCHECK_REFERENCE_ISA=sse9"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.out, "");
}

}  // namespace
}  // namespace pbrcheck
