#include <cstdio>
#include <iostream>

#include "check/bake_stage.h"
#include "check/result.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/store_options.h"
#include "gpu/context.h"
#include "ibl/bake.h"
#include "ibl/environments.h"
#include "io/error.h"
#include "io/output_set.h"
#include "reports/result_files.h"
#include "util/stopwatch.h"

namespace pbrcheck::cli {

void addBakeCommand(CLI::App& app, BakeOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "bake",
      "Bake an environment for image-based lighting on the GPU: the split-sum DFG table, the "
      "GGX-prefiltered levels and the irradiance cube, as EXR files with bake.json");
  addGpuOptions(*sub, o.gpu);
  addStoreOptions(*sub, o.store);
  sub->add_option("environment", o.environment,
                  "Equirectangular .hdr/.exr (or a six-face EXR strip), or builtin:white, "
                  "builtin:sky, builtin:studio, builtin:gradient")
      ->required();
  sub->add_option("-o,--output", o.output, "Output folder (created if missing)")->required();
  sub->add_option("--size", o.size, "Face size of level 0 (power of two; default 256)");
  sub->add_option("--levels", o.levels, "Prefiltered levels (default 5: 256 .. 16)");
  sub->add_option("--samples", o.samples, "GGX samples per prefiltered texel (default 1024)");
  sub->add_option("--lod-mapping", o.lod_mapping,
                  "Roughness of level l and the runtime lod: linear (lod = r (levels - 1), "
                  "default) or filament (lod = r (2 - r) (levels - 1))");
  sub->add_option("--fis-k", o.fis_k,
                  "Filtered importance sampling bias K: lod += 0.5 log2(K) (default 4; 1 for "
                  "Krivanek & Colbert's own)");
  sub->add_option("--irradiance-size", o.irradiance_size, "Irradiance face size (default 32)");
  sub->add_option(
      "--irradiance-source-size", o.irradiance_source_size,
      "Face size of the source level convolved for irradiance (default 64, at most 64)");
  sub->add_option("--dfg-size", o.dfg_size, "DFG table size (default 128)");
  sub->add_option("--dfg-samples", o.dfg_samples, "GGX samples per DFG texel (default 1024)");
  sub->add_option("--dfg-geometry", o.dfg_geometry,
                  "smith-schlick-ibl (k = r^2 / 2, default) or smith-ggx-height-correlated");
  sub->add_option("--dfg-form", o.dfg_form,
                  "single (R = A, G = B; default) or multiscatter (R = B, G = A + B, Filament)");
  sub->add_flag("--float32", o.float32,
                "Write the DFG table as 32-bit float too (cubes always are)");
  sub->add_flag("--quiet", o.quiet, "Print the files written only");
}

int runBake(const BakeOptions& o) {
  ibl::BakeParams p;
  p.size = o.size;
  p.levels = o.levels;
  p.samples = o.samples;
  if (o.lod_mapping == "linear")
    p.lod_mapping = ref::LodMapping::kLinear;
  else if (o.lod_mapping == "filament")
    p.lod_mapping = ref::LodMapping::kFilament;
  else
    throw InputError("--lod-mapping " + o.lod_mapping + ": expected linear or filament");
  p.fis_k = o.fis_k;
  p.irradiance_size = o.irradiance_size;
  p.irradiance_source_size = o.irradiance_source_size;
  p.dfg_size = o.dfg_size;
  p.dfg_samples = o.dfg_samples;
  if (o.dfg_geometry == "smith-schlick-ibl")
    p.dfg_geometry = ref::DfgGeometry::kSmithSchlickIbl;
  else if (o.dfg_geometry == "smith-ggx-height-correlated")
    p.dfg_geometry = ref::DfgGeometry::kSmithGgxHeightCorrelated;
  else
    throw InputError("--dfg-geometry " + o.dfg_geometry +
                     ": expected smith-schlick-ibl or smith-ggx-height-correlated");
  if (o.dfg_form == "single")
    p.dfg_form = ref::DfgForm::kSingle;
  else if (o.dfg_form == "multiscatter")
    p.dfg_form = ref::DfgForm::kMultiscatter;
  else
    throw InputError("--dfg-form " + o.dfg_form + ": expected single or multiscatter");
  if (const auto problem = p.validate(); !problem.empty()) throw InputError("bake: " + problem);

  OutputSet set(o.output, "-o", "pbrcheck bake");         // checked before any work
  const Image env = ibl::loadEnvironment(o.environment);  // input errors before the GPU
  auto ctx = gpu::Context::create({.device = o.gpu.device, .debug = true, .driver = o.gpu.driver});
  if (!o.quiet)
    std::cout << "GPU: " << ctx->info().renderer << " | " << ctx->info().version << " ["
              << ctx->info().platform << "]\n"
              << "Environment: " << o.environment << " (" << env.width << " x " << env.height
              << ")\n";
  const util::Stopwatch clock;
  ibl::Baker baker(p);
  // A stage counter: the stages differ too much in cost for an estimate of the time left.
  Progress bar({.quiet = o.quiet});
  bar.start("bake", static_cast<int64_t>(ibl::kBakeStages.size()), false);
  const ibl::BakeResult result = baker.bake(env, bar);
  bar.finish();
  check::ResultDocument doc{
      "pbrcheck bake",
      check::currentProvenance(ctx->info()),
      {check::bakeResult(result, o.environment, env, o.float32, clock.seconds())},
      ctx->takeDebugMessages()};
  const auto files = reports::writeResultFolder(set.staging(), doc, "bake.json");
  set.commit();
  if (!o.quiet) {
    std::printf("Bake: %.0f ms on the GPU (", result.total_ms);
    for (size_t i = 0; i < result.timings.size(); ++i)
      std::printf("%s%s %.0f", i ? ", " : "", result.timings[i].stage.c_str(),
                  result.timings[i].ms);
    std::printf(" ms)\n");
  }
  for (const auto& f : files) std::cout << set.committed(f).string() << "\n";
  storeRun(o.store, runIdOf(o.store), doc, std::cout);
  return kExitPass;
}

}  // namespace pbrcheck::cli
