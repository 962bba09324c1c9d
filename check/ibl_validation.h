// What `pbrcheck validate` runs for image-based lighting: the equivalence checks of the bake and
// of the shading-time lookups on each environment, the accuracy measurements against ground
// truth (with their regression thresholds), the white furnace, and the IBL mutants.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "check/brdf_sample.h"
#include "check/ibl_accuracy.h"
#include "check/ibl_check.h"
#include "check/mutation.h"
#include "ibl/bake.h"

namespace pbrcheck::check {

struct IblValidationOptions {
  // Equivalence runs at a size the double reference (with its fp32 bounds) checks in seconds;
  // the estimators and the sample count are the shipped ones.
  ibl::BakeParams equivalence_bake = smallBake();
  std::vector<std::string> equivalence_environments = {"builtin:sky", "builtin:studio"};
  int64_t lookup_samples = 20000;
  // Accuracy runs at the shipped (default) bake.
  ibl::BakeParams accuracy_bake;
  std::vector<std::string> accuracy_environments = {"builtin:sky"};
  std::vector<std::string> split_sum_environments = {"builtin:sky", "builtin:studio",
                                                     "builtin:gradient"};
  AccuracyOptions accuracy;
  bool mutants = false;

  static ibl::BakeParams smallBake();
};

struct IblEquivalence {
  std::string environment;
  IblComparison bake, lookups, lookups_compensated;
  double bake_ms = 0.0;
  ibl::BakeResult result;  // the GPU's bake that was checked (for the report's images)
};

struct AccuracyCheck {
  std::string name;  // e.g. "irradiance max relative error (builtin:sky)"
  double value = 0.0, threshold = 0.0;
  bool pass() const { return value <= threshold; }
};

struct IblValidation {
  ibl::BakeParams equivalence_bake, accuracy_bake;
  std::vector<IblEquivalence> equivalence;
  std::vector<BakeAccuracy> accuracy;
  std::vector<SplitSumEntry> split_sum;
  std::vector<FurnaceEntry> furnace;
  std::vector<AccuracyCheck> accuracy_checks;
  std::vector<MutantOutcome> mutants;
  double seconds = 0.0, seconds_mutants = 0.0;

  bool equivalencePass() const;
  bool accuracyPass() const;
  bool pass() const;
};

// `progress(message)` is told what runs next when given.
IblValidation validateIbl(const IblValidationOptions& options, const ref::BrdfModel& model,
                          const std::function<void(const std::string&)>& progress = {});

std::filesystem::path shippedIblMutantsFile();  // ibl/mutants.json

// One IBL mutant: the bake and the lookups with the mutated file, against the reference (from
// `cache` where the stage's inputs are unchanged). Caught when any row fails.
MutantOutcome runIblMutant(const Mutant& mutant, const Image& environment,
                           const ibl::BakeParams& bake, const std::vector<BrdfSample>& samples,
                           IblReferenceCache& cache, const ref::BrdfModel& model);

}  // namespace pbrcheck::check
