#include "bench/frame_clock.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cctype>
#include <ctime>

#include "io/error.h"

namespace pbrcheck::bench {
namespace {

double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

const char* name(Clock c) {
  switch (c) {
    case Clock::kWall:
      return "wall";
    case Clock::kCpu:
      return "cpu";
    case Clock::kGlTimer:
      return "gl_timer";
  }
  return "?";
}

std::string describe(Clock c) {
  switch (c) {
    case Clock::kWall:
      return "wall time between glFinish calls";
    case Clock::kCpu:
      return "the process's CPU time, all threads";
    case Clock::kGlTimer:
      return "GL_TIME_ELAPSED timer query";
  }
  return "?";
}

std::optional<Clock> parseClock(const std::string& text) {
  if (text == "auto") return std::nullopt;
  for (Clock c : kClocks)
    if (text == name(c)) return c;
  throw InputError("--clock " + text + ": expected auto, wall, cpu or gl_timer");
}

bool isSoftwareRenderer(const gpu::GpuInfo& gpu) {
  const std::string r = lower(gpu.renderer);
  for (const char* s : {"llvmpipe", "softpipe", "lavapipe", "swiftshader"})
    if (r.find(s) != std::string::npos) return true;
  return false;
}

Clock defaultClock(const gpu::GpuInfo& gpu) {
  return isSoftwareRenderer(gpu) ? Clock::kCpu : Clock::kGlTimer;
}

FrameTimer::FrameTimer() { glCreateQueries(GL_TIME_ELAPSED, 1, &query_); }
FrameTimer::~FrameTimer() { glDeleteQueries(1, &query_); }

FrameTimes FrameTimer::time(render::Renderer& r, int frames) {
  FrameTimes t;
  for (int k = 0; k < frames; ++k) {
    const double cpu0 = processCpuMs();
    glBeginQuery(GL_TIME_ELAPSED, query_);
    const double wall = r.renderTimed();  // between two glFinish calls
    glEndQuery(GL_TIME_ELAPSED);
    const double cpu1 = processCpuMs();
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
    t.ms[static_cast<int>(Clock::kWall)] += wall;
    t.ms[static_cast<int>(Clock::kCpu)] += cpu1 - cpu0;
    t.ms[static_cast<int>(Clock::kGlTimer)] += static_cast<double>(ns) / 1e6;
  }
  return t;
}

}  // namespace pbrcheck::bench
