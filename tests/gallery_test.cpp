// The gallery of tests/data/brdf/gallery/: BRDF files written in the styles of public shaders
// (glTF Sample Viewer, Filament, LearnOpenGL, three.js, Unreal, Frostbite, Godot, Babylon.js),
// each validated unchanged through its mapping file. Properties: a file passes the model it
// claims, every row including its bias, over 10^6 configurations in two seeds (no false alarm
// from an evaluation order of its own); it fails a model it does not implement in the term that
// differs, and only there among the terms that do not depend on it. Each `_approx` file, the
// style as it ships, passes with what it changes told to pbrcheck (a model option, or a declared
// approximation measured against the exact model), and fails the exact model without it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <iterator>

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

// The `_approx` files: each style as it ships, with what it changes from the exact model told
// to pbrcheck, as a model option in its mapping or as a declared approximation.
struct Variant {
  std::string name;
  std::string exact_model;  // options that undo the mapping's model options ("" where none)
  std::vector<std::string> approximated;  // the rows its declared approximations measure, in order
  friend void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }
};

const Variant kVariants[] = {
    {"gltf_sample_viewer_approx", "--light khr-range", {}},
    {"filament_engine_approx", "--f90 one", {}},
    {"threejs_physical_approx", "", {"G_Smith", "V_Smith", "F_Schlick"}},
    {"unreal_brdf_approx", "--f90 one", {"G_Smith", "V_Smith", "pointLightAttenuation"}},
    {"babylon_pbr_approx", "", {"D_GGX", "G_Smith", "V_Smith"}},
    {"godot_forward_approx", "", {"G_Smith", "V_Smith", "specularBRDF"}},
    {"frostbite_2014_approx", "--f90 one", {"diffuseBRDF"}},
};

class GalleryVariant : public test::TempDirTest, public ::testing::WithParamInterface<Variant> {
 protected:
  // The variant's mapping with `edit` applied, written beside the test's other files.
  std::string mapping(const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json m;
    std::ifstream(kGallery + GetParam().name + ".json") >> m;
    m["shader"] = kGallery + m["shader"].get<std::string>();
    edit(m);
    const std::string file = path("mapping.json");
    std::ofstream(file) << m.dump(2);
    return file;
  }
  check::StageResult validate(const std::string& map, const std::string& options, int exit) {
    const std::string json = path("r.json");
    const auto r = test::runPbrcheck("validate --brdf-map " + map + " --no-ibl --json " + json +
                                     " " + options);
    EXPECT_EQ(r.exit_code, exit) << options << "\n" << r.out << r.err;
    return *test::readResult(json).stage("brdf");
  }
};

TEST_P(GalleryVariant, PassesWithWhatItChangesDeclaredAndEachApproximationIsMeasured) {
  const auto brdf = validate(mapping([](nlohmann::json&) {}), "--count 300000", 0);
  for (const auto& row : brdf.rows) EXPECT_TRUE(row.pass()) << row.name() << " at " << row.where;
  ASSERT_EQ(brdf.measurements.size(), GetParam().approximated.size());
  for (size_t k = 0; k < brdf.measurements.size(); ++k) {
    const auto& m = brdf.measurements[k];
    EXPECT_EQ(m.name.substr(0, m.name.find(':')), GetParam().approximated[k]);
    EXPECT_EQ(brdf.row(GetParam().approximated[k]), nullptr)
        << "an accuracy row, not an equivalence row";
    EXPECT_GT(m.value, 1e-4) << m.name << ": an approximation differs from the model";
    EXPECT_TRUE(m.pass()) << m.name << " " << m.value << " at " << m.where;
  }
}

TEST_P(GalleryVariant, FailsTheExactModelWithoutTheDeclaration) {
  const auto map = mapping([](nlohmann::json& m) { m.erase("approximations"); });
  const auto brdf = validate(map, "--count 100000 " + GetParam().exact_model, 1);
  EXPECT_TRUE(brdf.measurements.empty());
  EXPECT_FALSE(brdf.pass());
}

TEST_P(GalleryVariant, AnApproximationBeyondItsThresholdFailsItsMeasurementOnly) {
  if (GetParam().approximated.empty()) GTEST_SKIP() << "declares no approximation";
  const auto map = mapping([](nlohmann::json& m) {
    for (auto& [term, a] : m["approximations"].items())
      for (const char* key : {"max_error", "max_relative_error"})
        if (a.contains(key)) a[key] = a[key].get<double>() / 10.0;
  });
  const auto brdf = validate(map, "--count 100000", 1);
  for (const auto& row : brdf.rows) EXPECT_TRUE(row.pass()) << row.name() << " at " << row.where;
  bool failed = false;
  for (const auto& m : brdf.measurements) failed = failed || !m.pass();
  EXPECT_TRUE(failed) << "a threshold a tenth of its measured error fails";
}

// Roughness stored in 8 bits (a UNORM8 texture channel): babylon_pbr.glsl with its alpha taken
// from round(255 r) / 255, and D and V mapped through it, declared approximations of D and V.
class GalleryEightBitRoughness : public test::TempDirTest {
 protected:
  std::string mapping(bool declared) {
    std::ifstream in(kGallery + "babylon_pbr.glsl");
    std::string glsl((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string exact = "  return square(roughness);";
    const auto at = glsl.find(exact);
    EXPECT_NE(at, std::string::npos) << "babylon_pbr.glsl changed: update the test";
    glsl.replace(at, exact.size(), "  return square(floor(roughness * 255.0 + 0.5) / 255.0);");
    std::ofstream(path("babylon_8bit.glsl")) << glsl;
    nlohmann::json m;
    std::ifstream(kGallery + "babylon_pbr.json") >> m;
    m["shader"] = path("babylon_8bit.glsl");
    m["functions"]["D"] =
        "normalDistributionFunction_TrowbridgeReitzGGX(NoH, convertRoughnessToAverageSlope("
        "roughness))";
    m["functions"]["V"] =
        "smithVisibility_GGXCorrelated(NoL, NoV, convertRoughnessToAverageSlope(roughness))";
    if (declared)
      m["approximations"] = {{"D", {{"max_relative_error", 0.25}, {"about", "8-bit roughness"}}},
                             {"V", {{"max_relative_error", 0.15}, {"about", "8-bit roughness"}}}};
    const std::string file = path(declared ? "declared.json" : "undeclared.json");
    std::ofstream(file) << m.dump(2);
    return file;
  }
  check::StageResult validate(const std::string& map, int exit) {
    const std::string json = path("r.json");
    const auto r =
        test::runPbrcheck("validate --brdf-map " + map + " --no-ibl --count 200000 --json " + json);
    EXPECT_EQ(r.exit_code, exit) << r.out << r.err;
    return *test::readResult(json).stage("brdf");
  }
};

TEST_F(GalleryEightBitRoughness, IsMeasuredWhereDeclaredAndFailsTheExactModelOtherwise) {
  const auto declared = validate(mapping(true), 0);
  ASSERT_EQ(declared.measurements.size(), 3u);  // D_GGX, G_Smith, V_Smith
  for (const auto& m : declared.measurements) {
    EXPECT_GT(m.value, 1e-2) << m.name << ": half a step of 1/255 moves alpha by percents";
    EXPECT_TRUE(m.pass()) << m.name << " " << m.value;
  }
  for (const auto& row : declared.rows) EXPECT_TRUE(row.pass()) << row.name() << " " << row.where;
  const auto undeclared = validate(mapping(false), 1);
  ASSERT_NE(undeclared.row("D_GGX"), nullptr);
  EXPECT_FALSE(undeclared.row("D_GGX")->pass());
}

// LearnOpenGL's `4 NdotV NdotL + 0.0001` is a systematic error, not an approximation with a
// published bound: it fails the exact model in the specular lobe (brdf/mutants.json has it).
class GalleryTutorial : public test::TempDirTest {};

TEST_F(GalleryTutorial, TheTutorialsEpsilonFailsTheSpecularLobe) {
  const std::string json = path("r.json");
  const auto r =
      test::runPbrcheck("validate --brdf-map " + kGallery +
                        "learnopengl_approx.json --no-ibl --count 100000 --json " + json);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const auto brdf = test::readResult(json).stage("brdf");
  ASSERT_NE(brdf->row("specularBRDF"), nullptr);
  EXPECT_FALSE(brdf->row("specularBRDF")->pass());
}

INSTANTIATE_TEST_SUITE_P(Styles, GalleryVariant, ::testing::ValuesIn(kVariants),
                         [](const auto& v) { return v.param.name; });

INSTANTIATE_TEST_SUITE_P(Styles, Gallery, ::testing::ValuesIn(kStyles),
                         [](const auto& style) { return style.param.name; });

}  // namespace
}  // namespace pbrcheck
