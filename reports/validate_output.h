// `pbrcheck validate --out DIR`: the run's JSON (validate.json, as --json writes it) and the
// images behind its checks, for `pbrcheck report`:
//   images/dfg_gpu.exr, dfg_reference.exr    the split-sum table of the first equivalence
//                                            environment (A, B, 0), NoV along x, roughness along y
//   images/dfg_error.exr                     per texel, max |gpu - ref| / tolerance over A and B
//   images/prefiltered_ENV_LEVEL.exr         each prefiltered level as a horizontal cross (4n x 3n)
//   images/frame_gpu.exr, frame_reference.exr, frame_error.exr   the pixel check's frame
// validate.json lists them under "images" (paths relative to DIR).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

#include "io/image_io.h"
#include "reports/validate_report.h"

namespace pbrcheck::reports {

// Writes into `dir` (created if absent; its parent must exist); returns the files written.
std::vector<std::filesystem::path> writeValidateOutput(const std::filesystem::path& dir,
                                                       const ValidateRun& run,
                                                       nlohmann::json document);

// A cube level of a pyramid unfolded as a horizontal cross: +Y above +Z; -X, +Z, +X, -Z across;
// -Y below (faces as OpenGL samples them, row j = 0 at the top); the empty cells are 0.
Image cubeCross(const std::vector<glm::vec4>& texels, const ref::PyramidLayout& layout, int level);

// File-name form of an environment spec: "builtin:sky" -> "builtin_sky".
std::string fileStem(const std::string& spec);

}  // namespace pbrcheck::reports
