#include <algorithm>
#include <cstdio>
#include <iostream>

#include "check/frame_check.h"
#include "check/frame_stage.h"
#include "check/result.h"
#include "cli/commands.h"
#include "cli/store_options.h"
#include "gpu/context.h"
#include "io/error.h"
#include "io/files.h"
#include "io/output_set.h"
#include "render/renderer.h"
#include "reports/pixel_probe.h"
#include "reports/result_files.h"
#include "reports/terminal.h"
#include "util/stopwatch.h"

namespace pbrcheck::cli {

void addRenderCommand(CLI::App& app, RenderOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "render",
      "Render a scene headless with the production shaders: the linear frame (EXR) and the "
      "display frame (PNG); with --check, every pixel recomputed by the reference");
  addGpuOptions(*sub, o.gpu);
  addStoreOptions(*sub, o.store);
  sub->add_option("scene", o.scene_file, "Scene file (JSON); the built-in default scene otherwise");
  sub->add_option("-o,--output", o.output, "Output folder (created if missing)")->required();
  sub->add_option("--set", o.sets,
                  "Override a scene value: PATH=VALUE, e.g. entities.sphere.material.roughness=0.3 "
                  "(repeatable)")
      ->take_all();
  sub->add_option("--width", o.width, "Frame width (overrides the scene's)")
      ->check(CLI::Range(1, 16384));
  sub->add_option("--height", o.height, "Frame height (overrides the scene's)")
      ->check(CLI::Range(1, 16384));
  sub->add_option("--bake-size", o.bake_size,
                  "Face size of the environment's bake (power of two, default 256)");
  sub->add_flag("--check", o.check,
                "Also recompute every pixel in the reference: check.json, error.exr and error.png "
                "(a heat map); exit 1 when a pixel is beyond its tolerance");
  sub->add_option("--probe", o.probes,
                  "Print what the shader saw and computed at pixel X,Y (row 0 at the top) of the "
                  "check frame (repeatable)")
      ->take_all();
  addShaderOption(*sub, o.shaders);
  sub->add_flag("--quiet", o.quiet, "Print the files written only");
}

namespace {

render::RendererOptions rendererOptions(const RenderOptions& o) {
  render::RendererOptions options;
  options.overrides = shaderOverrides(o.shaders);
  options.bake.size = o.bake_size;
  // The irradiance map and its source shrink with a small bake.
  options.bake.irradiance_source_size = std::min(options.bake.irradiance_source_size, o.bake_size);
  options.bake.irradiance_size =
      std::min(options.bake.irradiance_size, std::max(1, o.bake_size / 2));
  if (options.bake.levels > options.bake.sourceLevels())  // a size too small for the levels
    throw InputError("--bake-size " + std::to_string(o.bake_size) + ": the renderer's " +
                     std::to_string(options.bake.levels) +
                     " prefiltered levels need a bake size of at least " +
                     std::to_string(1 << (options.bake.levels - 1)));
  if (const auto problem = options.bake.validate(); !problem.empty())
    throw InputError("--bake-size " + std::to_string(o.bake_size) + ": " + problem);
  return options;
}

std::vector<std::pair<int, int>> probesOf(const RenderOptions& o, const scene::Scene& scene) {
  std::vector<std::pair<int, int>> probes;
  for (const auto& p : o.probes) {
    int x = -1, y = -1;
    char end = 0;
    if (std::sscanf(p.c_str(), "%d,%d%c", &x, &y, &end) != 2 || x < 0 || y < 0 ||
        x >= scene.width || y >= scene.height)
      throw InputError("--probe " + p + ": expected X,Y inside the " + std::to_string(scene.width) +
                       " x " + std::to_string(scene.height) + " frame");
    probes.emplace_back(x, y);
  }
  return probes;
}

// render --check: every pixel of the recorded frame against the reference, as check.json with
// error.exr and error.png (its heat map).
check::ResultDocument checkRendered(render::Renderer& renderer, const render::Frame& recorded,
                                    const check::Provenance& provenance) {
  const util::Stopwatch clock;
  check::FrameComparison cmp = check::checkFrame(recorded, renderer);
  check::StageImage heat;
  heat.id = "error_heat_map";
  heat.caption = "error / tolerance, inferno over log10 in [-4, 1]";
  heat.kind = check::StageImage::Kind::kDisplay;
  heat.file = "error.png";
  heat.image = check::errorHeatMap(cmp.error);
  check::ResultDocument checked{
      "pbrcheck render --check",
      provenance,
      {check::pixelCheckResult("render-check", "Pixel check of the rendered frame", std::move(cmp),
                               renderer.scene())},
      {}};
  checked.stages[0].images.push_back(std::move(heat));
  checked.stages[0].timing = {clock.seconds(), {{"pixel check", clock.seconds()}}};
  return checked;
}

}  // namespace

int runRender(const RenderOptions& o) {
  std::vector<std::string> sets = o.sets;
  if (o.width) sets.push_back("width=" + std::to_string(*o.width));
  if (o.height) sets.push_back("height=" + std::to_string(*o.height));
  const scene::Scene scene =
      o.scene_file.empty() ? scene::defaultScene(sets) : scene::loadScene(o.scene_file, sets);
  const render::RendererOptions options = rendererOptions(o);
  const auto probes = probesOf(o, scene);
  OutputSet set(o.output, "-o", "pbrcheck render");  // checked before any work

  auto ctx = gpu::Context::create({.device = o.gpu.device, .debug = true, .driver = o.gpu.driver});
  check::ResultDocument rendered{"pbrcheck render", check::currentProvenance(ctx->info()), {}, {}};
  if (!o.quiet) reports::printProvenance(std::cout, rendered.provenance);
  render::Renderer renderer(scene, options);
  renderer.renderTimed();  // the first frame compiles the shaders' variants: not the frame's time
  const render::Frame frame = renderer.render();
  rendered.stages.push_back(check::renderResult(frame, renderer));
  rendered.gl_messages = ctx->takeDebugMessages();
  auto files = reports::writeResultFolder(set.staging(), rendered, "render.json");
  int exit_code = kExitPass;
  std::optional<check::ResultDocument> checked_doc;
  if (o.check || !probes.empty()) {
    const render::Frame recorded = renderer.renderRecorded();
    check::ResultDocument checked = checkRendered(renderer, recorded, rendered.provenance);
    checked.gl_messages = ctx->takeDebugMessages();
    const auto more = reports::writeResultFolder(set.staging(), checked, "check.json");
    files.insert(files.end(), more.begin(), more.end());
    if (!o.quiet) reports::printStage(std::cout, checked.stages[0]);
    for (const auto& [x, y] : probes)
      reports::printPixelRecord(std::cout, recorded, renderer, x, y);
    if (!checked.pass()) exit_code = kExitCheckFailed;
    checked_doc = std::move(checked);
  }
  set.commit();  // the frame with its check, as one set
  if (!o.quiet)
    std::printf(
        "Frame %d x %d, %zu triangles: %.1f ms (wall time to glFinish, after a warm-up frame)\n",
        frame.width, frame.height, renderer.triangles(), frame.gpu_ms);
  for (const auto& f : files) std::cout << set.committed(f).string() << "\n";
  // The frame as run ID, its check as ID:check (docs/STORE.md).
  const std::string run_id = runIdOf(o.store);
  storeRun(o.store, run_id, rendered, std::cout);
  if (checked_doc) storeRun(o.store, run_id + ":check", *checked_doc, std::cout);
  return exit_code;
}

}  // namespace pbrcheck::cli
