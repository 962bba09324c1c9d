// Cost against size, with the fitted exponent k of time = c size^k (least squares of log time on
// log size), so that a quadratic slip in a check shows as k near 2 rather than 1.
//   Growth/brdf_check/N   validate's BRDF stage: N configurations of the default sweep through the
//                         kernel and the bounded reference, every row's statistics (10^4 .. 10^7)
//   Growth/frame_check/P  the frame stage's pixel check: a recorded frame of P pixels and its
//                         reference, pixel by pixel (the check scene from 96 x 54 to 768 x 432)
// The exponents are printed after the table, one line per family.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "check/brdf_check.h"
#include "check/frame_check.h"
#include "check/frame_stage.h"
#include "check/sweep.h"
#include "gpu/context.h"

namespace pbrcheck {
namespace {

// Built once, released before the context.
std::unique_ptr<gpu::Context> g_context;
std::unique_ptr<check::BrdfKernel> g_kernel;
std::unique_ptr<render::Renderer> g_renderer;

void brdfCheck(benchmark::State& state, int64_t n) {
  if (!g_kernel) g_kernel = std::make_unique<check::BrdfKernel>(check::shippedBrdf());
  check::BrdfKernel& kernel = *g_kernel;
  check::SweepSpec sweep = check::defaultSweep();
  sweep.count = n;
  for (auto _ : state) {
    const auto rows =
        check::checkBrdf(kernel, sweep, {}, check::BrdfCheckOptions{}, util::silentProgress());
    benchmark::DoNotOptimize(rows.rows.data());
  }
  state.counters["configurations_per_second"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

void frameCheck(benchmark::State& state, int width, int height) {
  if (!g_renderer)
    g_renderer = std::make_unique<render::Renderer>(check::frameCheckScene(),
                                                    check::frameCheckRendererOptions());
  render::Renderer& renderer = *g_renderer;
  renderer.setFrameSize(width, height);
  for (auto _ : state) {
    const check::FrameComparison c = check::checkFrame(renderer.renderRecorded(), renderer);
    benchmark::DoNotOptimize(c.rows.data());
  }
  state.counters["pixels_per_second"] = benchmark::Counter(
      static_cast<double>(width) * height, benchmark::Counter::kIsIterationInvariantRate);
}

// Each family's (size, seconds) points, from the runs as they are reported.
class GrowthReporter : public benchmark::ConsoleReporter {
 public:
  GrowthReporter() : ConsoleReporter(OO_None) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.iterations == 0) continue;
      // "Growth/FAMILY/SIZE[/iterations:1]/real_time"
      const std::string name = r.benchmark_name();
      const auto second = name.find('/', name.find('/') + 1);
      const std::string family = name.substr(0, second);
      const double size = std::stod(name.substr(second + 1));
      points_[family].push_back({std::log(size), std::log(r.GetAdjustedRealTime())});
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void printExponents() const {
    for (const auto& [family, p] : points_) {
      if (p.size() < 2) continue;
      double mx = 0, my = 0;
      for (const auto& [x, y] : p) mx += x, my += y;
      mx /= static_cast<double>(p.size());
      my /= static_cast<double>(p.size());
      double sxy = 0, sxx = 0;
      for (const auto& [x, y] : p) sxy += (x - mx) * (y - my), sxx += (x - mx) * (x - mx);
      std::printf("growth exponent %-20s %.3f over %zu sizes (%.3g .. %.3g)\n", family.c_str(),
                  sxy / sxx, p.size(), std::exp(p.front().first), std::exp(p.back().first));
    }
  }

 private:
  std::map<std::string, std::vector<std::pair<double, double>>> points_;
};

void registerAll() {
  for (int64_t n : {10'000, 100'000, 1'000'000, 10'000'000}) {
    auto* b = benchmark::RegisterBenchmark(("Growth/brdf_check/" + std::to_string(n)).c_str(),
                                           [n](benchmark::State& s) { brdfCheck(s, n); })
                  ->Unit(benchmark::kMillisecond)
                  ->UseRealTime();
    if (n >= 1'000'000) b->Iterations(1);  // seconds each
  }
  for (int scale : {1, 2, 4, 8})
    benchmark::RegisterBenchmark(
        ("Growth/frame_check/" + std::to_string(96 * scale * 54 * scale)).c_str(),
        [scale](benchmark::State& s) { frameCheck(s, 96 * scale, 54 * scale); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

}  // namespace
}  // namespace pbrcheck

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    pbrcheck::g_context = pbrcheck::gpu::Context::create({.device = std::nullopt, .debug = false});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_growth: %s\n", e.what());
    return 2;
  }
  benchmark::AddCustomContext("gpu_renderer", pbrcheck::g_context->info().renderer);
  pbrcheck::registerAll();
  pbrcheck::GrowthReporter reporter;  // plain text: its lines go to logs
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printExponents();
  benchmark::Shutdown();
  pbrcheck::g_kernel.reset();
  pbrcheck::g_renderer.reset();
  pbrcheck::g_context.reset();
  return 0;
}
