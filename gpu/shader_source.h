// GLSL sources assembled from files with `#include "name"`, and compiler logs mapped back to them.
//
// Each file becomes a GLSL source-string number; `#line` directives keep the compiler's line
// numbers those of the original file (line L of string N as N * 10^6 + L, see mapCompilerLog), so
// that "0:1000012(5): error" is reported as "brdf/brdf.glsl:12".
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pbrcheck::gpu {

// Generated text compiled beside an override's own text: each part is a source string of its own,
// so that an error in it names the part, and the override's own lines stay its own. Parts of one
// display name share a source string, numbered on from `first_line`.
struct SourcePart {
  std::string display_name;  // "map.json: functions/D", "map.json (generated glue)"
  std::string text;
  int first_line = 1;
};

// Text that stands in for an include name, e.g. a mutated brdf/brdf.glsl, or a user's BRDF file.
struct SourceOverride {
  std::string display_name;  // how errors name it
  std::string text;
  std::filesystem::path directory;  // where its own relative includes are looked up
  // Generated text before and after `text` (the glue of a mapped BRDF, check/brdf_mapping.h). A
  // mutant (check/mutant.h) changes `text` only.
  std::vector<SourcePart> before, after;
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
// An override's text with its parts (SourceOverride::before and after) around it.
ShaderSource loadShaderSourceText(const SourceOverride& source, const IncludeOptions& options);

// Rewrites the "string:line" references of a compiler or linker log (Mesa "0:12(5):",
// NVIDIA "0(12) :", AMD "ERROR: 0:12:") as "file:line:". Included files' lines are numbered
// N * 10^6 + L (their string N, line L), which is decoded here: Mesa reports some errors with
// string 0.
std::string mapCompilerLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace pbrcheck::gpu
