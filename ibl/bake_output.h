// The files of `pbrcheck bake`: EXR images of the DFG table, of every prefiltered level and of
// the irradiance cube, and bake.json with every parameter and each image's pixel hash, so that a
// bake can be reproduced and compared. Every file is written through a temporary file renamed
// into place.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "gpu/context.h"
#include "ibl/bake.h"
#include "io/image_io.h"

namespace pbrcheck::ibl {

struct BakeOutputOptions {
  bool float32 = false;  // the DFG table in 32-bit float too (cubes are always 32-bit: a sun
                         // exceeds half's 65504)
};

// The images of a bake, as they are written.
Image dfgImage(const BakeResult& bake);  // x = NoV, y = roughness, 2 channels
Image cubeLevelImage(const ref::EnvTexels& env, const ref::PyramidLayout& p, int level);  // strip

nlohmann::json bakeParamsJson(const BakeParams& params);

// Writes dfg.exr, prefiltered_<level>.exr, irradiance.exr and bake.json into `dir` (created if
// missing); returns the paths written.
std::vector<std::filesystem::path> writeBake(const std::filesystem::path& dir,
                                             const BakeResult& bake, const std::string& source,
                                             const Image& source_image, const gpu::GpuInfo& gpu,
                                             const BakeOutputOptions& options);

}  // namespace pbrcheck::ibl
