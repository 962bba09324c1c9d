// The row layout of the shipped BRDF (brdf/brdf.glsl, includes resolved), without a GPU: for the
// tests that evaluate the rows' references on the CPU.
#pragma once

#include "check/brdf_check.h"
#include "check/brdf_terms.h"
#include "gpu/shader_library.h"

namespace pbrcheck::test {

inline check::BrdfTermLayout shippedBrdfLayout() {
  gpu::IncludeOptions options;
  options.include_dirs = {gpu::shaderRoot()};
  return check::brdfTermLayout(gpu::loadShaderSourceText(check::shippedBrdf(), options).text);
}

}  // namespace pbrcheck::test
