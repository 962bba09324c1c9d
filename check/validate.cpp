#include "check/validate.h"

namespace pbrcheck::check {

std::vector<Stage> validateStages(const ValidateOptions& o) {
  std::vector<Stage> stages;
  stages.push_back({"brdf", "BRDF", [&o](util::Progress& p) {
                      StageResult r = runBrdfStage(o.brdf, p);
                      if (o.brdf_map) r.parameters["brdf_map"] = toJson(*o.brdf_map);
                      return r;
                    }});
  if (o.ibl)
    stages.push_back({"ibl", "image-based lighting",
                      [&o](util::Progress& p) { return runIblStage(*o.ibl, o.brdf.model, p); }});
  if (o.frame)
    stages.push_back(
        {"frame", "frame", [&o](util::Progress& p) { return runFrameStage(*o.frame, p); }});
  return stages;
}

}  // namespace pbrcheck::check
