// The IBL stage of `pbrcheck validate`: the equivalence of the bake and of the shading-time
// lookups on each environment (rows grouped "bake: ENV" and "lookups: ENV"), the accuracy of the
// shipped bake against ground truth (measurements with the thresholds of
// ibl/accuracy_thresholds.json: the bake's own, the split sum, the white furnace, the DFG
// table's oracles), and the IBL mutants (ibl/mutants.json).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "check/brdf_sample.h"
#include "check/ibl_accuracy.h"
#include "check/ibl_check.h"
#include "check/mutant.h"
#include "check/stage.h"
#include "ibl/bake.h"
#include "util/progress.h"

namespace pbrcheck::check {

struct IblStageOptions {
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
  StagePart part{.rotation = 1};  // a shard's part (validate --shard)

  static ibl::BakeParams smallBake();
};

// id "ibl". Its images: the first equivalence environment's DFG table (dfg_gpu, dfg_reference,
// dfg_error) and every environment's prefiltered levels as cube crosses
// (prefiltered_ENV_Ln); its tables: split_sum and furnace.
StageResult runIblStage(const IblStageOptions& options, const ref::BrdfModel& model,
                        util::Progress& progress);

std::filesystem::path shippedIblMutantsFile();  // ibl/mutants.json

// One IBL mutant: the bake and the lookups with the mutated file, against the reference (from
// `cache` where the stage's inputs are unchanged). Caught when any row fails.
MutantOutcome runIblMutant(const Mutant& mutant, const Image& environment,
                           const ibl::BakeParams& bake, const std::vector<BrdfSample>& samples,
                           IblReferenceCache& cache, const ref::BrdfModel& model);

}  // namespace pbrcheck::check
