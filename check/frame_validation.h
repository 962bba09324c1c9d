// What `pbrcheck validate` runs for whole frames: the pixel-level check of a frame of the
// built-in scene with every map on (check/frame_check.h), and the frame mutants
// (render/mutants.json), each of which the check must catch.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "check/frame_check.h"
#include "check/mutation.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace pbrcheck::check {

// The scene of the frame check: the default scene with every map (the procedural emissive and
// opacity maps too), an emissive factor, exposure 1.3 (so that exposure's place is visible) and a
// light that reaches 6 units (so that its window matters), small enough to check in a second.
scene::Scene frameCheckScene(int width = 192, int height = 108);
render::RendererOptions frameCheckRendererOptions();  // a 32^2 bake

std::filesystem::path frameMutantsFile();  // render/mutants.json

struct FrameValidation {
  int width = 0, height = 0;
  FrameComparison comparison;
  Image display;  // the GPU's checked frame (RGB display values; every entity opaque)
  std::vector<MutantOutcome> mutants;
  double seconds = 0.0, seconds_mutants = 0.0;
  bool pass() const;  // the check passes and every mutant that ran was caught
};

// One frame of `scene` with the mutant's file in place, checked.
MutantOutcome runFrameMutant(const Mutant& mutant, const scene::Scene& scene,
                             const render::RendererOptions& options, const ref::BrdfModel& model);

FrameValidation validateFrame(const scene::Scene& scene, const render::RendererOptions& options,
                              bool mutants, const ref::BrdfModel& model = {},
                              const std::function<void(const std::string&)>& progress = {});

}  // namespace pbrcheck::check
