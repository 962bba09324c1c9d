// Term evaluations per second, on each side of the BRDF cross-check.
//   Reference/double/*   the double-precision reference, one term over a batch, one core
//   Reference/bounded    every term in GlslFloat (value + fp32 bound), as `validate` runs it,
//                        on every core (oneTBB)
//   Gpu/dispatch         the kernel alone: every term of every sample, glFinish, no transfer
//   Gpu/roundtrip        upload + dispatch + readback of the results (what `validate` pays)
// Counters: samples_per_second (one configuration) and terms_per_second (every row of
// check/brdf_terms.h the shipped shader defines).
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <memory>

#include "check/brdf_check.h"
#include "check/sweep.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "reference/point_light.h"

namespace pbrcheck {
namespace {

// The rows of the shipped shader (check/brdf_terms.h).
int termRows() {
  static const int rows =
      static_cast<int>(check::BrdfKernel(check::shippedBrdf()).layout().terms.size());
  return rows;
}

std::unique_ptr<gpu::Context> g_context;

const std::vector<check::BrdfSample>& samples(int64_t n) {
  static std::map<int64_t, std::vector<check::BrdfSample>> cache;
  auto& s = cache[n];
  if (s.empty()) s = check::generateSamples(check::defaultSweep(), 0, n);
  return s;
}

void setCounters(benchmark::State& state, int64_t n, int terms) {
  state.counters["samples_per_second"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["terms_per_second"] = benchmark::Counter(
      static_cast<double>(n * terms), benchmark::Counter::kIsIterationInvariantRate);
}

struct DoubleInputs {
  std::vector<ref::Vec3<double>> N, V, L, P;
  std::vector<ref::MatProps<double>> mat;
  std::vector<ref::PointLight<double>> light;
};

const DoubleInputs& doubleInputs(int64_t n) {
  static DoubleInputs in;
  if (!in.N.empty()) return in;
  for (const auto& s : samples(n)) {
    in.N.push_back(check::vec3Of<double>(s.N));
    in.V.push_back(check::vec3Of<double>(s.V));
    in.L.push_back(check::vec3Of<double>(s.L));
    in.P.push_back(check::vec3Of<double>(s.P));
    in.mat.push_back(check::materialOf<double>(s));
    in.light.push_back(check::lightOf<double>(s));
  }
  return in;
}

constexpr int64_t kBatch = 1 << 16;

// One reference term over the batch; `term(i)` evaluates sample i.
template <class Term>
void referenceDouble(benchmark::State& state, Term term) {
  for (auto _ : state) {
    double sum = 0.0;
    for (int64_t i = 0; i < kBatch; ++i) sum += term(static_cast<size_t>(i));
    benchmark::DoNotOptimize(sum);
  }
  setCounters(state, kBatch, 1);
}

const ref::BrdfModel kModel;

void BM_ReferenceDouble_D(benchmark::State& state) {
  const auto& in = doubleInputs(kBatch);
  referenceDouble(state, [&](size_t i) {
    const auto sv = ref::computeSceneVectors(in.N[i], in.V[i], in.L[i], kModel);
    return ref::D_GGX(sv.NoH, in.mat[i].roughness, kModel);
  });
}
BENCHMARK(BM_ReferenceDouble_D)->Name("Reference/double/D")->Unit(benchmark::kMillisecond);

void BM_ReferenceDouble_Specular(benchmark::State& state) {
  const auto& in = doubleInputs(kBatch);
  referenceDouble(state, [&](size_t i) {
    const auto sv = ref::computeSceneVectors(in.N[i], in.V[i], in.L[i], kModel);
    return ref::specularBRDF(sv, in.mat[i], kModel).x;
  });
}
BENCHMARK(BM_ReferenceDouble_Specular)
    ->Name("Reference/double/specular")
    ->Unit(benchmark::kMillisecond);

void BM_ReferenceDouble_Radiance(benchmark::State& state) {
  const auto& in = doubleInputs(kBatch);
  referenceDouble(state, [&](size_t i) {
    return ref::shadePointLight(in.P[i], in.N[i], in.V[i], in.mat[i], in.light[i], kModel).x;
  });
}
BENCHMARK(BM_ReferenceDouble_Radiance)
    ->Name("Reference/double/radiance")
    ->Unit(benchmark::kMillisecond);

// The whole comparison of `validate` for a batch whose GPU results are already in hand.
void BM_ReferenceBounded(benchmark::State& state) {
  const auto& s = samples(kBatch);
  check::BrdfKernel kernel(check::shippedBrdf());
  const auto gpu = kernel.run(s);
  for (auto _ : state) {
    check::BrdfComparer comparer(kernel.layout(), {});
    comparer.add(0, s, gpu);
    benchmark::DoNotOptimize(comparer.finish());
  }
  setCounters(state, kBatch, termRows());
}
BENCHMARK(BM_ReferenceBounded)
    ->Name("Reference/bounded/all-terms")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_GpuDispatch(benchmark::State& state) {
  const int64_t n = state.range(0);
  const auto& s = samples(n);
  check::BrdfKernel kernel(check::shippedBrdf());
  kernel.run(s);  // uploads, and compiles the shader on first use
  const auto in = gpu::StorageBuffer::from(std::span<const check::BrdfSample>(s));
  gpu::StorageBuffer out(s.size() * sizeof(glm::vec4) * static_cast<size_t>(kernel.layout().slots));
  in.bindBase(0);
  out.bindBase(1);
  glUseProgram(kernel.program().id());
  glUniform1ui(kernel.program().uniform("u_count"), static_cast<GLuint>(n));
  const auto groups = static_cast<GLuint>((n + 63) / 64);
  for (auto _ : state) {
    glDispatchCompute(groups, 1, 1);
    glFinish();
  }
  setCounters(state, n, termRows());
}
BENCHMARK(BM_GpuDispatch)
    ->Name("Gpu/dispatch")
    ->Arg(1 << 16)
    ->Arg(1 << 18)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_GpuRoundtrip(benchmark::State& state) {
  const int64_t n = state.range(0);
  const auto& s = samples(n);
  check::BrdfKernel kernel(check::shippedBrdf());
  kernel.run(s);
  for (auto _ : state) benchmark::DoNotOptimize(kernel.run(s).data());
  setCounters(state, n, termRows());
}
BENCHMARK(BM_GpuRoundtrip)
    ->Name("Gpu/roundtrip")
    ->Arg(1 << 16)
    ->Arg(1 << 18)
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
    std::fprintf(stderr, "bench_brdf_terms: %s\n", e.what());
    return 2;
  }
  const auto& info = pbrcheck::g_context->info();
  benchmark::AddCustomContext("gpu_renderer", info.renderer);
  benchmark::AddCustomContext("gpu_version", info.version);
  benchmark::AddCustomContext("gpu_platform", info.platform);
  if (const char* t = std::getenv("LP_NUM_THREADS"))
    benchmark::AddCustomContext("LP_NUM_THREADS", t);
  benchmark::RunSpecifiedBenchmarks();
  pbrcheck::g_context.reset();
  benchmark::Shutdown();
  return 0;
}
