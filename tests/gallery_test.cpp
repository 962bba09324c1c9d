// The gallery of tests/data/brdf/gallery/: BRDF files written in the styles of public shaders
// (glTF Sample Viewer, Filament, LearnOpenGL, three.js, Unreal, Frostbite, Godot, Babylon.js),
// each validated unchanged through its mapping file. Properties: a file passes the model it
// claims, every row including its bias, over 10^6 configurations in two seeds (no false alarm
// from an evaluation order of its own); it fails a model it does not implement in the term that
// differs, and only there among the terms that do not depend on it; and each `_approx` file,
// which keeps its style's published approximation, fails the exact model.
#include <gtest/gtest.h>

#include <fstream>

#include "check/sweep.h"
#include "support/fixtures.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

const std::string kGallery = std::string(PBRCHECK_SOURCE_DIR) + "/tests/data/brdf/gallery/";

struct Style {
  std::string name;
  std::string other_model;  // options of a model the file does not implement
  std::string differs;      // the row that must fail under it
};

const Style kStyles[] = {
    {"gltf_sample_viewer", "--diffuse lambert", "diffuseBRDF"},
    {"filament_engine", "--geometry smith-schlick-direct", "G_Smith"},
    {"learnopengl", "--geometry smith-ggx-height-correlated", "G_Smith"},
    {"threejs_physical", "--light khr-range", "pointLightAttenuation"},
    {"unreal_brdf", "--geometry smith-schlick-direct", "G_Smith"},
    {"frostbite_2014", "--diffuse lambert-fresnel-weighted", "diffuseBRDF"},
    {"godot_forward", "--light-floor 1e-4", "pointLightAttenuation"},
    {"babylon_pbr", "--light windowed", "pointLightAttenuation"},
};

class Gallery : public test::TempDirTest, public ::testing::WithParamInterface<Style> {
 protected:
  std::string sweepWithSeed(uint64_t seed, int64_t count) {
    check::SweepSpec s = check::defaultSweep();
    s.seed = seed;
    s.count = count;
    const std::string file = path("sweep_" + std::to_string(seed) + ".json");
    std::ofstream(file) << check::toJson(s);
    return file;
  }
  check::StageResult validate(const std::string& options, int expected_exit) {
    const std::string json = path("r.json");
    const auto r = test::runPbrcheck("validate --brdf-map " + kGallery + GetParam().name +
                                     ".json --no-ibl --json " + json + " " + options);
    EXPECT_EQ(r.exit_code, expected_exit) << options << "\n" << r.out << r.err;
    const auto doc = test::readResult(json);
    return *doc.stage("brdf");
  }
};

TEST_P(Gallery, PassesTheModelItClaimsOverAMillionConfigurationsInTwoSeeds) {
  for (const uint64_t seed : {uint64_t{20261213}, uint64_t{7}}) {
    const auto brdf = validate("--sweep " + sweepWithSeed(seed, 500'000), 0);
    int64_t values = 0;
    for (const auto& row : brdf.rows) {
      EXPECT_TRUE(row.pass()) << GetParam().name << " seed " << seed << ": " << row.name()
                              << " err/tol " << row.stats.max_bound_ratio << ", bias ratio "
                              << row.stats.bias.ratio << " at " << row.where;
      if (row.name() == "D_GGX") values = row.stats.values;
    }
    EXPECT_GT(values, 490'000) << "D_GGX was checked on (nearly) every configuration";
  }
}

TEST_P(Gallery, FailsAModelItDoesNotImplementInTheTermThatDiffers) {
  const auto brdf = validate("--count 100000 " + GetParam().other_model, 1);
  const check::Row* differs = brdf.row(GetParam().differs);
  ASSERT_NE(differs, nullptr);
  EXPECT_FALSE(differs->pass()) << GetParam().differs << " under " << GetParam().other_model;
  // The terms that take nothing from the one that differs still pass.
  for (const char* own : {"computeSceneVectors", "computeF0", "D_GGX", "F_Schlick"})
    if (std::string(own) != GetParam().differs) {
      const check::Row* r = brdf.row(own);
      ASSERT_NE(r, nullptr) << own;
      EXPECT_TRUE(r->pass()) << own << " under " << GetParam().other_model << " at " << r->where;
    }
}

TEST_P(Gallery, ItsApproximationFailsTheExactModel) {
  const std::string json = path("approx.json");
  const auto r = test::runPbrcheck("validate --brdf-map " + kGallery + GetParam().name +
                                   "_approx.json --no-ibl --count 100000 --json " + json);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const auto doc = test::readResult(json);
  EXPECT_FALSE(doc.stage("brdf")->pass());
}

// Two of the approximations are models pbrcheck can now be told: Filament's f90 derived from f0
// (--f90 filament) and the glTF viewer's directional light (--light directional). Each passes
// under its option, and the same file still fails the exact default.
TEST(GalleryModelOptions, TheF90AndDirectionalVariantsPassTheirOptions) {
  for (const auto& [file, option] :
       {std::pair<std::string, std::string>{"filament_engine_approx", "--f90 filament"},
        {"gltf_sample_viewer_approx", "--light directional"}}) {
    const auto r = test::runPbrcheck("validate --brdf-map " + kGallery + file +
                                     ".json --no-ibl --count 200000 " + option);
    EXPECT_EQ(r.exit_code, 0) << file << " " << option << "\n" << r.out << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Styles, Gallery, ::testing::ValuesIn(kStyles),
                         [](const auto& style) { return style.param.name; });

}  // namespace
}  // namespace pbrcheck
