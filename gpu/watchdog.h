// A time limit on GPU work. A GPU cannot be interrupted in the middle of a dispatch or a draw,
// and a shader that never terminates (or runs for minutes: llvmpipe ends each loop after 65535
// iterations, but many loops of heavy work still take that long) blocks the glFinish or the
// readback that waits for it. pbrcheck therefore arms a deadline around each wait for GPU work
// that runs a shader (WatchdogScope); a background thread that finds a deadline passed prints one
// line naming the shader and the limit and ends the process with exit code 2 (_exit: the hung
// GPU thread cannot be joined). Every output is written to a temporary file and renamed into
// place (io/files.h), so that nothing half-written is left behind.
//
// The limit: --shader-timeout SECONDS on every GPU subcommand, else $PBRCHECK_SHADER_TIMEOUT,
// else kDefaultShaderTimeout, far above any wait of a shipped shader (the longest, a 256^2
// prefilter on llvmpipe, takes about 1 s).
#pragma once

#include <string>

namespace pbrcheck::gpu {

inline constexpr double kDefaultShaderTimeout = 120.0;

// Seconds; 0 or less turns the watchdog off.
void setShaderTimeout(double seconds);
double shaderTimeout();  // the limit in force (from the environment unless set)

class WatchdogScope {
 public:
  // `what` names the work in the message: "brdf/brdf.glsl (the BRDF kernel)".
  explicit WatchdogScope(std::string what);
  ~WatchdogScope();
  WatchdogScope(const WatchdogScope&) = delete;
  WatchdogScope& operator=(const WatchdogScope&) = delete;

 private:
  unsigned long long id_;
};

}  // namespace pbrcheck::gpu
