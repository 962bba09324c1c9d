// `pbrcheck bake` as a result: the bake's parameters, its images as the files it writes
// (dfg.exr, prefiltered_N.exr, irradiance.exr) and the GPU time of each of its stages. A bake
// makes no check; it is a stage so that its result has the one schema.
#pragma once

#include <string>

#include "check/stage.h"
#include "ibl/bake.h"
#include "io/image_io.h"

namespace pbrcheck::check {

// id "bake". `seconds` is the bake's wall time.
StageResult bakeResult(const ibl::BakeResult& bake, const std::string& source,
                       const Image& source_image, bool float32, double seconds);

}  // namespace pbrcheck::check
