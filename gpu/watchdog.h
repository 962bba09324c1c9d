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
// A limit at or above this (about 31 years, and infinity) is no limit in practice: no deadline is
// armed, since a steady_clock deadline that far away overflows its 64-bit nanoseconds.
inline constexpr double kNoLimitFrom = 1e9;

// A limit as written on the command line or in $PBRCHECK_SHADER_TIMEOUT: a number of seconds, 0
// or more ("inf" included; 0 turns the watchdog off). Anything else (NaN, a negative number, "5s")
// throws InputError naming `source`, the option or the variable.
double parseShaderTimeout(const std::string& text, const std::string& source);

// Seconds, as parseShaderTimeout returns them.
void setShaderTimeout(double seconds);
// The limit in force: --shader-timeout, else $PBRCHECK_SHADER_TIMEOUT, else the default. Throws
// InputError when the variable is malformed; the CLI calls it before any work.
double shaderTimeout();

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
