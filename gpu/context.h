// A headless OpenGL 4.5 core context through EGL, with no display and no window.
//
// Platforms: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless) by default, which gives
// llvmpipe on a machine without a GPU; or an EGL device (EGL_EXT_platform_device) chosen by index,
// which is how a real GPU is reached without a display server (`--gpu-device N`,
// `pbrcheck devices` lists them).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/driver.h"

namespace pbrcheck::gpu {

// OpenGL 4.5 core: compute shaders and SSBOs (4.3) and direct state access (4.5).
inline constexpr int kRequiredGlMajor = 4;
inline constexpr int kRequiredGlMinor = 5;

struct EglDevice {
  int index = 0;
  std::string extensions;  // device extensions, e.g. EGL_MESA_device_software
  std::string drm_device;  // EGL_DRM_DEVICE_FILE_EXT where the device has one
  std::string renderer;    // GL_RENDERER of a context on it, when one could be made
  bool software = false;   // EGL_MESA_device_software
};

struct ContextOptions {
  std::optional<int> device;         // EGL device index; surfaceless platform when empty
  bool debug = true;                 // KHR_debug context, messages collected
  Driver driver = Driver::kDefault;  // Mesa's llvmpipe or zink (gpu/driver.h); $PBRCHECK_DRIVER
};

struct DebugMessage {
  std::string source, type, severity;
  unsigned id = 0;
  std::string text;
};

struct GpuInfo {
  std::string platform;  // "surfaceless" or "device N"
  std::string renderer, vendor, version, glsl_version;
  // The EGL driver: its name where EGL_MESA_query_driver tells it ("swrast", "zink", ...), and
  // EGL's vendor and version: "swrast (Mesa Project, EGL 1.5)"; after "zink on " or "llvmpipe
  // on " where --driver chose the Gallium driver.
  std::string driver;
};

class Context {
 public:
  // Throws InputError with one line that says what is missing (no EGL, no platform, no device
  // of that index, no OpenGL 4.5 core) when no context can be made.
  static std::unique_ptr<Context> create(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const GpuInfo& info() const { return info_; }

  // KHR_debug messages received since the last call.
  std::vector<DebugMessage> takeDebugMessages();

  struct Impl;

 private:
  explicit Context(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  GpuInfo info_;
};

// The EGL devices this machine offers (EGL_EXT_device_enumeration), each probed for a context.
std::vector<EglDevice> listEglDevices();

}  // namespace pbrcheck::gpu
