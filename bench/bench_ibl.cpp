// The IBL bake, each side: the GPU's stages (compute kernels on llvmpipe, or --gpu-device's
// GPU) and the double-precision reference computing the same estimators, on every core (oneTBB)
// and naively on one. GPU times are the stage's wall time with glFinish, from a real bake
// (Google Benchmark's manual time); llvmpipe compiles a kernel on its first dispatch, so a warm-up
// bake runs first.
//   Gpu/dfg/128, /512            the DFG table, 1024 samples per texel
//   Gpu/prefilter/256            five levels 256 .. 16, 1024 samples (tables and levels 1..4)
//   Gpu/irradiance/32            the 32^2 irradiance cube from the 64^2 source level
//   Gpu/bake                     the whole default bake (upload and readback included)
//   Reference/dfg/128, /512      the same table in double; .../naive on one thread
//   Reference/prefilter/256      levels 1..4 in double from the GPU's source pyramid; .../naive
//   Reference/irradiance/32      the same convolution in double
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cstdio>
#include <map>
#include <memory>

#include "gpu/context.h"
#include "ibl/bake.h"
#include "ibl/environments.h"
#include "reference/cube_sampling.h"
#include "reference/dfg.h"
#include "reference/irradiance.h"
#include "reference/prefilter.h"

namespace pbrcheck {
namespace {

std::unique_ptr<gpu::Context> g_context;

const Image& sky() {
  static const Image img = ibl::builtinEnvironment("sky", 1024, 512);
  return img;
}

// A bake with `params`, warmed up, cached: its timings and buffers feed the benchmarks.
const ibl::BakeResult& bakeWith(const ibl::BakeParams& params, const std::string& key) {
  static std::map<std::string, ibl::BakeResult> cache;
  auto it = cache.find(key);
  if (it == cache.end()) {
    ibl::Baker baker(params);
    baker.bake(sky());  // kernels compile on first dispatch
    it = cache.emplace(key, baker.bake(sky())).first;
  }
  return it->second;
}

double stageMs(const ibl::BakeResult& r, const std::string& stage) {
  double ms = 0.0;
  for (const auto& t : r.timings)
    if (t.stage == stage) ms += t.ms;
  return ms;
}

// Runs the stage's bake for every iteration and reports the stage's own time.
void gpuStage(benchmark::State& state, ibl::BakeParams params,
              const std::vector<std::string>& stages, int64_t items) {
  ibl::Baker baker(params);
  baker.bake(sky());
  for (auto _ : state) {
    const auto r = baker.bake(sky());
    double ms = 0.0;
    for (const auto& s : stages) ms += s == "total" ? r.total_ms : stageMs(r, s);
    state.SetIterationTime(ms / 1e3);
  }
  state.counters["samples_per_second"] =
      benchmark::Counter(static_cast<double>(items), benchmark::Counter::kIsIterationInvariantRate);
}

ibl::BakeParams dfgOnly(int size) {
  ibl::BakeParams p;
  p.size = 2;
  p.levels = 1;
  p.irradiance_size = 1;
  p.irradiance_source_size = 1;
  p.dfg_size = size;
  return p;
}

int64_t prefilterSamples(const ibl::BakeResult& r) {
  int64_t n = 0;
  for (int l = 1; l < r.params.levels; ++l) {
    const int64_t s = r.layout.prefiltered.levelSize(l);
    n += 6 * s * s * r.table_count[static_cast<size_t>(l)];
  }
  return n;
}

void BM_GpuDfg(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  gpuStage(state, dfgOnly(n), {"dfg"}, int64_t{n} * n * 1024);
}
BENCHMARK(BM_GpuDfg)->Name("Gpu/dfg")->Arg(128)->Arg(512)->UseManualTime()->Unit(
    benchmark::kMillisecond);

void BM_GpuPrefilter(benchmark::State& state) {
  const ibl::BakeParams p;
  gpuStage(state, p, {"prefilter-tables", "prefilter"}, prefilterSamples(bakeWith(p, "default")));
}
BENCHMARK(BM_GpuPrefilter)
    ->Name("Gpu/prefilter/256")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_GpuIrradiance(benchmark::State& state) {
  const ibl::BakeParams p;
  gpuStage(state, p, {"irradiance"}, int64_t{6} * 32 * 32 * 6 * 64 * 64);
}
BENCHMARK(BM_GpuIrradiance)
    ->Name("Gpu/irradiance/32")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_GpuBake(benchmark::State& state) {
  const ibl::BakeParams p;
  gpuStage(state, p, {"total"}, 1);
  state.counters.erase("samples_per_second");
}
BENCHMARK(BM_GpuBake)
    ->Name("Gpu/bake")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// The DFG table in double, texel by texel, in parallel or on one thread.
void dfgTable(int n, const std::vector<glm::vec4>& seq, bool parallel,
              std::vector<glm::dvec2>& out) {
  const ref::BrdfModel model;
  out.resize(static_cast<size_t>(n) * n);
  auto texel = [&](int64_t k) {
    const double NoV = (k % n + 0.5) / n, r = (k / n + 0.5) / n;
    const auto AB = ref::integrateDFG(NoV, r, seq, 1024, ref::DfgGeometry::kSmithSchlickIbl, model);
    out[static_cast<size_t>(k)] = {AB.x, AB.y};
  };
  if (parallel)
    tbb::parallel_for(int64_t{0}, int64_t{n} * n, texel);
  else
    for (int64_t k = 0; k < int64_t{n} * n; ++k) texel(k);
}

void BM_ReferenceDfg(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool parallel = state.range(1) != 0;
  const auto& seq = bakeWith(dfgOnly(8), "dfg").dfg_sequence;
  std::vector<glm::dvec2> out;
  for (auto _ : state) dfgTable(n, seq, parallel, out);
  state.counters["samples_per_second"] = benchmark::Counter(
      static_cast<double>(int64_t{n} * n * 1024), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReferenceDfg)
    ->Name("Reference/dfg")
    ->ArgNames({"size", "parallel"})
    ->Args({128, 1})
    ->Args({128, 0})
    ->Args({512, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ReferencePrefilter(benchmark::State& state) {
  const bool parallel = state.range(0) != 0;
  const auto& r = bakeWith(ibl::BakeParams{}, "default");
  const auto& L = r.layout;
  for (auto _ : state) {
    for (int level = 1; level < r.params.levels; ++level) {
      const int n = L.prefiltered.levelSize(level);
      const int first = r.table_first[static_cast<size_t>(level)];
      const int count = r.table_count[static_cast<size_t>(level)];
      std::vector<ref::Vec3<double>> out(static_cast<size_t>(6) * n * n);
      auto texel = [&](int64_t k) {
        const int face = static_cast<int>(k / (int64_t{n} * n));
        const glm::dvec3 N = ref::cubeTexelDirection(face, static_cast<int>(k % n),
                                                     static_cast<int>((k / n) % n), n);
        out[static_cast<size_t>(k)] = ref::prefilterRadiance<double>(
            r.env, L.source, {N.x, N.y, N.z}, r.tables, first, count);
      };
      if (parallel)
        tbb::parallel_for(int64_t{0}, int64_t{6} * n * n, texel);
      else
        for (int64_t k = 0; k < int64_t{6} * n * n; ++k) texel(k);
      benchmark::DoNotOptimize(out.data());
    }
  }
  state.counters["samples_per_second"] = benchmark::Counter(
      static_cast<double>(prefilterSamples(r)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReferencePrefilter)
    ->Name("Reference/prefilter/256")
    ->ArgName("parallel")
    ->Arg(1)
    ->Arg(0)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ReferenceIrradiance(benchmark::State& state) {
  const auto& r = bakeWith(ibl::BakeParams{}, "default");
  const auto& L = r.layout;
  const int q = 2;  // the 64^2 level of a 256^2 source
  for (auto _ : state) {
    std::vector<ref::Vec3<double>> out(6 * 32 * 32);
    tbb::parallel_for(int64_t{0}, int64_t{6} * 32 * 32, [&](int64_t k) {
      const glm::dvec3 N =
          ref::cubeTexelDirection(static_cast<int>(k / 1024), static_cast<int>(k % 32),
                                  static_cast<int>((k / 32) % 32), 32);
      out[static_cast<size_t>(k)] =
          ref::irradianceOverPi<double>(r.env, L.source, q, {N.x, N.y, N.z}, L.irradiance_texels);
    });
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["samples_per_second"] = benchmark::Counter(
      6.0 * 32 * 32 * 6 * 64 * 64, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReferenceIrradiance)
    ->Name("Reference/irradiance/32")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace pbrcheck

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    pbrcheck::g_context = pbrcheck::gpu::Context::create({.device = std::nullopt, .debug = false});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ibl: %s\n", e.what());
    return 2;
  }
  const auto& info = pbrcheck::g_context->info();
  benchmark::AddCustomContext("gpu_renderer", info.renderer);
  benchmark::AddCustomContext("gpu_version", info.version);
  if (const char* t = std::getenv("LP_NUM_THREADS"))
    benchmark::AddCustomContext("LP_NUM_THREADS", t);
  benchmark::RunSpecifiedBenchmarks();
  pbrcheck::g_context.reset();
  benchmark::Shutdown();
  return 0;
}
