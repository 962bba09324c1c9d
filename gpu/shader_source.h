// GLSL sources assembled from files with `#include "name"`, and compiler logs mapped back to them.
//
// Each file becomes a GLSL source-string number; `#line L N` directives keep the compiler's line
// numbers those of the original file, so that "0:12(5): error" is reported as "brdf/brdf.glsl:12".
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pbrcheck::gpu {

// Text that stands in for an include name, e.g. a mutated brdf/brdf.glsl, or a user's BRDF file.
struct SourceOverride {
  std::string display_name;  // how errors name it
  std::string text;
  std::filesystem::path directory;  // where its own relative includes are looked up
};

struct IncludeOptions {
  std::vector<std::filesystem::path> include_dirs;  // searched after the including file's folder
  std::map<std::string, SourceOverride> overrides;  // include name -> replacement
  std::vector<std::string> defines;                 // "NAME VALUE", placed after #version
};

struct ShaderSource {
  std::string text;                // ready for glShaderSource
  std::vector<std::string> files;  // display name of each source-string number
};

// Resolves `#include "name"` recursively (the including file's folder first, then include_dirs;
// an override wins over both). InputError "FILE:LINE: ..." for a missing include, an include
// cycle, a `#version` anywhere but the first line of the top file, or an unreadable file.
ShaderSource loadShaderSource(const std::filesystem::path& file, const IncludeOptions& options);
ShaderSource loadShaderSourceText(const std::string& display_name, const std::string& text,
                                  const std::filesystem::path& directory,
                                  const IncludeOptions& options);

// Rewrites the "string:line" references of a compiler or linker log (Mesa "0:12(5):",
// NVIDIA "0(12) :", AMD "ERROR: 0:12:") as "file:line:".
std::string mapCompilerLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace pbrcheck::gpu
