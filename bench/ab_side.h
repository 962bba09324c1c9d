// A side of `bench --ab OLD NEW` (issue 12): what a shader author has to compare, resolved to the
// project's shader files it stands in for.
//
//   a BRDF file (any file but .json)  stands in for brdf/brdf.glsl;
//   a shader folder                   laid out like the project's (as PBRCHECK_SHADER_DIR): each
//                                     of its files at a project shader's path stands in for it;
//   a mapping file (.json)            the bring-your-own-shader form (check/brdf_mapping.h): the
//                                     user's file with its generated glue, for brdf/brdf.glsl.
#pragma once

#include <string>
#include <vector>

#include "gpu/shader_source.h"

namespace pbrcheck::bench {

struct AbSide {
  std::string argument;            // as given
  std::string kind;                // "BRDF file", "shader folder", "mapping file"
  std::vector<std::string> files;  // the project's shader files it replaces
  gpu::IncludeOptions overrides;   // `common` (e.g. --shader) with this side's files over it
};

// InputError naming the argument for a path that does not exist, a folder with none of the
// project's shader files, a file that cannot be read or a mapping that does not parse.
AbSide loadAbSide(const std::string& argument, const gpu::IncludeOptions& common);

}  // namespace pbrcheck::bench
