// The clocks a frame can be timed by (issue 12, item 2), read around one call of
// render::Renderer::renderTimed:
//
//   wall      steady_clock between two glFinish calls: what a user waits, and what a busy or
//             stolen core adds to;
//   cpu       the process's CPU time over the frame, every thread (CLOCK_PROCESS_CPUTIME_ID):
//             a software rasterizer renders on worker threads, and this clock does not count the
//             time the machine gave to other processes;
//   gl_timer  a GL_TIME_ELAPSED query: a real GPU's own time; Mesa's llvmpipe reports only a
//             part of the pass there.
//
// The steadiest for a software rasterizer is the CPU time, for a real GPU its timer query; the
// run measures the variation of all three and records which one decided.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "gpu/context.h"
#include "render/renderer.h"

namespace pbrcheck::bench {

enum class Clock { kWall, kCpu, kGlTimer };
inline constexpr std::array<Clock, 3> kClocks = {Clock::kWall, Clock::kCpu, Clock::kGlTimer};

const char* name(Clock c);  // "wall", "cpu", "gl_timer"
std::string describe(Clock c);
// InputError naming --clock for anything but wall, cpu, gl_timer or auto (std::nullopt).
std::optional<Clock> parseClock(const std::string& text);

// Whether the GL renderer is a software rasterizer (llvmpipe, softpipe, lavapipe, SwiftShader).
bool isSoftwareRenderer(const gpu::GpuInfo& gpu);
// The default clock for a renderer: cpu for a software rasterizer, gl_timer for a GPU.
Clock defaultClock(const gpu::GpuInfo& gpu);

struct FrameTimes {
  std::array<double, 3> ms{};  // indexed by Clock
  double operator[](Clock c) const { return ms[static_cast<int>(c)]; }
  FrameTimes& operator+=(const FrameTimes& o) {
    for (int i = 0; i < 3; ++i) ms[i] += o.ms[i];
    return *this;
  }
};

// Times `frames` frames of `r` back to back by every clock (their sums); needs a current context.
class FrameTimer {
 public:
  FrameTimer();
  ~FrameTimer();
  FrameTimer(const FrameTimer&) = delete;
  FrameTimer& operator=(const FrameTimer&) = delete;
  FrameTimes time(render::Renderer& r, int frames);

 private:
  unsigned query_ = 0;
};

}  // namespace pbrcheck::bench
