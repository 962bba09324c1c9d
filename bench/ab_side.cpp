#include "bench/ab_side.h"

#include <filesystem>
#include <set>

#include "check/brdf_mapping.h"
#include "gpu/shader_library.h"
#include "io/error.h"
#include "io/files.h"

namespace pbrcheck::bench {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kShaderExtensions = {".glsl", ".frag", ".vert", ".comp"};

void override(AbSide& side, const std::string& name, const fs::path& file) {
  const fs::path path = fs::absolute(file);
  side.overrides.overrides[name] = {file.string(), readTextFile(path), path.parent_path()};
  side.files.push_back(name);
}

void loadFolder(AbSide& side, const fs::path& folder) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file() || !kShaderExtensions.count(it->path().extension().string()))
      continue;
    const std::string rel = fs::relative(it->path(), folder).generic_string();
    if (fs::is_regular_file(gpu::shaderRoot() / rel)) override(side, rel, it->path());
  }
  if (ec) throw InputError(side.argument + ": cannot list the folder: " + ec.message());
  if (side.files.empty())
    throw InputError(side.argument +
                     ": a shader folder for --ab holds files at the project's shader paths "
                     "(e.g. brdf/brdf.glsl, ibl/pixel_color.glsl); this one holds none");
}

}  // namespace

AbSide loadAbSide(const std::string& argument, const gpu::IncludeOptions& common) {
  AbSide side{argument, "", {}, common};
  const fs::path path(argument);
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    throw InputError(argument +
                     ": --ab expects a BRDF file, a shader folder or a mapping file; "
                     "no such file or folder");
  if (fs::is_directory(status)) {
    side.kind = "shader folder";
    loadFolder(side, path);
  } else if (!fs::is_regular_file(status)) {
    throw InputError(argument + ": --ab reads a regular file or a folder; this is neither");
  } else if (path.extension() == ".json") {
    side.kind = "mapping file";
    const check::BrdfMapping mapping = check::loadBrdfMapping(path);
    side.overrides.overrides["brdf/brdf.glsl"] =
        check::mappedBrdf(mapping, check::withMappedModel({}, mapping.model));
    side.files.push_back("brdf/brdf.glsl");
  } else {
    side.kind = "BRDF file";
    override(side, "brdf/brdf.glsl", path);
  }
  return side;
}

}  // namespace pbrcheck::bench
