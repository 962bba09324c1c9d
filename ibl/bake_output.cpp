#include "ibl/bake_output.h"

#include "io/error.h"
#include "io/files.h"
#include "reports/version.h"

namespace pbrcheck::ibl {
namespace {

using nlohmann::json;

const char* kFaceOrder =
    "faces +X, -X, +Y, -Y, +Z, -Z from top to bottom, each in OpenGL orientation: texel (i, j) "
    "at s = (i + 0.5) / n, t = (j + 0.5) / n (reference/cubemap.h)";

std::string str(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

const char* name(ref::LodMapping m) {
  return m == ref::LodMapping::kFilament ? "filament" : "linear";
}
const char* name(ref::DfgGeometry g) {
  return g == ref::DfgGeometry::kSmithGgxHeightCorrelated ? "smith-ggx-height-correlated"
                                                          : "smith-schlick-ibl";
}
const char* name(ref::DfgForm f) {
  return f == ref::DfgForm::kMultiscatter ? "multiscatter" : "single";
}

}  // namespace

Image dfgImage(const BakeResult& bake) {
  const auto& t = bake.layout.dfg;
  Image img;
  img.width = t.width;
  img.height = t.height;
  img.channels = 2;
  img.pixels.resize(static_cast<size_t>(t.width) * t.height * 2);
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const glm::vec4& v = bake.env[static_cast<size_t>(t.offset + int64_t{y} * t.width + x)];
      img.at(x, y, 0) = v.x;
      img.at(x, y, 1) = v.y;
    }
  return img;
}

Image cubeLevelImage(const ref::EnvTexels& env, const ref::PyramidLayout& p, int level) {
  const int n = p.levelSize(level);
  Image img;
  img.width = n;
  img.height = 6 * n;
  img.channels = 3;
  img.pixels.resize(static_cast<size_t>(n) * 6 * n * 3);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::vec4& v = env[static_cast<size_t>(p.index(level, f, i, j))];
        for (int c = 0; c < 3; ++c) img.at(i, f * n + j, c) = v[c];
      }
  return img;
}

json bakeParamsJson(const BakeParams& p) {
  json levels = json::array();
  for (int l = 0; l < p.levels; ++l) levels.push_back(p.levelRoughness(l));
  return json{{"size", p.size},
              {"levels", p.levels},
              {"level_roughness", levels},
              {"samples", p.samples},
              {"lod_mapping", name(p.lod_mapping)},
              {"fis_k", p.fis_k},
              {"irradiance_size", p.irradiance_size},
              {"irradiance_source_size", p.irradiance_source_size},
              {"dfg_size", p.dfg_size},
              {"dfg_samples", p.dfg_samples},
              {"dfg_geometry", name(p.dfg_geometry)},
              {"dfg_form", name(p.dfg_form)},
              {"sample_sequence",
               "Hammersley (i / N, radical inverse of i), cos and sin of 2 pi v in double"}};
}

std::vector<std::filesystem::path> writeBake(const std::filesystem::path& dir,
                                             const BakeResult& bake, const std::string& source,
                                             const Image& source_image, const gpu::GpuInfo& gpu,
                                             const BakeOutputOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir.string() + ": cannot create the output folder" +
                     (ec ? ": " + ec.message() : std::string()));
  const BakeParams& p = bake.params;
  std::vector<std::filesystem::path> written;
  json images = json::object();
  auto write = [&](const std::string& file, const Image& img, ExrWriteOptions o) {
    writeExr(dir / file, img, o);
    written.push_back(dir / file);
    images[file] = {{"width", img.width},
                    {"height", img.height},
                    {"pixel_sha1", pixelHash(img)},
                    {"half", o.half}};
  };

  {
    ExrWriteOptions o;
    o.half = !options.float32;
    o.channel_names = {"R", "G"};
    const bool ms = p.dfg_form == ref::DfgForm::kMultiscatter;
    o.attributes = {
        {"pbrcheck:x_axis", "NoV = (x + 0.5) / width"},
        {"pbrcheck:y_axis",
         "perceptual roughness = (y + 0.5) / height; row 0 (the top) is the smoothest"},
        {"pbrcheck:channels",
         ms ? "R = B, G = A + B (Filament's multiscatter form): specular = mix(R, G, f0)"
            : "R = A, G = B: specular = f0 R + G (Karis 2013)"},
        {"pbrcheck:geometry", name(p.dfg_geometry)},
        {"pbrcheck:samples", std::to_string(p.dfg_samples)}};
    write("dfg.exr", dfgImage(bake), o);
  }
  for (int level = 0; level < p.levels; ++level) {
    ExrWriteOptions o;
    o.half = false;
    o.envmap = "cube";
    o.attributes = {{"pbrcheck:level", std::to_string(level)},
                    {"pbrcheck:roughness", str(p.levelRoughness(level))},
                    {"pbrcheck:lod_mapping", name(p.lod_mapping)},
                    {"pbrcheck:faces", kFaceOrder}};
    write("prefiltered_" + std::to_string(level) + ".exr",
          cubeLevelImage(bake.env, bake.layout.prefiltered, level), o);
  }
  {
    ExrWriteOptions o;
    o.half = false;
    o.envmap = "cube";
    o.attributes = {{"pbrcheck:irradiance", "E / pi (Lambert shading is diffuse_color * value)"},
                    {"pbrcheck:faces", kFaceOrder}};
    write("irradiance.exr", cubeLevelImage(bake.env, bake.layout.irradiance, 0), o);
  }
  json timings = json::object();
  for (const auto& t : bake.timings) timings[t.stage] = t.ms;
  const json doc{
      {"tool", "pbrcheck bake"},
      {"pbrcheck", std::string(reports::kPbrcheckVersion) + " (" + reports::kPbrcheckCommit + ")"},
      {"source", source},
      {"source_image",
       {{"width", source_image.width},
        {"height", source_image.height},
        {"pixel_sha1", pixelHash(source_image)}}},
      {"gpu",
       {{"renderer", gpu.renderer},
        {"vendor", gpu.vendor},
        {"version", gpu.version},
        {"platform", gpu.platform}}},
      {"params", bakeParamsJson(p)},
      {"images", images},
      {"timing_ms", timings}};
  writeFileAtomic(dir / "bake.json", doc.dump(2) + "\n");
  written.push_back(dir / "bake.json");
  return written;
}

}  // namespace pbrcheck::ibl
