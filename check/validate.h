// What `pbrcheck validate` runs: one list of stages, each with an id and a title, each returning a
// StageResult (check/stage.h). The CLI reads the inputs, runs the list, prints each result and
// writes the document; adding a stage is adding it here (docs/ARCHITECTURE.md, "Add a stage").
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "check/brdf_mapping.h"
#include "check/brdf_stage.h"
#include "check/frame_stage.h"
#include "check/ibl_stage.h"
#include "check/stage.h"
#include "util/progress.h"

namespace pbrcheck::check {

struct ValidateOptions {
  BrdfStageOptions brdf;
  // --brdf-map: the mapping that generated brdf.brdf's glue, recorded in the BRDF stage's
  // parameters as "brdf_map".
  std::optional<BrdfMapping> brdf_map;
  std::optional<IblStageOptions> ibl;      // absent: --no-ibl
  std::optional<FrameStageOptions> frame;  // absent: --no-frame, or a BRDF of one's own
};

struct Stage {
  std::string id, title;
  std::function<StageResult(util::Progress&)> run;
};

// brdf, then ibl and frame where they run.
std::vector<Stage> validateStages(const ValidateOptions& options);

}  // namespace pbrcheck::check
