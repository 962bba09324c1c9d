#include <filesystem>

#include "cli/commands.h"
#include "gpu/shader_library.h"
#include "gpu/watchdog.h"
#include "io/error.h"
#include "io/files.h"

namespace pbrcheck::cli {

void addGpuOptions(CLI::App& sub, GpuOptions& gpu) {
  sub.add_option("--gpu-device", gpu.device,
                 "Run on EGL device N (see `pbrcheck devices`) instead of Mesa's surfaceless "
                 "platform")
      ->check(CLI::NonNegativeNumber);
  sub.add_option_function<std::string>(
      "--driver", validated([&gpu](const std::string& text) {
        gpu.driver = gpu::parseDriver(text, "--driver");
      }),
      "Mesa's OpenGL driver: llvmpipe or zink (OpenGL on Vulkan, over lavapipe without a GPU); "
      "default $PBRCHECK_DRIVER, else what EGL gives");
  // Parsed here, not by CLI11's NonNegativeNumber: NaN passes that check, and its message for a
  // negative number prints the range up to DBL_MAX in full.
  sub.add_option_function<std::string>(
      "--shader-timeout", validated([&gpu](const std::string& text) {
        gpu.shader_timeout = gpu::parseShaderTimeout(text, "--shader-timeout");
        gpu::setShaderTimeout(*gpu.shader_timeout);
      }),
      "Stop with exit code 2 when compiling a shader or a wait for GPU work lasts longer than "
      "this many seconds (default $PBRCHECK_SHADER_TIMEOUT, else 120; 0 or inf: no limit)");
}

void addShaderOption(CLI::App& sub, std::vector<std::string>& shaders) {
  sub.add_option("--shader", shaders,
                 "Put a file in the place of one of the project's shader files: NAME=FILE, e.g. "
                 "brdf/brdf.glsl=my_brdf.glsl (repeatable)")
      ->take_all();
}

gpu::IncludeOptions shaderOverrides(const std::vector<std::string>& shaders) {
  namespace fs = std::filesystem;
  gpu::IncludeOptions options;
  for (const auto& s : shaders) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw InputError("--shader " + s + ": expected NAME=FILE (e.g. brdf/brdf.glsl=my.glsl)");
    const std::string name = s.substr(0, eq), file = s.substr(eq + 1);
    std::error_code ec;
    if (!fs::is_regular_file(gpu::shaderRoot() / name, ec))
      throw InputError("--shader " + s + ": " + name +
                       " is not one of the project's shader files (e.g. brdf/brdf.glsl, "
                       "render/shaders/frame.frag)");
    const fs::path path = fs::absolute(file);
    options.overrides[name] = {file, readTextFile(path), path.parent_path()};
  }
  return options;
}

}  // namespace pbrcheck::cli
