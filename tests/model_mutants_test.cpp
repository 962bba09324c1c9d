// Mutants of the non-default model options (tests/data/brdf/gallery/mutants/): for each option, a
// gallery file that implements it and realistic bugs of that option seeded into the file's own
// text. Properties: under the option, the unmutated mapping passes every row, and the checks
// catch every mutant (compiled, some row failing) with a margin, through `validate --brdf-map
// --mutants-file` as a user runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "io/json_reader.h"
#include "support/fixtures.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

const std::string kGallery = std::string(PBRCHECK_SOURCE_DIR) + "/tests/data/brdf/gallery/";

struct OptionMutants {
  std::string option;   // the model option under test, as the stage records it
  std::string value;    // its value
  std::string mapping;  // the gallery mapping (and mutants file) of that name
  std::string flags;    // the CLI options that claim it, where the mapping does not
};

const OptionMutants kSets[] = {
    {"diffuse", "burley", "godot_forward", ""},
    {"light", "inverse-square", "learnopengl", ""},
    {"light", "khr-range", "gltf_sample_viewer", ""},
    {"f90", "filament", "filament_engine_approx", ""},
    {"f90", "unreal", "unreal_brdf_approx", ""},
    {"light", "directional", "gltf_sample_viewer_approx", ""},
};

// A gross bug lies far past the tolerance (tests/mutation_test asserts the same of brdf/mutants).
constexpr double kGrossMargin = 10.0;

class ModelMutants : public test::TempDirTest,
                     public ::testing::WithParamInterface<OptionMutants> {};

TEST_P(ModelMutants, TheUnmutatedMappingPassesAndEveryMutantIsCaught) {
  const OptionMutants& set = GetParam();
  const std::string mutants = kGallery + "mutants/" + set.mapping + ".json";
  const std::string json = path("r.json");
  const auto r = test::runPbrcheck("validate --brdf-map " + kGallery + set.mapping +
                                   ".json --no-ibl --no-frame --count 100000 --mutants-file " +
                                   mutants + " --json " + json + " " + set.flags);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto doc = test::readResult(json);
  const check::StageResult* brdf = doc.stage("brdf");
  ASSERT_NE(brdf, nullptr);
  EXPECT_EQ(brdf->parameters["model"][set.option], set.value) << brdf->parameters["model"].dump();

  for (const auto& row : brdf->rows)
    EXPECT_TRUE(row.pass()) << set.mapping << ": " << row.name() << " err/tol "
                            << row.stats.max_bound_ratio << " at " << row.where;

  const auto file = parseJsonFile(mutants);
  ASSERT_EQ(brdf->mutants.size(), file.at("mutants").size()) << "every mutant of the file ran";
  ASSERT_GE(brdf->mutants.size(), 3u);
  double narrowest = INFINITY;
  std::string narrowest_id;
  for (const auto& m : brdf->mutants) {
    EXPECT_TRUE(m.compiled) << m.mutant.id << ":\n" << m.compile_log;
    EXPECT_TRUE(m.caught) << m.mutant.id << " (" << m.mutant.description << ") survived";
    EXPECT_GT(m.margin(), kGrossMargin) << m.mutant.id << " is caught only narrowly";
    if (m.margin() < narrowest) {
      narrowest = m.margin();
      narrowest_id = m.mutant.id;
    }
  }
  EXPECT_EQ(brdf->mutantsCaught(), static_cast<int>(brdf->mutants.size()));
  std::cout << set.mapping << " (" << set.option << " " << set.value
            << "): " << brdf->mutants.size() << " mutants caught, narrowest " << narrowest_id
            << " at margin " << narrowest << "\n";
}

INSTANTIATE_TEST_SUITE_P(Options, ModelMutants, ::testing::ValuesIn(kSets),
                         [](const auto& set) { return set.param.mapping; });

}  // namespace
}  // namespace pbrcheck
