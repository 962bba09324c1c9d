// The result of `pbrcheck validate`: its JSON document and its terminal table.
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "check/brdf_check.h"
#include "check/frame_validation.h"
#include "check/ibl_validation.h"
#include "check/mutation.h"
#include "check/sweep.h"
#include "gpu/context.h"
#include "reference/brdf_model.h"

namespace pbrcheck::reports {

struct ValidateRun {
  gpu::GpuInfo gpu;
  std::string brdf;          // display name of the BRDF under test
  std::string sweep_source;  // "built-in default" or the file
  check::SweepSpec sweep;
  ref::BrdfModel model;
  check::BrdfComparison comparison;
  bool ran_mutants = false;
  std::vector<check::MutantOutcome> mutants;
  bool ran_ibl = false;
  check::IblValidation ibl;
  bool ran_frame = false;
  check::FrameValidation frame;
  std::vector<gpu::DebugMessage> debug_messages;
  double seconds_brdf = 0.0, seconds_mutants = 0.0;  // wall time (left out of determinism)

  int mutantsCaught() const;
  bool pass() const;  // every check passes and, where run, every mutant is caught
};

nlohmann::json toJson(const ValidateRun& run);
nlohmann::json toJson(const ref::BrdfModel& model);
nlohmann::json toJson(const gpu::GpuInfo& gpu);

void printTermTable(std::ostream& out, const check::BrdfComparison& comparison);
void printWorstCases(std::ostream& out, const check::BrdfComparison& comparison,
                     const check::SweepSpec& sweep);
void printMutationTable(std::ostream& out, const std::vector<check::MutantOutcome>& mutants);

std::string pbrcheckVersion();  // version and git commit of this build

// The command line of this process (main sets it) and when it started (UTC, ISO 8601), for the
// results' JSON: what a report needs to say how to reproduce a run.
void setInvocation(int argc, char** argv);
const std::string& commandLine();
const std::string& startTime();

}  // namespace pbrcheck::reports
