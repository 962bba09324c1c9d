#include "bench/calibration.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "bench/frame_benchmarks.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace pbrcheck::bench {
namespace {

// About 10 ms of dependent double arithmetic on this kind of machine: a fixed sequence (the
// logistic map mixed with a square root), kept from the optimiser.
void cpuWorkload(benchmark::State& state) {
  for (auto _ : state) {
    double x = 0.3;
    for (int i = 0; i < 2000000; ++i) x = 3.9 * x * (1.0 - x) * 0.5 + 0.5 * std::sqrt(x);
    benchmark::DoNotOptimize(x);
  }
}

std::unique_ptr<render::Renderer>& calibrationRenderer() {
  static std::unique_ptr<render::Renderer> r;
  return r;
}

}  // namespace

void registerCalibrationBenchmarks(int bake_size) {
  benchmark::RegisterBenchmark("Calibration/cpu", cpuWorkload)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Calibration/gl",
                               [bake_size](benchmark::State& state) {
                                 auto& r = calibrationRenderer();
                                 if (!r) {
                                   render::RendererOptions ro;  // the project's own shaders
                                   ro.bake.size = std::min(bake_size, 64);
                                   ro.bake.irradiance_source_size = ro.bake.size;
                                   ro.bake.irradiance_size = ro.bake.size / 2;
                                   r = std::make_unique<render::Renderer>(scene::defaultScene(),
                                                                          ro);
                                   r->setFrameSize(320, 180);
                                 }
                                 for (int k = 0; k < 3; ++k) r->renderTimed();
                                 for (auto _ : state)
                                   state.SetIterationTime(r->renderTimed() / 1e3);
                               })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

bool isCalibration(const std::string& name) { return name.rfind(kCalibrationPrefix, 0) == 0; }

MachineChange machineChange(const std::map<std::string, BenchmarkRuns>& baseline,
                            const std::map<std::string, BenchmarkRuns>& current) {
  MachineChange m;
  for (const auto& [name, then] : baseline) {
    if (!isCalibration(name)) continue;
    const auto now = current.find(name);
    if (now == current.end() || then.real_ns.empty() || now->second.real_ns.empty()) continue;
    const double c = median(now->second.real_ns) / median(then.real_ns) - 1.0;
    m.change[name] = c;
    m.largest = std::max(m.largest, std::abs(c));
    m.known = true;
  }
  return m;
}

void releaseCalibrationBenchmarks() { calibrationRenderer().reset(); }

}  // namespace pbrcheck::bench
