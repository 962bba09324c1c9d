// The images of `pbrcheck bake` (the DFG table, every prefiltered level, the irradiance cube) and
// the parameters that reproduce them; check/bake_stage.h makes the bake's result of them.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "ibl/bake.h"
#include "io/image_io.h"

namespace pbrcheck::ibl {

// The images of a bake, as they are written: the DFG table (x = NoV, y = roughness, 2 channels),
// a cube level as a vertical strip of its six faces, and a cube level as a horizontal cross
// (+Y above +Z; -X, +Z, +X, -Z across; -Y below; faces as OpenGL samples them, row j = 0 at the
// top; the empty cells 0), for looking at.
Image dfgImage(const BakeResult& bake);
Image cubeLevelImage(const ref::EnvTexels& env, const ref::PyramidLayout& p, int level);
Image cubeCrossImage(const ref::EnvTexels& env, const ref::PyramidLayout& p, int level);
Image stackedToCross(const Image& stacked);  // a strip of six faces as the cross

// How each image of `pbrcheck bake` is written: its EXR attributes say its axes and channels.
ExrWriteOptions dfgExrOptions(const BakeParams& params, bool float32);
ExrWriteOptions prefilteredExrOptions(const BakeParams& params, int level);
ExrWriteOptions irradianceExrOptions();

nlohmann::json bakeParamsJson(const BakeParams& params);

// "builtin:sky" -> "builtin_sky", "/x/rooitou_park_1k.hdr" -> "rooitou_park_1k": an environment
// spec as part of a file name.
std::string environmentStem(const std::string& spec);

}  // namespace pbrcheck::ibl
