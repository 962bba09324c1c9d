// The power of `bench --ab` on a loaded machine (issue 12, item 6), against the stored-baseline
// mode. The program loads both cores with `stress-ng --cpu 2` (started here, stopped by its
// process group at the end), then times at 640x360 (Frame/all/r0.50/640x360):
//   A/A   the shipped shader against itself, `trials` times: a flagged change is a false alarm;
//   A/B   against a copy slowed by a calibrated +5% a frame (the point light evaluated again a
//         number of times fitted under the load): a REGRESSION is a detection.
// The stored-baseline mode does the same against a baseline of A recorded before the load (the
// Mann-Whitney U rule of bench --baseline over 6 repetitions of 0.1 s, at the same minimum
// change). Figures are Google Benchmark counters of one iteration.
//   build/bench/bench_ab_power [--trials=20] [--benchmark_...]
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench/ab_compare.h"
#include "bench/compare.h"
#include "gpu/context.h"
#include "gpu/shader_library.h"
#include "io/files.h"

namespace pbrcheck::bench {
namespace {

int g_trials = 20;
constexpr double kMinChange = 0.02;

// stress-ng in a process group of its own; the group is stopped when this goes.
class StressNg {
 public:
  explicit StressNg(int workers) {
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      const std::string n = std::to_string(workers);
      ::execlp("stress-ng", "stress-ng", "--cpu", n.c_str(), "--timeout", "3h", "--quiet",
               static_cast<char*>(nullptr));
      std::_Exit(127);
    }
    ::setpgid(pid_, pid_);
    ::usleep(500000);
    int status = 0;
    running_ = pid_ > 0 && ::waitpid(pid_, &status, WNOHANG) == 0;
  }
  ~StressNg() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
  }
  bool running() const { return running_; }

 private:
  pid_t pid_ = -1;
  bool running_ = false;
};

AbSide shipped(const std::string& label) { return {label, "BRDF file", {}, {}}; }

// ibl/pixel_color.glsl with the point light evaluated `lights` more times a pixel (shadePointLight,
// brdf/brdf.glsl, with the light moved by i·10⁻³ so that no two evaluations are the same), kept
// from the compiler: the frame's own BRDF again, about +4.8% of a frame a light here. Three
// slowdowns that did not work: a loop of sin (its share of a frame moved from +1.8% to +14.8% over
// a run under load); a share of the sphere shaded twice behind a branch (llvmpipe runs both sides
// of a branch under an execution mask, so the cost was +13% whatever the share); a loop of the
// specular D·V (LLVM's code for it changed with the count: 4 cost +1.6%, 8 +10.6%, 13 +2.1%).
AbSide slowed(int lights) {
  std::string text = readTextFile(gpu::shaderRoot() / "ibl/pixel_color.glsl");
  const std::string at = "  c.color = combineLighting(c.direct, c.ibl, mat);";
  const size_t where = text.find(at);
  if (where == std::string::npos) throw std::runtime_error("ibl/pixel_color.glsl changed");
  text.replace(where, at.size(),
               at + "\n  vec3 slow = vec3(0.0);\n  for (int i = 1; i <= " + std::to_string(lights) +
                   "; ++i) {\n    PointLight moved = light;\n"
                   "    moved.position += vec3(float(i) * 1e-3);\n"
                   "    slow += shadePointLight(P, N, V, mat, moved);\n  }\n"
                   "  c.color.rgb += slow * 1e-20;");
  AbSide s{"slowed (" + std::to_string(lights) + " more lights)",
           "shader folder",
           {"ibl/pixel_color.glsl"},
           {}};
  s.overrides.overrides["ibl/pixel_color.glsl"] = {"slowed pixel_color.glsl", text,
                                                   gpu::shaderRoot() / "ibl"};
  return s;
}

FrameCase theCase() {
  for (const auto& c : frameCases())
    if (c.name == "Frame/all/r0.50/640x360") return c;
  throw std::runtime_error("no Frame/all/r0.50/640x360");
}

AbResult compare(const AbSide& a, const AbSide& b, const gpu::GpuInfo& gpu, uint64_t seed,
                 double max_seconds = 60.0) {
  AbOptions o;
  o.min_change = kMinChange;
  o.max_seconds = max_seconds;
  o.seed = seed;
  o.bake_size = 64;
  return runAb(a, b, {theCase()}, gpu, o, util::silentProgress());
}

// The number of extra lights closest to +5% a frame, from the cost of two measured under the load
// the comparisons run under (at least one: a light costs about 5% here).
int calibrateFivePercent(const gpu::GpuInfo& gpu) {
  const double r = compare(shipped("A"), slowed(2), gpu, 1, 30.0).cases[0].ratio.estimate;
  const double per_light = std::max(r - 1.0, 1e-3) / 2.0;
  const int lights = std::clamp(static_cast<int>(std::lround(0.05 / per_light)), 1, 256);
  std::printf("calibration: 2 more lights cost x%.4f; +5%% is %d\n", r, lights);
  return lights;
}

// The stored-baseline mode: 6 repetitions of 0.1 s of one side alone, as bench --baseline.
BenchmarkRuns repetitionsOf(const AbSide& side, const gpu::GpuInfo&) {
  render::RendererOptions ro;
  ro.bake.size = 64;
  ro.bake.irradiance_source_size = 64;
  ro.bake.irradiance_size = 32;
  ro.overrides = side.overrides;
  const FrameCase c = theCase();
  render::Renderer r(matrixScene(), ro);
  r.setMaterialOverride(c.roughness, c.maps);
  r.setFrameSize(c.width, c.height);
  FrameTimer timer;
  for (int k = 0; k < 5; ++k) timer.time(r, 1);
  BenchmarkRuns runs;
  runs.name = c.name;
  for (int rep = 0; rep < 6; ++rep) {
    double ms = 0.0;
    int frames = 0;
    while (ms < 100.0) ms += timer.time(r, 1)[Clock::kWall], ++frames;
    runs.real_ns.push_back(ms / frames * 1e6);
  }
  return runs;
}

bool flagged(const BenchmarkRuns& baseline, const BenchmarkRuns& current, bool* regression) {
  CompareOptions o;
  o.min_relative_change = kMinChange;
  const auto d = compareRuns({{"f", baseline}}, {{"f", current}}, o).at(0);
  *regression = d.regression;
  return d.regression || d.improvement;
}

void AbPower(benchmark::State& state) {
  auto context = gpu::Context::create();
  const gpu::GpuInfo& gpu = context->info();
  for (auto _ : state) {
    const BenchmarkRuns stored = repetitionsOf(shipped("A"), gpu);  // before the load: stored
    StressNg load(2);
    if (!load.running()) {
      state.SkipWithError("stress-ng did not start (apt install stress-ng)");
      return;
    }
    // Calibrated under the load the comparisons run under.
    const int lights = calibrateFivePercent(gpu);
    const AbSide a = shipped("A"), a2 = shipped("A'"), b = slowed(lights);
    int aa_alarms = 0, ab_hits = 0, base_alarms = 0, base_hits = 0;
    double aa_s = 0.0, ab_s = 0.0, worst_s = 0.0;
    int replaced = 0;
    std::vector<double> ab_ratios;  // the slowdown as each A/B run measured it
    for (int t = 0; t < g_trials; ++t) {
      const AbResult aa = compare(a, a2, gpu, 100 + t);
      const AbResult ab = compare(a, b, gpu, 200 + t);
      aa_alarms += aa.cases[0].verdict != Change::kNone;
      ab_hits += ab.cases[0].verdict == Change::kRegression;
      aa_s += aa.cases[0].seconds;
      ab_s += ab.cases[0].seconds;
      ab_ratios.push_back(ab.cases[0].ratio.estimate);
      worst_s = std::max({worst_s, aa.cases[0].seconds, ab.cases[0].seconds});
      replaced += aa.cases[0].replaced + ab.cases[0].replaced;
      bool regression = false;
      base_alarms += flagged(stored, repetitionsOf(a, gpu), &regression);
      flagged(stored, repetitionsOf(b, gpu), &regression);
      base_hits += regression;
      std::printf(
          "trial %2d: A/A %.4f [%.4f, %.4f] %d pairs %.0f s %d replaced; A/B %.4f [%.4f, %.4f] %d "
          "pairs %.0f s %d replaced\n",
          t, aa.cases[0].ratio.estimate, aa.cases[0].ratio.low, aa.cases[0].ratio.high,
          aa.cases[0].pairs, aa.cases[0].seconds, aa.cases[0].replaced, ab.cases[0].ratio.estimate,
          ab.cases[0].ratio.low, ab.cases[0].ratio.high, ab.cases[0].pairs, ab.cases[0].seconds,
          ab.cases[0].replaced);
      std::fflush(stdout);
    }
    state.counters["trials"] = g_trials;
    state.counters["ab_aa_false_alarms"] = aa_alarms;
    state.counters["ab_detections_5pct"] = ab_hits;
    state.counters["ab_aa_mean_s"] = aa_s / g_trials;
    state.counters["ab_ab_mean_s"] = ab_s / g_trials;
    state.counters["ab_worst_s"] = worst_s;
    state.counters["baseline_aa_false_alarms"] = base_alarms;
    state.counters["baseline_detections_5pct"] = base_hits;
    state.counters["slowdown_lights"] = lights;
    state.counters["replaced_renderers"] = replaced;
    std::sort(ab_ratios.begin(), ab_ratios.end());
    state.counters["ab_slowdown_median"] = ab_ratios[ab_ratios.size() / 2];
    state.counters["ab_slowdown_min"] = ab_ratios.front();
    state.counters["ab_slowdown_max"] = ab_ratios.back();
  }
}
BENCHMARK(AbPower)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace pbrcheck::bench

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--trials=", 9) == 0) {
      pbrcheck::bench::g_trials = std::max(1, std::atoi(argv[i] + 9));
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      break;
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
