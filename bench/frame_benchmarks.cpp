#include "bench/frame_benchmarks.h"

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include "bench/frame_figures.h"
#include "gpu/shader_library.h"
#include "io/error.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "util/provenance.h"

namespace pbrcheck::bench {
namespace {

using scene::MapKind;

struct MapCase {
  const char* name;
  int bits;
};

constexpr int bit(MapKind k) { return 1 << static_cast<int>(k); }

const MapCase kMapCases[] = {
    {"none", 0},
    {"albedo", bit(MapKind::kAlbedo)},
    {"normal", bit(MapKind::kNormal)},
    {"roughness", bit(MapKind::kRoughness)},
    {"metalness", bit(MapKind::kMetalness)},
    {"ao", bit(MapKind::kAo)},
    {"emissive", bit(MapKind::kEmissive)},
    {"opacity", bit(MapKind::kOpacity)},
    {"displacement", bit(MapKind::kDisplacement)},
    {"all", 0xff},
};

const std::pair<int, int> kResolutions[] = {{640, 360}, {1280, 720}, {1920, 1080}};
const float kRoughness[] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
const int kSegments[] = {16, 64, 256, 1024};

// One renderer per scene, kept for the whole run: each bakes its environment once.
std::map<std::string, std::unique_ptr<render::Renderer>>& renderers() {
  static std::map<std::string, std::unique_ptr<render::Renderer>> r;
  return r;
}

render::Renderer& rendererFor(const std::string& key, const scene::Scene& s,
                              const FrameBenchOptions& o) {
  auto& all = renderers();
  auto it = all.find(key);
  if (it == all.end()) {
    it = all.emplace(key, std::make_unique<render::Renderer>(
                              s, frameRendererOptions(o.bake_size, o.overrides)))
             .first;
  }
  return *it->second;
}

// Frames rendered before a benchmark's timed ones. The first call of a case in the process
// compiles its shaders, sizes the targets and touches the textures: on llvmpipe its first one or
// two frames take several times longer. A later call (the next repetition, interleaved with other
// cases) renders one frame to take the switch of variant and size out of the timed ones; measured
// on llvmpipe, that frame already takes as long as the timed ones, and the three warm-up frames of
// every call were a third of bench --quick's wall time.
int warmUpFrames(const std::string& name) {
  static std::set<std::string> warmed;
  return warmed.insert(name).second ? 3 : 1;
}

void frame(benchmark::State& state, const std::string& name, render::Renderer& r, int w, int h) {
  r.setFrameSize(w, h);
  const int warm_up = warmUpFrames(name);
  for (int k = 0; k < warm_up; ++k) r.renderTimed();
  GLuint query = 0;
  glCreateQueries(GL_TIME_ELAPSED, 1, &query);
  double timer_ms = 0.0;
  for (auto _ : state) {
    glBeginQuery(GL_TIME_ELAPSED, query);
    const double ms = r.renderTimed();
    glEndQuery(GL_TIME_ELAPSED);
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
    timer_ms += static_cast<double>(ns) / 1e6;
    state.SetIterationTime(ms / 1e3);
  }
  glDeleteQueries(1, &query);
  const double pixels = static_cast<double>(w) * h;
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["mpix_per_s"] =
      benchmark::Counter(pixels / 1e6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["gl_timer_ms"] = benchmark::Counter(timer_ms, benchmark::Counter::kAvgIterations);
  state.counters["triangles"] = static_cast<double>(r.triangles());
}

// The median's 95% interval over the repetitions as two more aggregates of every benchmark
// (_ci_low, _ci_high in the JSON and the table; NaN below 6 repetitions).
double ciLow(const std::vector<double>& v) { return medianInterval(v).low; }
double ciHigh(const std::vector<double>& v) { return medianInterval(v).high; }

void registerFrame(const std::string& name, std::function<void(benchmark::State&)> body,
                   bool median_interval) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), std::move(body))
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
  if (median_interval) b->ComputeStatistics("ci_low", ciLow)->ComputeStatistics("ci_high", ciHigh);
}

std::string resolution(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

render::RendererOptions frameRendererOptions(int bake_size, const gpu::IncludeOptions& overrides) {
  render::RendererOptions ro;
  ro.bake.size = bake_size;
  ro.bake.irradiance_source_size = std::min(ro.bake.irradiance_source_size, bake_size);
  ro.bake.irradiance_size = std::min(ro.bake.irradiance_size, std::max(1, bake_size / 2));
  ro.overrides = overrides;
  return ro;
}

scene::Scene matrixScene(int segments) {
  scene::Scene s = scene::defaultScene({"entities.sphere.material.maps.emissive=true",
                                        "entities.sphere.material.maps.opacity=true",
                                        "entities.sphere.material.emissive=[1, 0.6, 0.3]"});
  if (segments > 0) s.entities[1].mesh.segments = segments;
  return s;
}

std::vector<FrameCase> frameCases() {
  std::vector<FrameCase> cases;
  for (const auto& [w, h] : kResolutions)
    for (const auto& maps : kMapCases)
      for (float rough : kRoughness) {
        char name[96];
        std::snprintf(name, sizeof name, "Frame/%s/r%.2f/%s", maps.name, rough,
                      resolution(w, h).c_str());
        cases.push_back({name, maps.bits, rough, 0, w, h});
      }
  for (int segments : kSegments)
    cases.push_back({"Frame/tessellation/" + std::to_string(segments) + "/1280x720", 0xff, -1.0f,
                     segments, 1280, 720});
  return cases;
}

std::string registerFrameBenchmarks(const FrameBenchOptions& o) {
  // The matrix, then cost against triangles: the sphere's tessellation, every map, 1280 x 720.
  for (const FrameCase& c : frameCases())
    registerFrame(
        c.name,
        [=](benchmark::State& state) {
          if (c.segments > 0) {
            frame(state, c.name,
                  rendererFor("segments" + std::to_string(c.segments), matrixScene(c.segments), o),
                  c.width, c.height);
            return;
          }
          render::Renderer& r = rendererFor("matrix", matrixScene(), o);
          r.setMaterialOverride(c.roughness, c.maps);
          frame(state, c.name, r, c.width, c.height);
          r.setMaterialOverride(std::nullopt, std::nullopt);
        },
        o.median_interval);
  if (!o.lab_scene) return "lab scene: left out";
  const auto lab_file = gpu::shaderRoot() / "scenes/lab.json";
  try {
    const scene::Scene lab = scene::loadScene(lab_file);
    for (const auto& [w, h] : kResolutions)
      registerFrame(
          "Frame/lab/" + resolution(w, h),
          [=, w = w, h = h](benchmark::State& state) {
            frame(state, "Frame/lab/" + resolution(w, h), rendererFor("lab", lab, o), w, h);
          },
          o.median_interval);
    return "lab scene: " + lab_file.string();
  } catch (const InputError& e) {
    return std::string("lab scene: left out (") + e.what() + ")";
  }
}

std::vector<std::string> frameBenchmarkNames(bool lab_scene) {
  std::vector<std::string> names;
  for (const FrameCase& c : frameCases()) names.push_back(c.name);
  if (lab_scene)
    for (const auto& [w, h] : kResolutions) names.push_back("Frame/lab/" + resolution(w, h));
  return names;
}

void releaseFrameBenchmarks() { renderers().clear(); }

void addFrameBenchContext(const gpu::GpuInfo& gpu, const FrameBenchOptions& o) {
  benchmark::AddCustomContext("gl_renderer", gpu.renderer);
  benchmark::AddCustomContext("gl_version", gpu.version);
  benchmark::AddCustomContext("egl_platform", gpu.platform);
  benchmark::AddCustomContext("gl_vendor", gpu.vendor);
  benchmark::AddCustomContext("egl_driver", gpu.driver);
  benchmark::AddCustomContext("pbrcheck", util::versionString());
  if (!util::invocation().machine.empty())
    benchmark::AddCustomContext("machine", util::invocation().machine);
  const char* threads = std::getenv("LP_NUM_THREADS");
  // llvmpipe rasterises on LP_NUM_THREADS threads, by default one per core.
  benchmark::AddCustomContext(
      "LP_NUM_THREADS", threads ? std::string(threads)
                                : "unset (llvmpipe uses one thread per core: " +
                                      std::to_string(std::thread::hardware_concurrency()) + ")");
  benchmark::AddCustomContext("bake_size", std::to_string(o.bake_size));
  if (!util::invocation().command.empty())
    benchmark::AddCustomContext("command", util::invocation().command);
  benchmark::AddCustomContext("time", "wall time of one frame after glFinish (manual time)");
}

void printFrameSummary(std::ostream& out, const std::map<std::string, BenchmarkRuns>& runs) {
  // Each section is printed only where the run (a --filter) measured something for it; every
  // figure with its 95% interval (bench/frame_figures.h).
  auto section = [&out](const char* title, const std::string& body) {
    if (!body.empty()) out << title << "\n" << body;
  };
  char line[256];
  std::string body;
  for (const auto& maps : kMapCases) {
    std::vector<std::pair<std::string, std::string>> cells;
    for (const auto& [w, h] : kResolutions)
      for (float rough : kRoughness) {
        char a[96], b[96];
        std::snprintf(a, sizeof a, "Frame/%s/r%.2f/%s", maps.name, rough, resolution(w, h).c_str());
        std::snprintf(b, sizeof b, "Frame/none/r%.2f/%s", rough, resolution(w, h).c_str());
        cells.push_back({a, b});
      }
    const RatioFigure r = geometricMeanRatio(runs, cells);
    if (r.cells == 0) continue;
    std::snprintf(line, sizeof line, "  %-13s %s  (%d cases)\n", maps.name,
                  describeRatio(r).c_str(), r.cells);
    body += line;
  }
  section(
      "Frame cost of each map, as a ratio to no maps (geometric mean over the roughness and "
      "resolution run; 95% bootstrap interval):",
      body);
  body.clear();
  for (const auto& [w, h] : kResolutions) {
    const MedianInterval t = frameMs(runs, "Frame/all/r0.50/" + resolution(w, h));
    if (!std::isfinite(t.median)) continue;
    std::snprintf(line, sizeof line, "  %-10s %s  %7.2f Mpix/s  %7.3f ms per Mpix\n",
                  resolution(w, h).c_str(), describeMs(t).c_str(), w * h / 1e3 / t.median,
                  t.median / (w * h / 1e6));
    body += line;
  }
  section("Cost against pixels (every map, roughness 0.5; median and its 95% interval):", body);
  body.clear();
  for (int segments : kSegments) {
    const MedianInterval t =
        frameMs(runs, "Frame/tessellation/" + std::to_string(segments) + "/1280x720");
    if (!std::isfinite(t.median)) continue;
    const double triangles = 2.0 * segments * (segments / 2 - 1);
    std::snprintf(line, sizeof line, "  %5d segments %9.0f triangles %s\n", segments, triangles,
                  describeMs(t).c_str());
    body += line;
  }
  section("Cost against triangles (every map, 1280x720):", body);
  body.clear();
  for (const auto& [w, h] : kResolutions) {
    const MedianInterval t = frameMs(runs, "Frame/lab/" + resolution(w, h));
    if (!std::isfinite(t.median)) continue;
    std::snprintf(line, sizeof line, "  %-10s %s\n", resolution(w, h).c_str(),
                  describeMs(t).c_str());
    body += line;
  }
  section("Lab scene:", body);
}

}  // namespace pbrcheck::bench
