#include "cli/commands.h"

namespace pbrcheck::cli {

void addGpuOptions(CLI::App& sub, GpuOptions& gpu) {
  sub.add_option("--gpu-device", gpu.device,
                 "Run on EGL device N (see `pbrcheck devices`) instead of Mesa's surfaceless "
                 "platform")
      ->check(CLI::NonNegativeNumber);
}

}  // namespace pbrcheck::cli
