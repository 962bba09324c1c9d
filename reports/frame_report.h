// The files of `pbrcheck render`: frame.exr (linear, RGBA 32-bit float), frame.png (display,
// 8-bit), render.json (the scene as drawn, the GPU, timings, pixel hashes); with --check,
// check.json, error.exr (per-pixel error over tolerance) and error.png (its heat map).
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "check/frame_check.h"
#include "check/frame_validation.h"
#include "gpu/context.h"
#include "render/renderer.h"

namespace pbrcheck::reports {

std::vector<std::filesystem::path> writeFrame(const std::filesystem::path& dir,
                                              const render::Frame& frame,
                                              const render::Renderer& renderer,
                                              const gpu::GpuInfo& gpu);
std::vector<std::filesystem::path> writeFrameCheck(const std::filesystem::path& dir,
                                                   const check::FrameComparison& comparison,
                                                   const render::Frame& recorded);
void printFrameCheck(std::ostream& out, const check::FrameComparison& comparison);
// Everything the shader recorded at pixel (x, y) of a recorded frame (row 0 at the top).
void printPixelRecord(std::ostream& out, const render::Frame& recorded,
                      const render::Renderer& renderer, int x, int y);
nlohmann::json toJson(const check::FrameComparison& comparison);
nlohmann::json toJson(const check::FrameValidation& validation);

}  // namespace pbrcheck::reports
