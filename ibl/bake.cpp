#include "ibl/bake.h"

#include <epoxy/gl.h>

#include <bit>
#include <cassert>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "gpu/gl_faults.h"
#include "gpu/shader_library.h"
#include "gpu/watchdog.h"
#include "ibl/bake_output.h"
#include "ibl/sample_sequence.h"
#include "io/error.h"
#include "reference/cubemap.h"

namespace pbrcheck::ibl {
namespace {

constexpr GLuint kEnvBinding = 4, kSequenceBinding = 5;

bool isPowerOfTwo(int x) { return x > 0 && (x & (x - 1)) == 0; }

// bakeKey of kernels already loaded.
std::string keyOf(const BakeParams& params,
                  const std::vector<std::pair<std::string, gpu::ShaderSource>>& kernels) {
  std::string key = bakeParamsJson(params).dump();
  for (const auto& [name, source] : kernels)
    key.append("\n").append(name).append("\n").append(source.text);
  return key;
}

void setUniform(const gpu::Program& p, const std::string& name, int v) {
  glProgramUniform1i(p.id(), glGetUniformLocation(p.id(), name.c_str()), v);
}
void setUniform(const gpu::Program& p, const std::string& name, float v) {
  glProgramUniform1f(p.id(), glGetUniformLocation(p.id(), name.c_str()), v);
}
void setPyramid(const gpu::Program& p, const std::string& name, const ref::PyramidLayout& l) {
  setUniform(p, name + ".offset", static_cast<int>(l.offset));
  setUniform(p, name + ".size", l.size);
  setUniform(p, name + ".levels", l.levels);
}

void dispatch(const gpu::Program& p, int x, int y, int z, int local_x, int local_y) {
  glUseProgram(p.id());
  glDispatchCompute(static_cast<GLuint>((x + local_x - 1) / local_x),
                    static_cast<GLuint>((y + local_y - 1) / local_y), static_cast<GLuint>(z));
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                  GL_BUFFER_UPDATE_BARRIER_BIT);
}

class StageClock {
 public:
  StageClock(std::vector<StageTiming>& out, util::Progress& progress)
      : out_(out), progress_(progress) {
    progress_.relabel(std::string("bake: ") + kBakeStages[0]);
  }
  void mark(const std::string& stage) {
    glFinish();
    gpu::checkGlFaults("the IBL bake's " + stage + " stage");
    const auto now = std::chrono::steady_clock::now();
    assert(out_.size() < kBakeStages.size() && stage == kBakeStages[out_.size()]);
    out_.push_back({stage, std::chrono::duration<double, std::milli>(now - last_).count()});
    last_ = now;
    progress_.advance();
    if (out_.size() < kBakeStages.size())
      progress_.relabel(std::string("bake: ") + kBakeStages[out_.size()]);
  }

 private:
  std::vector<StageTiming>& out_;
  util::Progress& progress_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

double BakeParams::levelRoughness(int level) const {
  const double lod = levels > 1 ? static_cast<double>(level) / (levels - 1) : 0.0;
  return lod_mapping == ref::LodMapping::kFilament ? 1.0 - std::sqrt(1.0 - lod) : lod;
}

int BakeParams::sourceLevels() const { return std::bit_width(static_cast<unsigned>(size)); }

int BakeParams::irradianceSourceLevel() const {
  return std::countr_zero(static_cast<unsigned>(size)) -
         std::countr_zero(static_cast<unsigned>(irradiance_source_size));
}

std::string BakeParams::validate() const {
  if (!isPowerOfTwo(size) || size < 2 || size > 4096)
    return "size must be a power of two in [2, 4096], not " + std::to_string(size);
  // Compared with the number of levels the size has, not by shifting: size >> (levels - 1) is
  // undefined for levels - 1 of 32 or more (and 33 passed).
  if (levels < 1 || levels > sourceLevels())
    return "levels must be in [1, " + std::to_string(sourceLevels()) + "] for size " +
           std::to_string(size);
  if (samples < 1 || samples > kMaxShaderLoopIterations)
    return "samples must be in [1, " + std::to_string(kMaxShaderLoopIterations) + "]";
  if (dfg_samples < 1 || dfg_samples > kMaxShaderLoopIterations)
    return "DFG samples must be in [1, " + std::to_string(kMaxShaderLoopIterations) + "]";
  if (dfg_size < 2 || dfg_size > 4096) return "DFG size must be in [2, 4096]";
  if (!isPowerOfTwo(irradiance_source_size) || irradiance_source_size > size)
    return "the irradiance source size must be a power of two no larger than size";
  if (6 * irradiance_source_size * irradiance_source_size > kMaxShaderLoopIterations)
    return "the irradiance source size must be at most 64: the convolution loops over its 6 n^2 "
           "texels, and llvmpipe ends a loop after 65535 iterations";
  if (irradiance_size < 1 || irradiance_size > 512) return "irradiance size must be in [1, 512]";
  if (!(fis_k >= 1.0) || fis_k > 1e6) return "the FIS bias K must be in [1, 1e6]";
  return "";
}

BakeLayout bakeLayout(const BakeParams& p, int width, int height) {
  BakeLayout l;
  int64_t at = 0;
  l.equirect = {at, width, height};
  at += int64_t{width} * height;
  for (int k = 0; k < p.sourceLevels(); ++k) {
    l.solid_angles.push_back(at);
    const int64_t n = p.size >> k;
    at += n * n;
  }
  l.irradiance_texels = at;
  at += int64_t{6} * p.irradiance_source_size * p.irradiance_source_size;
  l.source = {p.size, p.sourceLevels(), at};
  at += l.source.texelCount();
  l.prefiltered = {p.size, p.levels, at};
  at += l.prefiltered.texelCount();
  l.irradiance = {p.irradiance_size, 1, at};
  at += l.irradiance.texelCount();
  l.dfg = {at, p.dfg_size, p.dfg_size};
  at += int64_t{p.dfg_size} * p.dfg_size;
  l.table_scratch = at;
  at += int64_t{p.levels} * p.samples;
  l.total = at;
  return l;
}

ref::IblEnvironment BakeResult::environment() const {
  ref::IblEnvironment e;
  e.prefiltered = layout.prefiltered;
  e.irradiance = layout.irradiance;
  e.dfg = layout.dfg;
  e.lod_mapping = params.lod_mapping;
  e.dfg_form = params.dfg_form;
  return e;
}

void Baker::sizeEnvironment(int64_t texels) {
  if (env_texels_ == texels)
    return;  // the buffer is kept from one bake to the next of the same size
  env_ = gpu::StorageBuffer(static_cast<size_t>(texels) * sizeof(glm::vec4));
  env_view_ = gpu::TextureBufferView(env_, GL_RGBA32F);
  env_texels_ = texels;
}

void Baker::bindEnvironment() const {
  env_.bindBase(kEnvBinding);
  env_view_.bindUnit(kEnvBinding);
}

Baker::Baker(const BakeParams& params, const gpu::IncludeOptions& overrides) : params_(params) {
  for (const auto& [name, file] : overrides.overrides)
    watchdog_name_ +=
        (watchdog_name_.empty() ? "" : ", ") + file.display_name + " (for " + name + ")";
  if (watchdog_name_.empty()) watchdog_name_ = "the IBL bake kernels (ibl/bake/)";
  if (const std::string problem = params.validate(); !problem.empty())
    throw InputError("bake parameters: " + problem);
  const auto kernels = bakeKernelSources(params, overrides);
  for (const auto& [name, source] : kernels) programs_[name] = gpu::Program::compute(source);
  key_ = keyOf(params, kernels);
}

std::vector<std::pair<std::string, gpu::ShaderSource>> bakeKernelSources(
    const BakeParams& params, const gpu::IncludeOptions& overrides) {
  std::vector<std::pair<std::string, gpu::ShaderSource>> kernels;
  for (const char* name : {"equirect_to_cube", "downsample", "cube_borders", "prefilter_table",
                           "prefilter", "irradiance", "dfg"}) {
    gpu::IncludeOptions options = overrides;
    if (std::string(name) == "dfg" &&
        params.dfg_geometry == ref::DfgGeometry::kSmithGgxHeightCorrelated)
      options.defines.push_back("DFG_GEOMETRY 1");
    kernels.emplace_back(
        name, gpu::loadProjectShader(std::string("ibl/bake/") + name + ".comp", options));
  }
  return kernels;
}

std::string bakeKey(const BakeParams& params, const gpu::IncludeOptions& overrides) {
  return keyOf(params, bakeKernelSources(params, overrides));
}

bool isBakeOf(const KeyedBake& bake, const std::string& key, const Image& equirect) {
  const BakeLayout& L = bake.result.layout;
  if (bake.key != key || L.equirect.width != equirect.width ||
      L.equirect.height != equirect.height || equirect.channels < 3)
    return false;
  // Compared by their bits, as Baker::bake uploads them (rgb of each texel, row by row).
  const auto same = [](float a, float b) {
    return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b);
  };
  for (int y = 0; y < equirect.height; ++y)
    for (int x = 0; x < equirect.width; ++x) {
      const glm::vec4& t =
          bake.result.env[static_cast<size_t>(L.equirect.offset + int64_t{y} * equirect.width + x)];
      if (!same(t.x, equirect.at(x, y, 0)) || !same(t.y, equirect.at(x, y, 1)) ||
          !same(t.z, equirect.at(x, y, 2)))
        return false;
    }
  return true;
}

void Baker::adopt(const BakeResult& result) {
  const int64_t total = result.layout.total;
  if (static_cast<int64_t>(result.env.size()) != total)
    throw std::logic_error("Baker::adopt: the result holds " + std::to_string(result.env.size()) +
                           " texels, its layout " + std::to_string(total));
  sizeEnvironment(total);
  env_.upload(result.env.data(), result.env.size() * sizeof(glm::vec4));
  bindEnvironment();
}

BakeResult Baker::bake(const Image& equirect, util::Progress& progress) {
  const gpu::WatchdogScope watchdog(watchdog_name_);
  if (equirect.channels < 3) throw InputError("bake: the environment image needs RGB channels");
  BakeResult r;
  r.params = params_;
  r.layout = bakeLayout(params_, equirect.width, equirect.height);
  const BakeLayout& L = r.layout;
  const auto t0 = std::chrono::steady_clock::now();
  StageClock clock(r.timings, progress);

  // Inputs, at the start of the buffer: the image, the texel solid angles of every source level,
  // and the directions and solid angles of the irradiance source's texels, in double, rounded once.
  std::vector<glm::vec4> host(static_cast<size_t>(L.source.offset), glm::vec4(0.0f));
  for (int y = 0; y < equirect.height; ++y)
    for (int x = 0; x < equirect.width; ++x)
      host[static_cast<size_t>(int64_t{y} * equirect.width + x)] = {
          equirect.at(x, y, 0), equirect.at(x, y, 1), equirect.at(x, y, 2), 1.0f};
  for (int k = 0; k < params_.sourceLevels(); ++k) {
    const int n = params_.size >> k;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        host[static_cast<size_t>(L.solid_angles[static_cast<size_t>(k)] + int64_t{j} * n + i)].x =
            static_cast<float>(ref::cubeTexelSolidAngle(i, j, n));
  }
  {
    const int n = params_.irradiance_source_size;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const glm::dvec3 d = ref::cubeTexelDirection(f, i, j, n);
          host[static_cast<size_t>(L.irradiance_texels + (int64_t{f} * n + j) * n + i)] = {
              static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z),
              static_cast<float>(ref::cubeTexelSolidAngle(i, j, n))};
        }
  }
  GLint max_texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
  if (L.total > max_texels)
    throw InputError("bake: the environment needs " + std::to_string(L.total) +
                     " texels, more than this GPU's texture buffers hold (" +
                     std::to_string(max_texels) + "); use a smaller size or image");
  sizeEnvironment(L.total);
  env_.upload(host.data(), host.size() * sizeof(glm::vec4));
  bindEnvironment();
  r.sequence = hammersleySequence(params_.samples);
  r.dfg_sequence = hammersleySequence(params_.dfg_samples);
  sequence_ = gpu::StorageBuffer::from(std::span<const glm::vec4>(r.sequence));
  sequence_.bindBase(kSequenceBinding);
  clock.mark("upload");

  // Source pyramid: level 0 from the image, then each level from the one above; borders after each.
  const gpu::Program& borders = programs_.at("cube_borders");
  auto fillBorders = [&](const ref::PyramidLayout& p, int level) {
    setPyramid(borders, "u_pyramid", p);
    setUniform(borders, "u_level", level);
    const int n = p.levelSize(level) + 2;
    dispatch(borders, n, n, 6, 8, 8);
  };
  const gpu::Program& toCube = programs_.at("equirect_to_cube");
  setUniform(toCube, "u_src.offset", static_cast<int>(L.equirect.offset));
  setUniform(toCube, "u_src.width", L.equirect.width);
  setUniform(toCube, "u_src.height", L.equirect.height);
  setPyramid(toCube, "u_dst", L.source);
  dispatch(toCube, params_.size, params_.size, 6, 8, 8);
  fillBorders(L.source, 0);
  clock.mark("equirect-to-cube");
  const gpu::Program& down = programs_.at("downsample");
  setPyramid(down, "u_pyramid", L.source);
  for (int k = 0; k + 1 < L.source.levels; ++k) {
    setUniform(down, "u_level", k);
    setUniform(down, "u_solidAngles", static_cast<int>(L.solid_angles[static_cast<size_t>(k)]));
    const int half = std::max(1, L.source.levelSize(k) / 2);
    dispatch(down, half, half, 6, 8, 8);
    fillBorders(L.source, k + 1);
  }
  clock.mark("source-pyramid");

  // Prefiltered level 0 is the source's level 0 (roughness 0 reads it exactly).
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glCopyNamedBufferSubData(env_.id(), env_.id(), L.source.levelOffset(0) * sizeof(glm::vec4),
                           L.prefiltered.levelOffset(0) * sizeof(glm::vec4),
                           (L.source.levelOffset(1) - L.source.levelOffset(0)) * sizeof(glm::vec4));
  // Sample tables of levels 1..: computed on the GPU, compacted to NoL > 0 (zero weight) here.
  const gpu::Program& table = programs_.at("prefilter_table");
  for (int level = 1; level < params_.levels; ++level) {
    setUniform(table, "u_roughness", static_cast<float>(params_.levelRoughness(level)));
    setUniform(table, "u_count", params_.samples);
    setUniform(table, "u_sourceSize", static_cast<float>(params_.size));
    setUniform(table, "u_fisK", static_cast<float>(params_.fis_k));
    setUniform(table, "u_out",
               static_cast<int>(L.table_scratch + int64_t{level} * params_.samples));
    dispatch(table, params_.samples, 1, 1, 64, 1);
  }
  r.raw_tables.resize(static_cast<size_t>(params_.levels) * params_.samples);
  glGetNamedBufferSubData(env_.id(), L.table_scratch * sizeof(glm::vec4),
                          r.raw_tables.size() * sizeof(glm::vec4), r.raw_tables.data());
  r.table_first.assign(static_cast<size_t>(params_.levels), 0);
  r.table_count.assign(static_cast<size_t>(params_.levels), 0);
  for (int level = 1; level < params_.levels; ++level) {
    r.table_first[static_cast<size_t>(level)] = static_cast<int>(r.tables.size());
    for (int i = 0; i < params_.samples; ++i) {
      const glm::vec4& s = r.raw_tables[static_cast<size_t>(level * params_.samples + i)];
      if (s.z > 0.0f) r.tables.push_back(s);
    }
    r.table_count[static_cast<size_t>(level)] =
        static_cast<int>(r.tables.size()) - r.table_first[static_cast<size_t>(level)];
  }
  // The compacted tables replace the raw ones in the scratch texels: the kernel reads them
  // through the texture buffer, whose fetches llvmpipe runs faster than storage-buffer loads.
  glNamedBufferSubData(env_.id(), L.table_scratch * sizeof(glm::vec4),
                       r.tables.size() * sizeof(glm::vec4), r.tables.data());
  clock.mark("prefilter-tables");

  const gpu::Program& prefilter = programs_.at("prefilter");
  setPyramid(prefilter, "u_source", L.source);
  setPyramid(prefilter, "u_dst", L.prefiltered);
  fillBorders(L.prefiltered, 0);
  for (int level = 1; level < params_.levels; ++level) {
    setUniform(prefilter, "u_level", level);
    setUniform(prefilter, "u_first",
               static_cast<int>(L.table_scratch) + r.table_first[static_cast<size_t>(level)]);
    setUniform(prefilter, "u_count", r.table_count[static_cast<size_t>(level)]);
    const int n = L.prefiltered.levelSize(level);
    dispatch(prefilter, n, n, 6, 8, 8);
    fillBorders(L.prefiltered, level);
  }
  clock.mark("prefilter");

  const gpu::Program& irradiance = programs_.at("irradiance");
  setPyramid(irradiance, "u_source", L.source);
  setUniform(irradiance, "u_sourceLevel", params_.irradianceSourceLevel());
  setUniform(irradiance, "u_texels", static_cast<int>(L.irradiance_texels));
  setPyramid(irradiance, "u_dst", L.irradiance);
  dispatch(irradiance, params_.irradiance_size, params_.irradiance_size, 6, 8, 8);
  fillBorders(L.irradiance, 0);
  clock.mark("irradiance");

  const gpu::Program& dfg = programs_.at("dfg");
  const auto dfg_sequence = gpu::StorageBuffer::from(std::span<const glm::vec4>(r.dfg_sequence));
  dfg_sequence.bindBase(kSequenceBinding);
  setUniform(dfg, "u_dst.offset", static_cast<int>(L.dfg.offset));
  setUniform(dfg, "u_dst.width", L.dfg.width);
  setUniform(dfg, "u_dst.height", L.dfg.height);
  setUniform(dfg, "u_count", params_.dfg_samples);
  setUniform(dfg, "u_form", static_cast<int>(params_.dfg_form));
  dispatch(dfg, params_.dfg_size, params_.dfg_size, 1, 8, 8);
  sequence_.bindBase(kSequenceBinding);
  clock.mark("dfg");

  // The inputs are already here; the GPU's part of the buffer comes back.
  r.env = std::move(host);
  r.env.resize(static_cast<size_t>(L.total));
  glGetNamedBufferSubData(env_.id(), L.source.offset * sizeof(glm::vec4),
                          (L.total - L.source.offset) * sizeof(glm::vec4),
                          r.env.data() + L.source.offset);
  clock.mark("readback");
  glUseProgram(0);
  r.total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace pbrcheck::ibl
