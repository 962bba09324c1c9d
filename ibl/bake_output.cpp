#include "ibl/bake_output.h"

#include <cctype>
#include <filesystem>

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

Image stackedToCross(const Image& stacked) {
  const int n = stacked.width;
  Image im;
  im.width = 4 * n;
  im.height = 3 * n;
  im.channels = stacked.channels;
  im.pixels.assign(static_cast<size_t>(im.width) * im.height * im.channels, 0.0f);
  // (column, row) of each face in the cross, in OpenGL's face order +X, -X, +Y, -Y, +Z, -Z.
  constexpr int kCell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  for (int face = 0; face < 6 && (face + 1) * n <= stacked.height; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int c = 0; c < im.channels; ++c)
          im.at(kCell[face][0] * n + i, kCell[face][1] * n + j, c) = stacked.at(i, face * n + j, c);
  return im;
}

Image cubeCrossImage(const ref::EnvTexels& env, const ref::PyramidLayout& p, int level) {
  return stackedToCross(cubeLevelImage(env, p, level));
}

ExrWriteOptions dfgExrOptions(const BakeParams& p, bool float32) {
  ExrWriteOptions o;
  o.half = !float32;
  o.channel_names = {"R", "G"};
  const bool ms = p.dfg_form == ref::DfgForm::kMultiscatter;
  o.attributes = {
      {"pbrcheck:x_axis", "NoV = (x + 0.5) / width"},
      {"pbrcheck:y_axis",
       "perceptual roughness = (y + 0.5) / height; row 0 (the top) is the smoothest"},
      {"pbrcheck:channels", ms ? "R = B, G = A + B (Filament's multiscatter form): specular = "
                                 "mix(R, G, f0)"
                               : "R = A, G = B: specular = f0 R + G (Karis 2013)"},
      {"pbrcheck:geometry", name(p.dfg_geometry)},
      {"pbrcheck:samples", std::to_string(p.dfg_samples)}};
  return o;
}

ExrWriteOptions prefilteredExrOptions(const BakeParams& p, int level) {
  ExrWriteOptions o;
  o.half = false;
  o.envmap = "cube";
  o.attributes = {{"pbrcheck:level", std::to_string(level)},
                  {"pbrcheck:roughness", str(p.levelRoughness(level))},
                  {"pbrcheck:lod_mapping", name(p.lod_mapping)},
                  {"pbrcheck:faces", kFaceOrder}};
  return o;
}

ExrWriteOptions irradianceExrOptions() {
  ExrWriteOptions o;
  o.half = false;
  o.envmap = "cube";
  o.attributes = {{"pbrcheck:irradiance", "E / pi (Lambert shading is diffuse_color * value)"},
                  {"pbrcheck:faces", kFaceOrder}};
  return o;
}

std::string environmentStem(const std::string& spec) {
  std::string s = std::filesystem::path(spec).stem().string();
  if (spec.rfind("builtin:", 0) == 0) s = "builtin_" + spec.substr(8);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return s;
}

}  // namespace pbrcheck::ibl
