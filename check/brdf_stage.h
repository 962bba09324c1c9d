// The BRDF stage of `pbrcheck validate`: every row of check/brdf_terms.h over the sweep, and the
// BRDF mutants (brdf/mutants.json, or a user's own for --brdf), each of which a row must catch.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "check/brdf_check.h"
#include "check/mutant.h"
#include "check/stage.h"
#include "check/sweep.h"
#include "reference/brdf_model.h"
#include "util/progress.h"

namespace pbrcheck::check {

struct BrdfStageOptions {
  BrdfUnderTest brdf = shippedBrdf();
  SweepSpec sweep = defaultSweep();
  std::string sweep_source = "built-in default";  // or the sweep file
  ref::BrdfModel model;
  std::optional<MutantSet> mutants;
  bool strict = false;  // robustness findings fail the stage (validate --strict)
  std::vector<Approximation> approximations;  // a mapping's (check/approximations.h)
  // A shard's part (validate --shard): its range of the sweep and its mutants.
  StagePart part;
};

// id "brdf".
StageResult runBrdfStage(const BrdfStageOptions& options, util::Progress& progress);

std::filesystem::path shippedMutantsFile();  // brdf/mutants.json

// One mutant of `base` over the sweep: caught when any row or measurement fails. `reference`, a
// check of `base` over the same sweep and model, gives the reference values of the rows whose
// inputs the mutant leaves as they were (check/brdf_reference_cache.h): the same outcome, sooner.
MutantOutcome runMutant(const BrdfUnderTest& base, const Mutant& mutant, const SweepSpec& sweep,
                        const ref::BrdfModel& model,
                        const std::vector<Approximation>& approximations = {},
                        const BrdfReferenceCache* reference = nullptr);

// The reference model and the tolerance rule, as a stage's parameters record them.
nlohmann::json toJson(const ref::BrdfModel& model);
nlohmann::json toleranceJson();

}  // namespace pbrcheck::check
