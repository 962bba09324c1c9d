// The IBL equivalence checks: every stage of the bake (ibl/bake.h) against the reference on the
// GPU's own inputs, texel by texel, borders (the seams) included; and the shading-time lookups of
// ibl/ibl.glsl over a sweep.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "check/brdf_sample.h"
#include "check/stage.h"
#include "check/term_stats.h"
#include "gpu/program.h"
#include "ibl/bake.h"
#include "reference/brdf_model.h"

namespace pbrcheck::check {

// Reference values of the bake's stages, kept by a hash of each stage's inputs: a mutant that
// leaves a stage's inputs unchanged reuses its reference (the expensive part of the check).
struct IblReferenceCache {
  std::map<std::string, std::vector<ref::GlslFloat>> values;
  // The checked kernels' bake of the first environment: a mutant whose bake has the same key
  // and input (ibl::isBakeOf: a mutant of the lookups alone) takes it instead of baking again.
  std::shared_ptr<const ibl::KeyedBake> bake;
};

// The bake's rows, each named by its reference twin: equirectToCubeTexel (level 0 of the source),
// downsampleTexel, cubeBorderSource (every border texel of every pyramid), prefilterSample (the
// sample tables), "prefilterRadiance L0" (a copy of the source) and one row per further level,
// irradianceOverPi, integrateDFG; each row's place is "level 1, face -Y, texel (3, 0)". The DFG
// table's reference and its per-texel error over the tolerance come with them.
struct BakeComparison {
  std::vector<Row> rows;
  Image dfg_reference;  // A, B, 0 as the reference computes them
  Image dfg_error;      // per texel, max |gpu - ref| / tolerance over A and B
};
BakeComparison compareBake(const ibl::BakeResult& bake, const ref::BrdfModel& model,
                           IblReferenceCache* cache = nullptr, const std::string& group = "");

// What the lookup kernel writes per configuration (check/kernels/ibl_terms.comp).
struct IblGpuResult {
  glm::vec4 R_NoV;  // the GPU's R and NoV, the lookups' inputs
  glm::vec4 dfg;    // A, B, lod
  glm::vec4 specular;
  glm::vec4 prefiltered;
  glm::vec4 irradiance;
  glm::vec4 ibl;
};
static_assert(sizeof(IblGpuResult) == 6 * 16);

class IblLookupKernel {
 public:
  explicit IblLookupKernel(const gpu::IncludeOptions& overrides = {});
  // Runs over `samples` with the environment `baker` baked last into `bake`.
  std::vector<IblGpuResult> run(const std::vector<BrdfSample>& samples, const ibl::BakeResult& bake,
                                const ibl::Baker& baker, bool energy_compensation);

 private:
  gpu::Program program_;
};

// The lookups' rows: sampleDFG (A, B, lod), iblSpecularColor, samplePrefiltered,
// sampleIrradiance, computeIBL; with energy compensation only the two it changes,
// "iblSpecularColor (compensated)" and "computeIBL (compensated)".
std::vector<Row> compareLookups(const std::vector<BrdfSample>& samples,
                                const std::vector<IblGpuResult>& gpu, const ibl::BakeResult& bake,
                                bool energy_compensation, const ref::BrdfModel& model,
                                const std::string& group = "");

}  // namespace pbrcheck::check
