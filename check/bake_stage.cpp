#include "check/bake_stage.h"

#include <cstdio>

#include "ibl/bake_output.h"

namespace pbrcheck::check {
namespace {

StageImage file(std::string name, std::string caption, StageImage::Kind kind, Image image,
                ExrWriteOptions exr) {
  StageImage im;
  im.id = name.substr(0, name.find('.'));
  im.file = std::move(name);
  im.caption = std::move(caption);
  im.kind = kind;
  im.image = std::move(image);
  im.exr = std::move(exr);
  return im;
}

}  // namespace

StageResult bakeResult(const ibl::BakeResult& bake, const std::string& source,
                       const Image& source_image, bool float32, double seconds) {
  const ibl::BakeParams& p = bake.params;
  StageResult r;
  r.id = "bake";
  r.title = "Bake of " + source;
  r.parameters = {{"source", source},
                  {"source_image",
                   {{"width", source_image.width},
                    {"height", source_image.height},
                    {"pixel_sha1", pixelHash(source_image)},
                    {"channels", source_image.source_channels}}},
                  {"bake", ibl::bakeParamsJson(p)}};
  r.images.push_back(file("dfg.exr", "split-sum table (A red, B green)", StageImage::Kind::kTable,
                          ibl::dfgImage(bake), ibl::dfgExrOptions(p, float32)));
  for (int level = 0; level < p.levels; ++level) {
    char caption[64];
    std::snprintf(caption, sizeof caption, "level %d, roughness %.3g", level,
                  p.levelRoughness(level));
    r.images.push_back(file("prefiltered_" + std::to_string(level) + ".exr", caption,
                            StageImage::Kind::kRadiance,
                            ibl::cubeLevelImage(bake.env, bake.layout.prefiltered, level),
                            ibl::prefilteredExrOptions(p, level)));
  }
  r.images.push_back(file("irradiance.exr", "irradiance E / pi", StageImage::Kind::kRadiance,
                          ibl::cubeLevelImage(bake.env, bake.layout.irradiance, 0),
                          ibl::irradianceExrOptions()));
  for (const auto& t : bake.timings) r.timing.phases.push_back({t.stage + " (GPU)", t.ms / 1e3});
  r.timing.seconds = seconds;
  return r;
}

}  // namespace pbrcheck::check
