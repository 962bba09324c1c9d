#include "gpu/driver.h"

#include <cstdlib>
#include <filesystem>

#include "io/error.h"
#include "io/exit_cleanup.h"

namespace pbrcheck::gpu {

Driver parseDriver(const std::string& text, const std::string& what) {
  if (text == "default" || text.empty()) return Driver::kDefault;
  if (text == "llvmpipe") return Driver::kLlvmpipe;
  if (text == "zink") return Driver::kZink;
  throw InputError(what + " " + text + ": not a driver (default, llvmpipe or zink)");
}

std::string driverName(Driver driver) {
  switch (driver) {
    case Driver::kLlvmpipe:
      return "llvmpipe";
    case Driver::kZink:
      return "zink";
    case Driver::kDefault:
      break;
  }
  return "default";
}

Driver chosenDriver(Driver requested) {
  if (requested != Driver::kDefault) return requested;
  const char* env = std::getenv("PBRCHECK_DRIVER");
  return env ? parseDriver(env, "PBRCHECK_DRIVER") : Driver::kDefault;
}

void selectDriver(Driver driver) {
  if (driver == Driver::kDefault) return;
  // Mesa's software path, whatever GPU the machine has, and the Gallium driver on it.
  ::setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  ::setenv("GALLIUM_DRIVER", driverName(driver).c_str(), 1);
  // Vulkan's window-system code wants XDG_RUNTIME_DIR ("error: XDG_RUNTIME_DIR is invalid or not
  // set" on every context otherwise, though nothing is shown): a private one of this process,
  // removed however it ends (io/exit_cleanup.h), where the session has none.
  const char* runtime = std::getenv("XDG_RUNTIME_DIR");
  if (driver == Driver::kZink && (!runtime || !*runtime)) {
    std::string dir = (std::filesystem::temp_directory_path() / "pbrcheck-xdg-XXXXXX").string();
    if (::mkdtemp(dir.data()) == nullptr) return;  // Vulkan complains; the run goes on
    static RemovedOnExit removed(dir);
    ::setenv("XDG_RUNTIME_DIR", dir.c_str(), 1);
  }
}

void requireDriver(Driver driver, const std::string& renderer, const std::string& platform) {
  if (driver == Driver::kDefault) return;
  const std::string name = driverName(driver);
  if (renderer.rfind(name, 0) == 0) return;  // "llvmpipe (LLVM 15...)", "zink (llvmpipe ...)"
  throw InputError("--driver " + name + ": the " + platform + " platform gave \"" + renderer +
                   "\", not " + name +
                   (driver == Driver::kZink
                        ? " (zink needs a Vulkan driver: apt-get install mesa-vulkan-drivers)"
                        : ""));
}

}  // namespace pbrcheck::gpu
