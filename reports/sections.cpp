// What the report's sections share: the stages of a result set and the images for looking at.
#include <algorithm>
#include <cmath>

#include "check/frame_check.h"
#include "reports/sections.h"

namespace pbrcheck::reports {

std::vector<StageOf> stagesOf(const ResultSet& set) {
  std::vector<StageOf> out;
  for (const auto* f : set.documents())
    for (const auto& s : f->doc.stages) out.push_back({f, &s});
  return out;
}

StageOf findStage(const ResultSet& set, const std::string& id) {
  for (const auto& s : stagesOf(set))
    if (s.stage->id == id) return s;
  return {nullptr, nullptr};
}

std::vector<StageId> stageIds(const Runs& runs, bool (*has)(const check::StageResult&)) {
  std::vector<StageId> ids;
  for (const auto& set : runs.sets)
    for (const auto& s : stagesOf(set)) {
      const auto seen = [&](const StageId& i) { return i.first == s.stage->id; };
      if (has(*s.stage) && std::none_of(ids.begin(), ids.end(), seen))
        ids.push_back({s.stage->id, s.stage->title});
    }
  return ids;
}

bool hasMeasurements(const Runs& runs, const std::string& stage_id) {
  for (const auto& set : runs.sets)
    if (const auto* s = findStage(set, stage_id).stage; s && !s->measurements.empty()) return true;
  return false;
}

Image toneMapped(Image im) {
  for (float& v : im.pixels) {
    const double x = std::max(0.0f, v) / (1.0 + std::max(0.0f, v));
    v = static_cast<float>(x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055);
  }
  return im;
}

Image differenceHeatMap(const Image& a, const Image& b) {
  Image d;
  d.width = a.width;
  d.height = a.height;
  d.channels = 1;
  d.pixels.assign(static_cast<size_t>(a.width) * a.height, 0.0f);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      float m = 0.0f;
      for (int c = 0; c < std::min(a.channels, b.channels); ++c)
        m = std::max(m, std::abs(a.at(x, y, c) - b.at(x, y, c)));
      d.at(x, y, 0) = (std::clamp(std::log10(std::max(m, 1e-12f)), -6.0f, 0.0f) + 6.0f) / 6.0f;
    }
  return colorMapped(d, "magma");
}

Image errorHeatMapOf(const Image& error) { return check::errorHeatMap(error); }

Image readStageImage(const ResultFile& file, const check::StageImage& image, int channels) {
  return readImage(file.imagePath(image),
                   {.channels = channels,
                    .require_nonnegative = image.kind != check::StageImage::Kind::kRadiance});
}

}  // namespace pbrcheck::reports
