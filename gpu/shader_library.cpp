#include "gpu/shader_library.h"

#include <cstdlib>

#include "io/error.h"

namespace pbrcheck::gpu {

std::filesystem::path shaderRoot() {
  if (const char* dir = std::getenv("PBRCHECK_SHADER_DIR"); dir && *dir) return dir;
  return PBRCHECK_SOURCE_DIR;
}

ShaderSource loadProjectShader(const std::string& relative_path, IncludeOptions options) {
  const std::filesystem::path root = shaderRoot();
  // An override of the kernel itself (a mutant of it) stands in for the file.
  if (auto it = options.overrides.find(relative_path); it != options.overrides.end()) {
    const SourceOverride o = it->second;
    options.include_dirs.insert(options.include_dirs.begin(), root);
    return loadShaderSourceText(o, options);
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(root / relative_path, ec))
    throw InputError((root / relative_path).string() +
                     ": pbrcheck's shader is missing (set PBRCHECK_SHADER_DIR to the source tree)");
  options.include_dirs.insert(options.include_dirs.begin(), root);
  ShaderSource source = loadShaderSource(root / relative_path, options);
  // Name the project's own files as they stand in the source tree ("brdf/brdf.glsl").
  const std::string prefix = (root / "").lexically_normal().string();
  for (auto& f : source.files)
    if (f.rfind(prefix, 0) == 0) f = f.substr(prefix.size());
  return source;
}

}  // namespace pbrcheck::gpu
