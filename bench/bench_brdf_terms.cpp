// Term evaluations per second, on each side of the BRDF cross-check.
//   Reference/double/*   the double-precision reference, one term over a batch, one core
//   Reference/bounded/all-terms/<isa>   every term in GlslFloat (value + fp32 bound) and its
//                        statistics, as `validate` runs it, on every core (oneTBB): one
//                        configuration at a time (scalar) and in the SIMD lanes this CPU has
//                        (check/reference_block.h); the fastest is what `validate` uses
//   Gpu/dispatch         the kernel alone: every term of every sample, glFinish, no transfer
//   Gpu/roundtrip        upload + dispatch + readback of the results (what `validate` pays)
// Counters: samples_per_second (one configuration) and terms_per_second (every row of
// check/brdf_terms.h the shipped shader defines).
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <unistd.h>

#include "check/brdf_check.h"
#include "check/reference_block.h"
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

// The whole comparison of `validate` for a batch whose GPU results are already in hand, with the
// reference evaluated by `isa`.
void BM_ReferenceBounded(benchmark::State& state, check::ReferenceIsa isa) {
  const auto& s = samples(kBatch);
  check::BrdfKernel kernel(check::shippedBrdf());
  const auto gpu = kernel.run(s);
  const check::ReferenceIsa had = check::setReferenceIsa(isa);
  for (auto _ : state) {
    check::BrdfComparer comparer(kernel.layout(), {});
    comparer.add(0, s, gpu);
    benchmark::DoNotOptimize(comparer.finish());
  }
  check::setReferenceIsa(had);
  setCounters(state, kBatch, termRows());
}

void registerReferenceBounded() {
  for (check::ReferenceIsa isa : check::availableReferenceIsas())
    benchmark::RegisterBenchmark(
        ("Reference/bounded/all-terms/" + std::string(check::name(isa))).c_str(),
        BM_ReferenceBounded, isa)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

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

// The console's table, and after it each side's configurations per second and their ratio: the
// fastest reference (what `validate` runs) against the GPU's round trip at its largest batch.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(isatty(fileno(stdout)) ? OO_Color : OO_None) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      // A run's own figure, or its median over --benchmark_repetitions.
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if ((r.run_type != Run::RT_Iteration && !median) || r.error_occurred) continue;
      const auto c = r.counters.find("samples_per_second");
      if (c == r.counters.end()) continue;
      const std::string name = r.run_name.str();
      if (name.rfind("Reference/bounded/", 0) == 0) reference_[name] = c->second.value;
      if (name.rfind("Gpu/roundtrip/", 0) == 0) gpu_ = {name, c->second.value};
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (reference_.empty()) return;
    const auto best =
        std::max_element(reference_.begin(), reference_.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    for (const auto& [name, rate] : reference_)
      std::printf("reference %-40s %8.3f M configurations/s\n", name.c_str(), rate / 1e6);
    if (gpu_.second > 0.0)
      std::printf("gpu       %-40s %8.3f M configurations/s: %.1fx the reference (%s)\n",
                  gpu_.first.c_str(), gpu_.second / 1e6, gpu_.second / best->second,
                  best->first.c_str());
  }

 private:
  std::map<std::string, double> reference_;
  std::pair<std::string, double> gpu_{"", 0.0};
};

}  // namespace
}  // namespace pbrcheck

int main(int argc, char** argv) {
  bool console = true;  // the ratio is printed after the console's table
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]).rfind("--benchmark_format=", 0) == 0)
      console = std::string(argv[i]) == "--benchmark_format=console";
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
  pbrcheck::registerReferenceBounded();
  if (console) {
    pbrcheck::RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
  } else {
    benchmark::RunSpecifiedBenchmarks();  // --benchmark_format's reporter
  }
  pbrcheck::g_context.reset();
  benchmark::Shutdown();
  return 0;
}
