// The frame stage of `pbrcheck validate`: the pixel-level check of a frame of the built-in scene
// with every map on (check/frame_check.h), and the frame mutants (render/mutants.json), each of
// which the check must catch. `pbrcheck render --check` makes the same result of its own frame.
#pragma once

#include <filesystem>
#include <string>

#include "check/frame_check.h"
#include "check/mutant.h"
#include "check/stage.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "util/progress.h"

namespace pbrcheck::check {

// The scene of the frame check: the default scene with every map (the procedural emissive and
// opacity maps too), an emissive factor, exposure 1.3 (so that exposure's place is visible) and a
// light that reaches 6 units (so that its window matters), small enough to check in a second.
scene::Scene frameCheckScene(int width = 192, int height = 108);
render::RendererOptions frameCheckRendererOptions();  // a 32^2 bake

std::filesystem::path frameMutantsFile();  // render/mutants.json

struct FrameStageOptions {
  scene::Scene scene = frameCheckScene();
  render::RendererOptions renderer = frameCheckRendererOptions();
  bool mutants = false;
  ref::BrdfModel model;
  StagePart part{.rotation = 2};  // a shard's part (validate --shard)
};

// id "frame"; images frame_gpu (the GPU's checked frame, display values, every entity opaque),
// frame_reference and frame_error.
StageResult runFrameStage(const FrameStageOptions& options, util::Progress& progress);

// The rows, the frame's size and pixel counts, and the error image (id "error", as error.exr) of
// a pixel check, as the stage `id` (render --check: "render-check"); the reference image is left
// to the caller.
StageResult pixelCheckResult(std::string id, std::string title, FrameComparison comparison,
                             const scene::Scene& scene);

// `pbrcheck render` as a result (id "render"): the scene as drawn, its draws, the frame as
// frame.exr (linear RGBA, 32-bit) and frame.png (display), and the frame's time. No checks.
StageResult renderResult(const render::Frame& frame, const render::Renderer& renderer);

// One frame of `scene` with the mutant's file in place, checked.
MutantOutcome runFrameMutant(const Mutant& mutant, const scene::Scene& scene,
                             const render::RendererOptions& options, const ref::BrdfModel& model);

}  // namespace pbrcheck::check
