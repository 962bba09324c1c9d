#include <cstdio>

#include "cli/commands.h"
#include "gpu/context.h"

namespace pbrcheck::cli {

void addDevicesCommand(CLI::App& app, DevicesOptions&) {
  app.add_subcommand("devices",
                     "List the EGL devices (`--gpu-device N` picks one) and the default "
                     "surfaceless platform");
}

int runDevices(const DevicesOptions&) {
  const auto devices = gpu::listEglDevices();
  std::printf("EGL devices (use with --gpu-device N):\n");
  if (devices.empty()) std::printf("  none (EGL_EXT_device_enumeration is not offered)\n");
  for (const auto& d : devices) {
    std::printf("  %d: %s%s%s\n", d.index, d.renderer.c_str(), d.software ? " [software]" : "",
                d.drm_device.empty() ? "" : (" [" + d.drm_device + "]").c_str());
  }
  try {
    auto ctx = gpu::Context::create({.device = std::nullopt, .debug = false});
    std::printf("Default (no --gpu-device): %s platform: %s | %s\n", ctx->info().platform.c_str(),
                ctx->info().renderer.c_str(), ctx->info().version.c_str());
  } catch (const InputError& e) {
    std::printf("Default (no --gpu-device): unavailable: %s\n", e.what());
  }
  return kExitPass;
}

}  // namespace pbrcheck::cli
