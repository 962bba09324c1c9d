// Which of Mesa's OpenGL drivers a context runs on (issue 14, item 3): two independent paths that
// need no GPU, llvmpipe (Gallium's own OpenGL) and zink (OpenGL 4.6 translated to Vulkan, here
// over lavapipe; Debian's mesa-vulkan-drivers). `--driver` (or $PBRCHECK_DRIVER) picks one by
// setting LIBGL_ALWAYS_SOFTWARE and GALLIUM_DRIVER before EGL is first initialised, which is when
// Mesa reads them: a choice for the whole process. The context made is then checked to be that
// driver (GL_RENDERER), so a machine without it is an input error, not a silent llvmpipe run.
#pragma once

#include <string>

namespace pbrcheck::gpu {

enum class Driver { kDefault, kLlvmpipe, kZink };

// "default", "llvmpipe" or "zink"; InputError naming `what` (the option or variable) otherwise.
Driver parseDriver(const std::string& text, const std::string& what);
std::string driverName(Driver driver);

// The driver asked for: `requested` unless it is kDefault, else $PBRCHECK_DRIVER, else kDefault.
Driver chosenDriver(Driver requested);

// Sets Mesa's variables for `driver` (nothing for kDefault). Call before the first context.
void selectDriver(Driver driver);

// InputError where `renderer` (GL_RENDERER) is not of `driver`.
void requireDriver(Driver driver, const std::string& renderer, const std::string& platform);

}  // namespace pbrcheck::gpu
