// The IBL equivalence checks: every stage of the bake (ibl/bake.h) against the reference on the
// GPU's own inputs, texel by texel, borders (the seams) included; and the shading-time lookups of
// ibl/ibl.glsl over a sweep.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "check/brdf_sample.h"
#include "check/term_stats.h"
#include "gpu/program.h"
#include "ibl/bake.h"
#include "reference/brdf_model.h"

namespace pbrcheck::check {

// One row: its statistics and where its worst value lies ("level 1, face -Y, texel (3, 0)").
struct IblRow {
  TermStats stats;
  std::string worst_where;
};

struct IblComparison {
  std::vector<IblRow> rows;
  bool pass() const;
  const IblRow* find(const std::string& term) const;
};

// Reference values of the bake's stages, kept by a hash of each stage's inputs: a mutant that
// leaves a stage's inputs unchanged reuses its reference (the expensive part of the check).
struct IblReferenceCache {
  std::map<std::string, std::vector<ref::GlslFloat>> values;
};

// Rows: cube (equirect to cube, level 0), downsample, borders (every border texel of every
// pyramid), prefilter-table, prefiltered-L0 (a copy of the source) and one row per further level,
// irradiance, dfg.
IblComparison compareBake(const ibl::BakeResult& bake, const ref::BrdfModel& model,
                          IblReferenceCache* cache = nullptr);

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

// Rows: dfg-lookup (A, B, lod), specular-color, prefiltered-lookup, irradiance-lookup, ibl.
IblComparison compareLookups(const std::vector<BrdfSample>& samples,
                             const std::vector<IblGpuResult>& gpu, const ibl::BakeResult& bake,
                             bool energy_compensation, const ref::BrdfModel& model);

}  // namespace pbrcheck::check
