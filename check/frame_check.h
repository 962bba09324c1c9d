// The pixel-level check of a frame: every pixel of a recorded frame (render/renderer.h) recomputed
// by the reference from the inputs the GPU used, stage by stage, each on the GPU's own values
// from the stage before: an equivalence check with the same fp32 bounds as the BRDF terms.
//
// Rows, named by the twin function where there is one: position (the shading position against
// the one the depth buffer gives at the pixel's centre: geometry, displacement included),
// setupMaterial (from the map texels), perturbNormal, shadePointLight (the direct light),
// computeIBL (exact IBL filtering), combineLighting (direct + ibl + emissive, and alpha =
// opacity), skybox (skybox.frag: the ray and the background's radiance), displayColor (exposure,
// tone mapping, gamma of the linear frame). A row's place is "pixel (x, y), ENTITY".
#pragma once

#include <string>
#include <vector>

#include "check/stage.h"
#include "check/term_stats.h"
#include "io/image_io.h"
#include "reference/brdf_model.h"
#include "render/renderer.h"

namespace pbrcheck::check {

struct FrameComparison {
  std::vector<Row> rows;
  int64_t pixels = 0, background = 0;
  // Per pixel, the largest |gpu - ref| / tolerance over every row (1 channel): below 1 passes.
  Image error;
  // The frame as the reference computes it (RGB, display values), for looking at side by side:
  // each surface pixel's colour from the reference's lighting on the GPU's material and shading
  // normal, blended as the GPU blended it (linear + opacity (ref - gpu)), the background from the
  // reference's skybox, then the reference's tone mapping and gamma.
  Image reference;
  bool pass() const;
  const Row* find(const std::string& term) const;
};

FrameComparison checkFrame(const render::Frame& frame, const render::Renderer& renderer,
                           const ref::BrdfModel& model = {});

// The error image as a heat map (OpenImageIO's "inferno" colour map) of log10(error / tolerance)
// over [-4, 1]: black far below the tolerance, yellow above it.
Image errorHeatMap(const Image& error);

}  // namespace pbrcheck::check
