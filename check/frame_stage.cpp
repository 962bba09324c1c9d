#include "check/frame_stage.h"

#include "check/ibl_stage.h"
#include "gpu/program.h"
#include "gpu/shader_library.h"
#include "ibl/bake_output.h"
#include "util/stopwatch.h"

namespace pbrcheck::check {

scene::Scene frameCheckScene(int width, int height) {
  scene::Scene s = scene::defaultScene(
      {"entities.sphere.material.maps.emissive=true", "entities.sphere.material.maps.opacity=true",
       "entities.sphere.material.emissive=[2.0, 1.5, 1.0]", "post.exposure=1.3", "light.range=6"});
  s.width = width;
  s.height = height;
  return s;
}

render::RendererOptions frameCheckRendererOptions() {
  render::RendererOptions o;
  o.bake = IblStageOptions::smallBake();
  return o;
}

std::filesystem::path frameMutantsFile() { return gpu::shaderRoot() / "render/mutants.json"; }

MutantOutcome runFrameMutant(const Mutant& m, const scene::Scene& s,
                             const render::RendererOptions& options, const ref::BrdfModel& model) {
  render::RendererOptions o = options;
  const gpu::IncludeOptions mutant = mutantOverride(m);
  o.overrides.overrides.insert(mutant.overrides.begin(), mutant.overrides.end());
  try {
    render::Renderer renderer(s, o);
    return mutantOutcome(m, checkFrame(renderer.renderRecorded(), renderer, model).rows);
  } catch (const gpu::ShaderError& e) {
    return uncompiledMutant(m, e.what());
  }
}

StageResult pixelCheckResult(std::string id, std::string title, FrameComparison c,
                             const scene::Scene& scene) {
  StageResult r;
  r.id = std::move(id);
  r.title = std::move(title);
  r.parameters = {{"width", scene.width},
                  {"height", scene.height},
                  {"pixels", c.pixels},
                  {"background", c.background},
                  {"scene", scene::toJson(scene)}};
  r.rows = std::move(c.rows);
  StageImage error;
  error.id = "error";
  error.caption = "error / tolerance";
  error.kind = StageImage::Kind::kError;
  error.file = "error.exr";
  error.exr.channel_names = {"Y"};
  error.image = std::move(c.error);
  r.images.push_back(std::move(error));
  return r;
}

StageResult renderResult(const render::Frame& f, const render::Renderer& renderer) {
  StageResult r;
  r.id = "render";
  r.title = "Render";
  nlohmann::json draws = nlohmann::json::array();
  for (const auto& d : renderer.draws())
    draws.push_back({{"entity", d.entity},
                     {"triangles", d.triangles},
                     {"maps", d.maps},
                     {"transparent", d.transparent},
                     {"displaced", d.displaced}});
  r.parameters = {{"scene", scene::toJson(renderer.scene())},
                  {"draws", draws},
                  {"triangles", renderer.triangles()}};
  StageImage linear;
  linear.id = "frame";
  linear.caption = "the linear frame (RGBA)";
  linear.kind = StageImage::Kind::kRadiance;
  linear.file = "frame.exr";
  linear.image = f.linear;
  StageImage display = linear;
  display.id = "frame_display";
  display.caption = "the display frame";
  display.kind = StageImage::Kind::kDisplay;
  display.file = "frame.png";
  display.image = f.display;
  r.images = {std::move(linear), std::move(display)};
  r.timing.phases.push_back({"frame (wall time to glFinish)", f.gpu_ms / 1e3});
  r.timing.seconds = f.gpu_ms / 1e3;
  return r;
}

namespace {

// The stage's own check: the frame, its reference and the pixel check; the renderer's bake into
// `bake`, for the mutants.
StageResult framePixelCheck(const FrameStageOptions& o,
                            std::shared_ptr<const ibl::KeyedBake>& bake) {
  render::Renderer renderer(o.scene, o.renderer);
  bake = renderer.keyedBake();
  const render::Frame frame = renderer.renderRecorded();
  FrameComparison c = checkFrame(frame, renderer, o.model);
  Image reference = std::move(c.reference);
  StageResult r = pixelCheckResult("frame", "Frame", std::move(c), o.scene);
  auto display = [](std::string id, std::string caption, Image pixels) {
    StageImage im;
    im.id = std::move(id);
    im.caption = std::move(caption);
    im.kind = StageImage::Kind::kDisplay;
    im.image = std::move(pixels);
    return im;
  };
  r.images.insert(r.images.begin(),
                  {display("gpu", "GPU", frame.display),
                   display("reference", "reference (double)", std::move(reference))});
  for (auto& im : r.images) {
    im.id = "frame_" + im.id;
    im.file = "images/" + im.id + ".exr";
  }
  return r;
}

}  // namespace

StageResult runFrameStage(const FrameStageOptions& o, util::Progress& progress) {
  const util::Stopwatch clock;
  const scene::Scene& s = o.scene;
  StageResult r;
  // The checked renderer's bake: a mutant of a file the bake kernels do not include takes it.
  render::RendererOptions mutant_options = o.renderer;
  if (o.part.checks()) {
    progress.start("frame: pixel check of " + std::to_string(s.width) + " x " +
                       std::to_string(s.height) + " pixels",
                   1);
    r = framePixelCheck(o, mutant_options.reuse_bake);
    progress.advance();
    progress.finish();
  } else {
    r.id = "frame";
    r.title = "Frame";
  }
  r.parameters["bake"] = ibl::bakeParamsJson(o.renderer.bake);
  recordPart(r, o.part);
  r.timing.phases.push_back({"pixel check", clock.seconds()});
  if (o.mutants)
    runMutants(r, loadMutants(frameMutantsFile()).mutants, o.part, "frame mutants", "mutants",
               progress,
               [&](const Mutant& m) { return runFrameMutant(m, s, mutant_options, o.model); });
  r.timing.seconds = clock.seconds();
  return r;
}

}  // namespace pbrcheck::check
