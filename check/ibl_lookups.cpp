// The shading-time lookups of ibl/ibl.glsl on the GPU (check/kernels/ibl_terms.comp) and their
// rows against the reference (check/ibl_check.h).
#include <functional>

#include "check/ibl_check.h"
#include "check/ibl_rows.h"
#include "gpu/buffer.h"
#include "gpu/gl_faults.h"
#include "gpu/shader_library.h"
#include "gpu/watchdog.h"

namespace pbrcheck::check {

using namespace ibl_rows;

IblLookupKernel::IblLookupKernel(const gpu::IncludeOptions& overrides)
    : program_(gpu::Program::compute(
          gpu::loadProjectShader("check/kernels/ibl_terms.comp", overrides))) {}

std::vector<IblGpuResult> IblLookupKernel::run(const std::vector<BrdfSample>& samples,
                                               const ibl::BakeResult& bake, const ibl::Baker& baker,
                                               bool energy) {
  const gpu::WatchdogScope watchdog("ibl/ibl.glsl (the IBL lookup kernel)");
  const auto in = gpu::StorageBuffer::from(std::span<const BrdfSample>(samples));
  gpu::StorageBuffer out(samples.size() * sizeof(IblGpuResult));
  in.bindBase(0);
  out.bindBase(1);
  baker.bindEnvironment();
  const GLuint p = program_.id();
  auto set = [&](const char* name, int v) {
    glProgramUniform1i(p, glGetUniformLocation(p, name), v);
  };
  const auto& L = bake.layout;
  set("u_ibl.prefiltered.offset", static_cast<int>(L.prefiltered.offset));
  set("u_ibl.prefiltered.size", L.prefiltered.size);
  set("u_ibl.prefiltered.levels", L.prefiltered.levels);
  set("u_ibl.irradiance.offset", static_cast<int>(L.irradiance.offset));
  set("u_ibl.irradiance.size", L.irradiance.size);
  set("u_ibl.irradiance.levels", L.irradiance.levels);
  set("u_ibl.dfg.offset", static_cast<int>(L.dfg.offset));
  set("u_ibl.dfg.width", L.dfg.width);
  set("u_ibl.dfg.height", L.dfg.height);
  set("u_ibl.lodMapping", static_cast<int>(bake.params.lod_mapping));
  set("u_ibl.dfgForm", static_cast<int>(bake.params.dfg_form));
  set("u_ibl.energyCompensation", energy ? 1 : 0);
  glProgramUniform1ui(p, glGetUniformLocation(p, "u_count"), static_cast<GLuint>(samples.size()));
  glUseProgram(p);
  const GLuint groups = static_cast<GLuint>((samples.size() + 63) / 64);
  const GLuint x = std::max<GLuint>(1, std::min<GLuint>(groups, 65535u));
  glDispatchCompute(x, (groups + x - 1) / x, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glUseProgram(0);
  auto results = out.read<IblGpuResult>(samples.size());
  gpu::checkGlFaults("glDispatchCompute of the IBL lookup kernel (ibl/ibl.glsl)");
  return results;
}

std::vector<Row> compareLookups(const std::vector<BrdfSample>& samples,
                                const std::vector<IblGpuResult>& gpu, const ibl::BakeResult& bake,
                                bool energy, const ref::BrdfModel& model,
                                const std::string& group) {
  const ref::EnvTexels& env = bake.env;
  ref::IblEnvironment e = bake.environment();
  e.energy_compensation = energy;
  // A row per lookup: the GPU's values and the reference's, on the sample's material and the
  // GPU's own R and NoV (the lookups' inputs).
  using Lookup = std::function<void(const IblGpuResult&, const ref::SceneVectors<G>&,
                                    const ref::MatProps<G>&, TermAccumulator&, int64_t)>;
  struct LookupRow {
    std::string name;
    std::vector<std::string> components;
    Lookup add;
  };
  const LookupRow dfg{
      "sampleDFG",
      {"A", "B", "lod"},
      [&](const auto& g, const auto& sv, const auto& mat, auto& acc, int64_t i) {
        const auto AB = ref::sampleDFG(env, e, sv.NoV, mat.roughness);
        acc.add(i, 0, g.dfg.x, AB.x);
        acc.add(i, 1, g.dfg.y, AB.y);
        acc.add(i, 2, g.dfg.z,
                ref::roughnessToLod(mat.roughness, e.prefiltered.levels, e.lod_mapping));
      }};
  const std::string suffix = energy ? " (compensated)" : "";
  const LookupRow specular{
      "iblSpecularColor" + suffix, kRgb,
      [&](const auto& g, const auto& sv, const auto& mat, auto& acc, int64_t i) {
        const auto AB = ref::sampleDFG(env, e, sv.NoV, mat.roughness);
        addRgb(acc, i, g.specular, ref::iblSpecularColor(e, ref::computeF0(mat, model), AB));
      }};
  const LookupRow prefiltered{
      "samplePrefiltered", kRgb,
      [&](const auto& g, const auto& sv, const auto& mat, auto& acc, int64_t i) {
        addRgb(acc, i, g.prefiltered, ref::samplePrefiltered(env, e, sv.R, mat.roughness));
      }};
  const LookupRow irradiance{"sampleIrradiance", kRgb,
                             [&](const auto& g, const auto& sv, const auto&, auto& acc, int64_t i) {
                               addRgb(acc, i, g.irradiance, ref::sampleIrradiance(env, e, sv.N));
                             }};
  const LookupRow ibl{"computeIBL" + suffix, kRgb,
                      [&](const auto& g, const auto& sv, const auto& mat, auto& acc, int64_t i) {
                        addRgb(acc, i, g.ibl, ref::computeIBL(env, sv, mat, e, model));
                      }};
  // With compensation only iblSpecularColor and computeIBL change.
  const std::vector<const LookupRow*> rows =
      energy ? std::vector<const LookupRow*>{&specular, &ibl}
             : std::vector<const LookupRow*>{&dfg, &specular, &prefiltered, &irradiance, &ibl};
  std::vector<Row> out;
  for (const LookupRow* r : rows) {
    const TermAccumulator acc =
        accumulate(r->name, r->components, static_cast<int64_t>(samples.size()),
                   [&](int64_t i, TermAccumulator& a) {
                     const BrdfSample& s = samples[static_cast<size_t>(i)];
                     const IblGpuResult& g = gpu[static_cast<size_t>(i)];
                     ref::SceneVectors<G> sv;
                     sv.N = vec3Of<G>(s.N);
                     sv.R = vec3Of<G>(g.R_NoV);
                     sv.NoV = G(double(g.R_NoV.w));
                     r->add(g, sv, materialOf<G>(s), a, i);
                   });
    out.push_back(
        makeRow(acc, group, [](int64_t i) { return "sweep sample " + std::to_string(i); }));
  }
  return out;
}

}  // namespace pbrcheck::check
