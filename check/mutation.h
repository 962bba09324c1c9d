// Mutation testing of the validator itself: each mutant is brdf/brdf.glsl with one seeded bug
// (brdf/mutants.json); the cross-check must pass the shipped shader and fail every mutant.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "check/brdf_check.h"

namespace pbrcheck::check {

struct Mutant {
  std::string id, description, find, replace;
  std::string file;  // the project file it changes ("brdf/brdf.glsl", "ibl/dfg.glsl", ...)
};

struct MutantSet {
  std::string target;  // the include name the mutants apply to, e.g. "brdf/brdf.glsl"
  std::vector<Mutant> mutants;
};

// Strict parse; InputError naming the JSON path on a malformed file.
MutantSet loadMutants(const std::filesystem::path& file);
std::filesystem::path shippedMutantsFile();  // brdf/mutants.json

// `base` with the mutation applied; InputError unless `find` occurs exactly once.
BrdfUnderTest applyMutant(const BrdfUnderTest& base, const Mutant& mutant);

// The include override that puts the mutant of a project file in its place.
gpu::IncludeOptions mutantOverride(const Mutant& mutant);

struct MutantOutcome {
  Mutant mutant;
  bool compiled = true;
  std::string compile_log;
  bool caught = false;
  std::vector<std::string> caught_by;  // terms with failures
  int64_t failures = 0;                // failing values over all terms
  double max_bound_ratio = 0.0;        // how far beyond the tolerance the worst value lies
};

MutantOutcome runMutant(const BrdfUnderTest& base, const Mutant& mutant, const SweepSpec& sweep,
                        const ref::BrdfModel& model);

}  // namespace pbrcheck::check
