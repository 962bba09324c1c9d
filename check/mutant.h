// Mutation testing of the validator itself: a mutant is one of the project's shader files with one
// seeded bug (brdf/mutants.json, ibl/mutants.json, render/mutants.json: a text replacement that
// must match exactly once). A stage's checks must pass the shipped shaders and fail every mutant.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "gpu/shader_source.h"

namespace pbrcheck::check {

struct Mutant {
  std::string id, description, find, replace;
  std::string file;  // the project file it changes ("brdf/brdf.glsl", "ibl/dfg.glsl", ...)
  // "gross" (a wrong formula, caught value by value) or "systematic" (a constant or scale a few
  // ULP off, which the bias statistic must catch; docs/TOLERANCES.md).
  std::string kind = "gross";
};

struct MutantSet {
  std::string target;  // the file the mutants apply to unless they name their own
  std::vector<Mutant> mutants;
};

// What a stage's checks did with one mutant.
struct MutantOutcome {
  Mutant mutant;
  bool compiled = true;
  std::string compile_log;
  bool caught = false;
  std::vector<std::string> caught_by;  // the failing rows
  int64_t failures = 0;                // failing values over all rows
  double max_bound_ratio = 0.0;        // how far beyond the tolerance the worst value lies
  double max_bias_ratio = 0.0;         // the largest bias ratio of a row that checks its bias
  bool pass() const { return compiled && caught; }  // the validator did its job
  // How far past failing it was caught: the larger of the two ratios.
  double margin() const { return std::max(max_bound_ratio, max_bias_ratio); }
};

// Strict parse; InputError naming the JSON path on a malformed file.
MutantSet loadMutants(const std::filesystem::path& file);

// `base` with the mutation applied; InputError unless `find` occurs exactly once.
gpu::SourceOverride applyMutant(const gpu::SourceOverride& base, const Mutant& mutant);

// The include override that puts the mutant of a project file in its place.
gpu::IncludeOptions mutantOverride(const Mutant& mutant);

}  // namespace pbrcheck::check
