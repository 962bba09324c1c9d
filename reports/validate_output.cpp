#include "reports/validate_output.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "io/files.h"
#include "reference/dfg.h"
#include "reference/glsl_float.h"

namespace pbrcheck::reports {
namespace {

namespace fs = std::filesystem;
using G = ref::GlslFloat;

Image blank(int w, int h, int channels) {
  Image im;
  im.width = w;
  im.height = h;
  im.channels = channels;
  im.pixels.assign(static_cast<size_t>(w) * h * channels, 0.0f);
  return im;
}

// The GPU's table, the reference's (the same estimator on the same sequence, in double with its
// fp32 bound) and the error over the tolerance of check/term_stats.h, per texel.
struct DfgImages {
  Image gpu, reference, error;
};

DfgImages dfgImages(const ibl::BakeResult& b, const ref::BrdfModel& model) {
  const auto& L = b.layout.dfg;
  const auto& P = b.params;
  const int w = L.width, h = L.height;
  DfgImages out{blank(w, h, 3), blank(w, h, 3), blank(w, h, 1)};
  const bool ms = P.dfg_form == ref::DfgForm::kMultiscatter;
  tbb::parallel_for(0, w * h, [&](int k) {
    const int x = k % w, y = k / w;
    const G NoV = (G(double(x)) + G(0.5)) / G(double(w));
    const G roughness = (G(double(y)) + G(0.5)) / G(double(h));
    const auto AB =
        ref::integrateDFG(NoV, roughness, b.dfg_sequence, P.dfg_samples, P.dfg_geometry, model);
    const G r[2] = {ms ? AB.y : AB.x, ms ? AB.x + AB.y : AB.y};
    const glm::vec4& g = b.env[static_cast<size_t>(L.offset + k)];
    double worst = 0.0;
    for (int c = 0; c < 2; ++c) {
      out.gpu.at(x, y, c) = g[c];
      out.reference.at(x, y, c) = static_cast<float>(r[c].value);
      const double allowed = check::kBoundSafetyFactor * r[c].bound + ref::kFltMin;
      worst = std::max(worst, std::abs(double(g[c]) - r[c].value) / allowed);
    }
    out.error.at(x, y, 0) = static_cast<float>(std::min(worst, 1e30));
  });
  return out;
}

void add(std::vector<fs::path>& written, nlohmann::json& list, const fs::path& dir,
         const std::string& key, const std::string& name, const Image& image,
         const std::vector<std::string>& channels = {}) {
  const fs::path file = dir / "images" / name;
  writeExr(file, image, {.half = false, .channel_names = channels});
  written.push_back(file);
  list[key] = "images/" + name;
}

}  // namespace

std::string fileStem(const std::string& spec) {
  std::string s = fs::path(spec).stem().string();
  if (spec.rfind("builtin:", 0) == 0) s = "builtin_" + spec.substr(8);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return s;
}

Image cubeCross(const std::vector<glm::vec4>& texels, const ref::PyramidLayout& layout, int level) {
  const int n = layout.levelSize(level);
  Image im = blank(4 * n, 3 * n, 3);
  // (column, row) of each face in the cross, in OpenGL's face order +X, -X, +Y, -Y, +Z, -Z.
  constexpr int kCell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::vec4& t = texels[static_cast<size_t>(layout.index(level, face, i, j))];
        for (int c = 0; c < 3; ++c) im.at(kCell[face][0] * n + i, kCell[face][1] * n + j, c) = t[c];
      }
  return im;
}

std::vector<fs::path> writeValidateOutput(const fs::path& dir, const ValidateRun& run,
                                          nlohmann::json doc) {
  std::error_code ec;
  if (!fs::is_directory(fs::absolute(dir).parent_path(), ec))
    throw InputError(dir.string() + ": cannot write --out: folder " +
                     fs::absolute(dir).parent_path().string() + " does not exist");
  fs::create_directories(dir / "images", ec);
  if (ec) throw InputError(dir.string() + ": cannot create: " + ec.message());
  std::vector<fs::path> written;
  nlohmann::json images = nlohmann::json::object();
  if (run.ran_ibl && !run.ibl.equivalence.empty()) {
    const auto& first = run.ibl.equivalence.front();
    const DfgImages dfg = dfgImages(first.result, run.model);
    images["dfg"]["environment"] = first.environment;
    add(written, images["dfg"], dir, "gpu", "dfg_gpu.exr", dfg.gpu);
    add(written, images["dfg"], dir, "reference", "dfg_reference.exr", dfg.reference);
    add(written, images["dfg"], dir, "error", "dfg_error.exr", dfg.error, {"Y"});
    for (const auto& eq : run.ibl.equivalence) {
      nlohmann::json levels = nlohmann::json::array();
      const auto& layout = eq.result.layout.prefiltered;
      for (int l = 0; l < layout.levels; ++l) {
        nlohmann::json level{{"level", l},
                             {"roughness", eq.result.params.levelRoughness(l)},
                             {"size", layout.levelSize(l)}};
        add(written, level, dir, "image",
            "prefiltered_" + fileStem(eq.environment) + "_L" + std::to_string(l) + ".exr",
            cubeCross(eq.result.env, layout, l));
        levels.push_back(level);
      }
      images["prefiltered"].push_back({{"environment", eq.environment}, {"levels", levels}});
    }
  }
  if (run.ran_frame) {
    add(written, images["frame"], dir, "gpu", "frame_gpu.exr", run.frame.display);
    add(written, images["frame"], dir, "reference", "frame_reference.exr",
        run.frame.comparison.reference);
    add(written, images["frame"], dir, "error", "frame_error.exr", run.frame.comparison.error,
        {"Y"});
  }
  doc["images"] = images;
  writeFileAtomic(dir / "validate.json", doc.dump(2) + "\n");
  written.push_back(dir / "validate.json");
  return written;
}

}  // namespace pbrcheck::reports
