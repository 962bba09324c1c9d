// The frame-cost matrix, registered with Google Benchmark: the built-in default scene with every
// map over roughness {0, .25, .5, .75, 1} x maps {none, each alone, all} x {640x360, 1280x720,
// 1920x1080}; the sphere's tessellation (cost against triangles); and the lab's scene
// (scenes/lab.json) where the shared assets are. Each iteration is one frame: its wall time after
// glFinish is Google Benchmark's manual time (the figure); a GL_TIME_ELAPSED query of the same
// frame is the gl_timer_ms counter (Mesa's llvmpipe reports a fraction of the pass there, a real
// GPU its whole GPU time). Counters: fps, mpix_per_s, triangles. Used by bench/bench_frame.cpp
// and `pbrcheck bench`.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "bench/compare.h"
#include "gpu/context.h"
#include "gpu/shader_source.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace pbrcheck::bench {

struct FrameBenchOptions {
  int bake_size = 256;
  gpu::IncludeOptions overrides;  // shader stand-ins (a slowed shader, a variant of one's own)
  bool lab_scene = true;          // when the shared assets have it
  // The median's 95% interval as the aggregates _ci_low and _ci_high: 6 repetitions or more (with
  // fewer it has no bound, and Google Benchmark would write NaN, which is not JSON).
  bool median_interval = false;
};

// One case of the matrix or of the tessellation sweep, as `bench --ab` times it outside Google
// Benchmark: the default sphere with `maps` (bits of scene::MapKind) at `roughness`, `segments`
// (0: the scene's own tessellation), `width` x `height`.
struct FrameCase {
  std::string name;  // as registered: "Frame/all/r0.50/640x360"
  int maps = 0;
  float roughness = 0.5f;
  int segments = 0;
  int width = 640, height = 360;
};
std::vector<FrameCase> frameCases();

// The matrix's scene: the default sphere with every map, the procedural emissive and opacity ones
// too; with `segments` > 0 the sphere tessellated so.
scene::Scene matrixScene(int segments = 0);

// A benchmark renderer's options: the bake at `bake_size` (its irradiance source and target no
// larger), the shader stand-ins.
render::RendererOptions frameRendererOptions(int bake_size, const gpu::IncludeOptions& overrides);

// Registers every benchmark; the GL context must exist and outlive the run. Returns a line about
// the lab's scene (registered, or why not).
std::string registerFrameBenchmarks(const FrameBenchOptions& options);

// The names registerFrameBenchmarks registers, in its order (the lab's where `lab_scene`): the
// list bench --shard deals round the shards.
std::vector<std::string> frameBenchmarkNames(bool lab_scene);

// Frees the renderers the benchmarks made (their GL objects); call before the context goes.
void releaseFrameBenchmarks();

// Google Benchmark context entries of a frame run: the GL renderer and version, llvmpipe's
// LP_NUM_THREADS (as set, and what it means), the bake size.
void addFrameBenchContext(const gpu::GpuInfo& gpu, const FrameBenchOptions& options);

// The matrix's headline figures from a run's JSON: each map's frame cost as a ratio to no maps
// (geometric mean over roughness and resolution), cost per megapixel at each resolution, and
// cost against triangles.
void printFrameSummary(std::ostream& out, const std::map<std::string, BenchmarkRuns>& runs);

}  // namespace pbrcheck::bench
