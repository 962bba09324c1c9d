// `pbrcheck validate`: reads and checks every input, runs the stages of check/validate.h, prints
// each result, writes the result document (--json, --out) and exits 0 when every check passes.
#include <filesystem>
#include <iostream>
#include <optional>

#include "check/reference_block.h"
#include "check/result.h"
#include "check/sweep.h"
#include "check/validate.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/store_options.h"
#include "gpu/context.h"
#include "ibl/environments.h"
#include "io/error.h"
#include "io/output_set.h"
#include "reports/result_files.h"
#include "reports/terminal.h"

namespace pbrcheck::cli {
namespace {

// `value` of `option` through `parse` into `field`, unless it is empty; InputError naming the
// option and the choices otherwise.
template <class E>
void parseInto(E& field, const char* option, const std::string& value,
               std::optional<E> (*parse)(std::string_view), const char* what) {
  if (value.empty()) return;
  const auto e = parse(value);
  if (!e) throw InputError(std::string(option) + " " + value + ": unknown " + what);
  field = *e;
}

// The reference model: `m` (the default, or a mapping's "model") with the CLI's options over it.
ref::BrdfModel modelFrom(const ValidateOptions& o, ref::BrdfModel m) {
  parseInto(m.geometry, "--geometry", o.geometry, ref::parseGeometryModel,
            "model (smith-schlick-direct, smith-schlick-ibl, smith-ggx-height-correlated)");
  parseInto(m.diffuse, "--diffuse", o.diffuse, ref::parseDiffuseModel,
            "model (lambert, lambert-fresnel-weighted, burley, burley-alpha)");
  parseInto(m.falloff, "--light", o.light, ref::parseLightFalloff,
            "falloff (windowed, inverse-square, khr-range, directional)");
  parseInto(m.f90, "--f90", o.f90, ref::parseGrazingReflectance,
            "grazing reflectance (one, filament, unreal)");
  if (o.light_floor) m.light_distance_floor = *o.light_floor;
  if (o.light_cutoff) m.light_cutoff = true;
  if (o.min_roughness) m.min_roughness = *o.min_roughness;
  if (o.min_NoV) m.min_NoV = *o.min_NoV;
  return m;
}

// A shader of the user's own (--brdf, --brdf-map): the frame and the IBL mutants, which use the
// shipped shaders, are left out.
bool ownBrdf(const ValidateOptions& o) { return !o.brdf_file.empty() || !o.brdf_map_file.empty(); }

// The mutants of the BRDF stage; for --brdf-map their find/replace applies to the user's file
// (the text of the BRDF under test; the glue is around it).
std::optional<check::MutantSet> brdfMutants(const ValidateOptions& o,
                                            const check::BrdfUnderTest& brdf) {
  if (!o.mutants && o.mutants_file.empty()) return std::nullopt;
  if (ownBrdf(o) && o.mutants_file.empty())
    throw InputError("--mutants seeds its bugs into brdf/brdf.glsl; for " +
                     (o.brdf_file.empty()
                          ? "--brdf-map " + o.brdf_map_file + " (" + brdf.display_name + ")"
                          : "--brdf " + o.brdf_file) +
                     " give mutants of your own with --mutants-file FILE");
  auto set = check::loadMutants(o.mutants_file.empty() ? check::shippedMutantsFile()
                                                       : std::filesystem::path(o.mutants_file));
  for (const auto& m : set.mutants) check::applyMutant(brdf, m);  // each applies once
  return set;
}

std::optional<check::IblStageOptions> iblOptions(const ValidateOptions& o) {
  if (o.no_ibl) return std::nullopt;
  check::IblStageOptions ibl;
  if (o.long_run) {
    ibl.equivalence_bake.size = 64;
    ibl.lookup_samples = 100000;
    ibl.accuracy.texels_per_axis = 9;
    ibl.accuracy_environments = {"builtin:sky", "builtin:studio", "builtin:gradient"};
  }
  if (!o.ibl_environments.empty()) {
    for (const auto& spec : o.ibl_environments)
      if (spec.rfind("builtin:", 0) != 0) ibl::loadEnvironment(spec);  // a bad file: exit 2 now
    ibl.equivalence_environments = o.ibl_environments;
    ibl.accuracy_environments = o.ibl_environments;
    ibl.split_sum_environments = o.ibl_environments;
  }
  ibl.mutants = o.mutants && !ownBrdf(o);
  return ibl;
}

// Every input, read and checked before the GPU is touched.
check::ValidateOptions stageOptions(const ValidateOptions& o) {
  check::ValidateOptions v;
  v.brdf.sweep = o.sweep_file.empty() ? check::defaultSweep() : check::loadSweep(o.sweep_file);
  if (o.sweep_file.empty() == false) v.brdf.sweep_source = o.sweep_file;
  if (o.count) v.brdf.sweep.count = *o.count;
  if (o.long_run && !o.count) v.brdf.sweep.count = 10'000'000;
  v.brdf.strict = o.strict;
  if (!o.brdf_map_file.empty()) {
    v.brdf_map = check::loadBrdfMapping(o.brdf_map_file);
    v.brdf.approximations = v.brdf_map->approximations;
  }
  // Explicit CLI model options override the mapping's "model".
  v.brdf.model =
      modelFrom(o, v.brdf_map ? check::withMappedModel({}, v.brdf_map->model) : ref::BrdfModel{});
  if (v.brdf_map)
    v.brdf.brdf = check::mappedBrdf(*v.brdf_map, v.brdf.model);
  else if (!o.brdf_file.empty())
    v.brdf.brdf = check::userBrdf(o.brdf_file);
  v.brdf.mutants = brdfMutants(o, v.brdf.brdf);
  v.ibl = iblOptions(o);
  // The frame is drawn with the shipped shaders: it is left out when validating a shader of one's
  // own (--brdf, --brdf-map).
  if (!o.no_frame && !ownBrdf(o)) {
    v.frame.emplace();
    v.frame->mutants = o.mutants;
    v.frame->model = v.brdf.model;
  }
  v.brdf.part.shard = o.shard;
  if (v.ibl) v.ibl->part.shard = o.shard;
  if (v.frame) v.frame->part.shard = o.shard;
  reports::checkOutputFile(o.json_file, "--json");
  return v;
}

void printInputs(std::ostream& out, const check::ValidateOptions& v) {
  const auto& m = v.brdf.model;
  out << "BRDF under test: " << v.brdf.brdf.display_name;
  if (v.brdf_map) out << ", mapped by " << v.brdf_map->file.string() << " (generated glue)";
  out << "\n"
      << "Reference model: geometry " << ref::name(m.geometry) << ", diffuse "
      << ref::name(m.diffuse) << ", light " << ref::name(m.falloff) << " (d^2 floor "
      << m.light_distance_floor << (m.light_cutoff ? ", cut off at the range" : "")
      << "), min roughness " << m.min_roughness << ", min NoV " << m.min_NoV
      << (m.f90 == ref::GrazingReflectance::kOne ? "" : ", f90 " + std::string(ref::name(m.f90)))
      << "\n"
      << "Sweep: " << v.brdf.sweep.count << " configurations, seed " << v.brdf.sweep.seed << " ("
      << v.brdf.sweep_source << ")\n"
      << "Tolerance: |gpu - ref| <= " << check::kBoundSafetyFactor
      << " x fp32 error bound of the reference's own operations (GLSL 4.60 §4.7.1)\n\n"
      << std::flush;
}

}  // namespace

void addValidateCommand(CLI::App& app, ValidateOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "validate",
      "Cross-check the GLSL BRDF on the GPU against the double-precision reference over a "
      "material and direction sweep");
  addGpuOptions(*sub, o.gpu);
  addStoreOptions(*sub, o.store);
  sub->add_option("--sweep", o.sweep_file,
                  "Sweep description (JSON); the built-in default otherwise (--print-sweep)");
  sub->add_option("--count", o.count, "Configurations in the sweep (overrides the file)")
      ->check(CLI::Range(int64_t{1}, int64_t{100'000'000}));
  sub->add_option("--json", o.json_file, "Write the full result as JSON");
  sub->add_option("--out", o.out_dir,
                  "Write the result as a folder for pbrcheck report: validate.json (as --json) "
                  "and the images of the checks (the split-sum table, the prefiltered levels, "
                  "the checked frame and its reference and error)");
  CLI::Option* brdf = sub->add_option("--brdf", o.brdf_file,
                                      "Validate this GLSL file instead of brdf/brdf.glsl "
                                      "(docs/BRING_YOUR_OWN_SHADER.md)");
  sub->add_option("--brdf-map", o.brdf_map_file,
                  "Validate a GLSL file as it is written: a JSON mapping names which of its "
                  "functions computes which term, and pbrcheck generates the entry points "
                  "(docs/BRING_YOUR_OWN_SHADER.md)")
      ->excludes(brdf);
  sub->add_flag("--mutants", o.mutants,
                "Also run every seeded shader bug of brdf/mutants.json and print the mutation "
                "score");
  sub->add_option("--mutants-file", o.mutants_file,
                  "Mutants of your own (same format as brdf/mutants.json) for --brdf or "
                  "--brdf-map (applied to the mapped shader's own text)");
  sub->add_flag("--print-sweep", o.print_sweep, "Print the built-in sweep as JSON and exit");
  sub->add_option("--geometry", o.geometry,
                  "Geometry term of the reference: smith-schlick-direct (default), "
                  "smith-schlick-ibl, smith-ggx-height-correlated");
  sub->add_option("--diffuse", o.diffuse,
                  "Diffuse term of the reference: lambert (default), lambert-fresnel-weighted, "
                  "burley (Burley 2012 with perceptual roughness: Unreal, Godot), burley-alpha "
                  "(with alpha = roughness^2: Filament)");
  sub->add_option("--light", o.light,
                  "Point light falloff of the reference: windowed (default; Karis 2013), "
                  "inverse-square, khr-range (KHR_lights_punctual), directional (no falloff)");
  sub->add_option("--f90", o.f90,
                  "Schlick's grazing reflectance f90 in the reference: one (default), filament "
                  "(saturate(dot(f0, 50 * 0.33))), unreal (saturate(50 f0.g))");
  sub->add_option("--light-floor", o.light_floor,
                  "Floor of d^2 in the falloff, max(d^2, floor) (default 1e-4; 0 for a plain "
                  "1 / d^2)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_flag(
      "--light-cutoff", o.light_cutoff,
      "A hard cutoff of the falloff at the light's range: 0 for d >= range (lights culled "
      "by their volume)");
  sub->add_option("--min-roughness", o.min_roughness,
                  "Roughness clamp of D_GGX in the reference (default 0.045)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--min-nov", o.min_NoV, "NoV clamp in the reference (default 1e-4)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_flag("--no-ibl", o.no_ibl, "Leave out the image-based lighting checks");
  sub->add_flag("--no-frame", o.no_frame, "Leave out the pixel-level check of a whole frame");
  sub->add_flag("--strict", o.strict,
                "Fail the run on a robustness finding (NaN or Inf where the model is undefined: "
                "V = -L, a mirror's delta, both directions on the horizon); a warning otherwise");
  sub->add_option("--ibl-env", o.ibl_environments,
                  "Environment of the IBL checks (repeatable): a .hdr/.exr file or builtin:NAME; "
                  "default builtin:sky and builtin:studio")
      ->take_all();
  sub->add_flag("--long", o.long_run,
                "The long sweeps: 10^7 BRDF configurations, the IBL equivalence at 64^2 with "
                "10^5 lookups, accuracy on every built-in environment");
  addShardOption(*sub, o.shard,
                 "a contiguous part of the sweep and every Nth of the other work (a stage's own "
                 "checks, each mutant)");
  sub->add_flag("--quiet", o.quiet, "Print the verdict only");
}

int runValidate(const ValidateOptions& o) {
  if (o.print_sweep) {
    std::cout << check::defaultSweepJson();
    return kExitPass;
  }
  checkShardStore(o.store, o.shard);
  check::referenceIsa();  // PBRCHECK_REFERENCE_ISA, an input error before any output
  const check::ValidateOptions inputs = stageOptions(o);
  std::optional<OutputSet> set;  // the --out folder, checked before any work
  if (!o.out_dir.empty()) set.emplace(o.out_dir, "--out", "pbrcheck validate");
  auto ctx = gpu::Context::create({.device = o.gpu.device, .debug = true, .driver = o.gpu.driver});
  check::ResultDocument doc;
  doc.tool = "pbrcheck validate";
  doc.provenance = check::currentProvenance(ctx->info());
  std::ostream& out = std::cout;
  if (!o.quiet) {
    reports::printProvenance(out, doc.provenance);
    printInputs(out, inputs);
  }
  Progress progress({.quiet = o.quiet, .log = o.quiet ? nullptr : &out});
  if (!o.shard.whole()) doc.shard = o.shard;
  for (const auto& stage : check::validateStages(inputs)) {
    check::StageResult result = stage.run(progress);
    if (result.shard && !result.shard->checks && result.mutants.empty())
      continue;  // none of this stage's work is this shard's
    doc.stages.push_back(std::move(result));
    if (!o.quiet) reports::printStage(out, doc.stages.back());
  }
  doc.gl_messages = ctx->takeDebugMessages();
  // --json first: it holds no images (--out records those it writes).
  if (!o.json_file.empty()) reports::writeResultFile(o.json_file, doc);
  if (set) {
    reports::writeResultFolder(set->staging(), doc, "validate.json");
    set->commit();
  }
  reports::printVerdict(out, "validate", doc);
  storeRun(o.store, runIdOf(o.store), doc, out);
  return doc.pass() ? kExitPass : kExitCheckFailed;
}

}  // namespace pbrcheck::cli
