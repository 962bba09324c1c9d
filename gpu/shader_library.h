// Where pbrcheck's own GLSL lives (brdf/, ibl/, check/kernels/): the source tree it was built
// from, or $PBRCHECK_SHADER_DIR. The shaders are read from there at run time, never copied.
#pragma once

#include <filesystem>

#include "gpu/shader_source.h"

namespace pbrcheck::gpu {

std::filesystem::path shaderRoot();

// A project shader by its path under the root, e.g. "check/kernels/brdf_terms.comp"; includes
// resolve against the root.
ShaderSource loadProjectShader(const std::string& relative_path, IncludeOptions options = {});

}  // namespace pbrcheck::gpu
