#include "bench/frame_benchmarks.h"

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <map>
#include <memory>

#include "render/renderer.h"
#include "scene/scene.h"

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

// One renderer per scene, kept for the whole run: the bake is done once.
std::map<std::string, std::unique_ptr<render::Renderer>>& renderers() {
  static std::map<std::string, std::unique_ptr<render::Renderer>> r;
  return r;
}

render::Renderer& rendererFor(const std::string& key, const scene::Scene& s,
                              const FrameBenchOptions& o) {
  auto& all = renderers();
  auto it = all.find(key);
  if (it == all.end()) {
    render::RendererOptions ro;
    ro.bake.size = o.bake_size;
    ro.overrides = o.overrides;
    it = all.emplace(key, std::make_unique<render::Renderer>(s, ro)).first;
  }
  return *it->second;
}

// Every map of the default sphere, the procedural emissive and opacity ones too.
scene::Scene matrixScene() {
  return scene::defaultScene({"entities.sphere.material.maps.emissive=true",
                              "entities.sphere.material.maps.opacity=true",
                              "entities.sphere.material.emissive=[1, 0.6, 0.3]"});
}

void frame(benchmark::State& state, render::Renderer& r, int w, int h) {
  r.setFrameSize(w, h);
  r.renderTimed();  // the first frame compiles the shaders and sizes the targets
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

}  // namespace

void registerFrameBenchmarks(const FrameBenchOptions& o) {
  for (const auto& [w, h] : kResolutions)
    for (const auto& maps : kMapCases)
      for (float rough : kRoughness) {
        char name[96];
        std::snprintf(name, sizeof name, "Frame/%s/r%.2f/%dx%d", maps.name, rough, w, h);
        benchmark::RegisterBenchmark(name,
                                     [=](benchmark::State& state) {
                                       render::Renderer& r =
                                           rendererFor("matrix", matrixScene(), o);
                                       r.setMaterialOverride(rough, maps.bits);
                                       frame(state, r, w, h);
                                       r.setMaterialOverride(std::nullopt, std::nullopt);
                                     })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
      }
  // Cost against triangles: the sphere's tessellation, all maps, 1280 x 720.
  for (int segments : {16, 64, 256, 1024}) {
    benchmark::RegisterBenchmark(
        ("Frame/tessellation/" + std::to_string(segments) + "/1280x720").c_str(),
        [=](benchmark::State& state) {
          const scene::Scene s =
              scene::defaultScene({"entities.sphere.mesh.segments=" + std::to_string(segments)});
          frame(state, rendererFor("segments" + std::to_string(segments), s, o), 1280, 720);
        })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  }
  if (o.lab_scene) {
    const auto lab = scene::assetsDir() / "../../main/scenes/lab.json";
    (void)lab;
  }
}

}  // namespace pbrcheck::bench
