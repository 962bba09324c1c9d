// The IBL bake on the GPU: an equirectangular environment becomes a source radiance pyramid, a
// GGX-prefiltered pyramid, an irradiance cube and the split-sum DFG table. Every stage is a
// compute kernel of ibl/bake/ over one environment buffer (ibl/cubemap.glsl), which is read back
// whole so that each stage can be checked against the reference on its own inputs.
#pragma once

#include <glm/vec4.hpp>

#include <array>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/program.h"
#include "gpu/shader_source.h"
#include "io/image_io.h"
#include "reference/cube_sampling.h"
#include "reference/dfg.h"
#include "reference/ibl.h"
#include "util/progress.h"

namespace pbrcheck::ibl {

// llvmpipe ends any shader loop after 65535 iterations, counted over the whole invocation
// (gallivm's loop limiter does not reset a nested loop's count between outer iterations), so
// that every loop of the bake kernels stays below this.
inline constexpr int kMaxShaderLoopIterations = 65535;

struct BakeParams {
  int size = 256;      // prefiltered level 0 face size (and the source pyramid's)
  int levels = 5;      // prefiltered levels: 256 .. 16 (Filament's cmgen default)
  int samples = 1024;  // GGX samples per prefiltered texel
  ref::LodMapping lod_mapping = ref::LodMapping::kLinear;
  double fis_k = 4.0;               // FIS bias K (Filament's cmgen; 1 is Krivanek & Colbert's own)
  int irradiance_size = 32;         // irradiance cube face size
  int irradiance_source_size = 64;  // the source level convolved for irradiance
  int irradianceSourceLevel() const;
  int dfg_size = 128;  // DFG table: dfg_size x dfg_size
  int dfg_samples = 1024;
  ref::DfgGeometry dfg_geometry = ref::DfgGeometry::kSmithSchlickIbl;
  ref::DfgForm dfg_form = ref::DfgForm::kSingle;

  // Level l of the prefiltered pyramid holds this perceptual roughness (the inverse of the lod
  // mapping at lod = l): l / (levels - 1), or 1 - sqrt(1 - l / (levels - 1)) for Filament's.
  double levelRoughness(int level) const;
  int sourceLevels() const;      // the source pyramid runs down to 1 x 1
  std::string validate() const;  // empty, or what is wrong
};

// Where each part lies in the environment buffer (in texels).
struct BakeLayout {
  ref::EquirectLayout equirect;
  std::vector<int64_t> solid_angles;  // per source level: n * n texel solid angles (x)
  int64_t irradiance_texels = 0;      // the irradiance source level's 6 n^2 texel directions (xyz)
                                      // and solid angles (w), face by face, row by row
  ref::PyramidLayout source, prefiltered, irradiance;
  ref::Table2DLayout dfg;
  // The prefilter tables as the table kernel writes them, then compacted.
  int64_t table_scratch = 0;
  int64_t total = 0;
};

// The stages of a bake, in order, as BakeResult::timings names them.
inline constexpr std::array<const char*, 8> kBakeStages = {
    "upload", "equirect-to-cube", "source-pyramid", "prefilter-tables", "prefilter", "irradiance",
    "dfg",    "readback"};

struct StageTiming {
  std::string stage;
  double ms = 0.0;
};

struct BakeResult {
  BakeParams params;
  BakeLayout layout;
  ref::EnvTexels env;                         // the whole buffer after the bake
  std::vector<glm::vec4> sequence;            // the prefilter sample sequence
  std::vector<glm::vec4> dfg_sequence;        // the DFG sample sequence
  std::vector<glm::vec4> raw_tables;          // every level's table before compaction
  std::vector<glm::vec4> tables;              // compacted (NoL > 0), every level after the other
  std::vector<int> table_first, table_count;  // per prefiltered level (level 0 has none)
  std::vector<StageTiming> timings;           // GPU time of each stage (glFinish after each)
  double total_ms = 0.0;

  ref::IblEnvironment environment() const;  // for shading with the result
};

// The bake's kernels (ibl/bake/NAME.comp) as `Baker` compiles them for `params` with `overrides`:
// two bakes whose kernel sources, parameters and input are the same give the same texels.
std::vector<std::pair<std::string, gpu::ShaderSource>> bakeKernelSources(
    const BakeParams& params, const gpu::IncludeOptions& overrides = {});

// What decides a bake's texels besides its input: its parameters and its kernels' sources
// (bakeKernelSources, with `overrides`). The same key and input, the same bake (on one GPU and
// driver).
std::string bakeKey(const BakeParams& params, const gpu::IncludeOptions& overrides = {});

// A bake with its key: whoever would bake the same input with the same key may take the result
// instead (isBakeOf, Baker::adopt).
struct KeyedBake {
  std::string key;
  BakeResult result;
};

// Whether `bake` is what a bake with `key` of `equirect` gives: the same key and, bit for bit, the
// same input texels (a bake keeps its input at the start of its buffer, BakeLayout::equirect).
bool isBakeOf(const KeyedBake& bake, const std::string& key, const Image& equirect);

class Baker {
 public:
  // Compiles the bake kernels; `overrides` replace included files (mutants). ShaderError if a
  // kernel does not compile.
  explicit Baker(const BakeParams& params, const gpu::IncludeOptions& overrides = {});
  // `progress` advances by one after each of kBakeStages, relabelled with the next one (its
  // phase is the caller's to start and finish).
  BakeResult bake(const Image& equirect, util::Progress& progress = util::silentProgress());

  // Binds the environment buffer of the last bake, still on the GPU, where ibl/cubemap.glsl
  // reads and writes it (binding and texture unit PBR_ENV_BINDING), for shading kernels.
  void bindEnvironment() const;
  // Takes `result` as the last bake, without baking: its texels go into the environment buffer
  // and are bound as bindEnvironment does. For a result baked from the same kernel sources and
  // parameters (bakeKernelSources), which this bake would repeat texel for texel.
  void adopt(const BakeResult& result);
  // bakeKey of this baker's parameters and kernels, from the sources it compiled.
  const std::string& key() const { return key_; }

 private:
  void sizeEnvironment(int64_t texels);  // env_ and its view, for `texels` texels

  BakeParams params_;
  std::map<std::string, gpu::Program> programs_;
  gpu::StorageBuffer env_, sequence_;
  gpu::TextureBufferView env_view_;
  std::string watchdog_name_;  // the bake kernels, or the stand-ins for them
  std::string key_;
  int64_t env_texels_ = 0;
};

BakeLayout bakeLayout(const BakeParams& params, int equirect_width, int equirect_height);

}  // namespace pbrcheck::ibl
