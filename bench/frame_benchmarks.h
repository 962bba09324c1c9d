// The frame-cost matrix, registered with Google Benchmark: the built-in default scene over
// roughness {0, .25, .5, .75, 1} x maps {none, each alone, all} x {640x360, 1280x720, 1920x1080},
// the sphere's tessellation, and the lab's scene where the shared assets are. Each iteration is
// one frame: its wall time after glFinish (Google Benchmark's manual time); a GL_TIME_ELAPSED
// query of the same frame is a counter (on llvmpipe it measures a fraction of the pass only).
// Used by bench/bench_frame.cpp and `pbrcheck bench`.
#pragma once

#include <string>

#include "gpu/shader_source.h"

namespace pbrcheck::bench {

struct FrameBenchOptions {
  int bake_size = 256;
  gpu::IncludeOptions overrides;  // shader stand-ins (a slowed shader, a user's variant)
  bool lab_scene = true;          // when ../shared/assets has it
};

// Registers every benchmark of the matrix; the GL context must exist and outlive the run.
void registerFrameBenchmarks(const FrameBenchOptions& options);

}  // namespace pbrcheck::bench
