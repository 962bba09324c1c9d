#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "check/brdf_check.h"
#include "check/mutation.h"
#include "check/sweep.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "gpu/context.h"
#include "ibl/environments.h"
#include "io/error.h"
#include "io/files.h"
#include "reports/frame_report.h"
#include "reports/ibl_report.h"
#include "reports/validate_output.h"

namespace pbrcheck::cli {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

ref::BrdfModel modelFrom(const ValidateOptions& o) {
  ref::BrdfModel m;
  if (!o.geometry.empty()) {
    auto g = ref::parseGeometryModel(o.geometry);
    if (!g)
      throw InputError("--geometry " + o.geometry +
                       ": unknown model (smith-schlick-direct, smith-schlick-ibl, "
                       "smith-ggx-height-correlated)");
    m.geometry = *g;
  }
  if (!o.diffuse.empty()) {
    auto d = ref::parseDiffuseModel(o.diffuse);
    if (!d)
      throw InputError("--diffuse " + o.diffuse +
                       ": unknown model (lambert, lambert-fresnel-weighted)");
    m.diffuse = *d;
  }
  if (o.min_roughness) m.min_roughness = *o.min_roughness;
  if (o.min_NoV) m.min_NoV = *o.min_NoV;
  return m;
}

// Output files are checked before any work, so that a bad path costs nothing.
void checkOutputPath(const std::string& file, const char* option) {
  if (file.empty()) return;
  const auto parent = std::filesystem::absolute(file).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec))
    throw InputError(file + ": cannot write " + option + ": folder " + parent.string() +
                     " does not exist");
}

}  // namespace

void addValidateCommand(CLI::App& app, ValidateOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "validate",
      "Cross-check the GLSL BRDF on the GPU against the double-precision reference over a "
      "material and direction sweep");
  addGpuOptions(*sub, o.gpu);
  sub->add_option("--sweep", o.sweep_file,
                  "Sweep description (JSON); the built-in default otherwise (--print-sweep)");
  sub->add_option("--count", o.count, "Configurations in the sweep (overrides the file)")
      ->check(CLI::Range(int64_t{1}, int64_t{100'000'000}));
  sub->add_option("--json", o.json_file, "Write the full result as JSON");
  sub->add_option("--out", o.out_dir,
                  "Write the result as a folder for pbrcheck report: validate.json (as --json) "
                  "and the images of the checks (the split-sum table, the prefiltered levels, "
                  "the checked frame and its reference and error)");
  sub->add_option("--brdf", o.brdf_file,
                  "Validate this GLSL file instead of brdf/brdf.glsl (README: \"Bring your own "
                  "shader\")");
  sub->add_flag("--mutants", o.mutants,
                "Also run every seeded shader bug of brdf/mutants.json and print the mutation "
                "score");
  sub->add_option("--mutants-file", o.mutants_file,
                  "Mutants of your own (same format as brdf/mutants.json) for --brdf");
  sub->add_flag("--print-sweep", o.print_sweep, "Print the built-in sweep as JSON and exit");
  sub->add_option("--geometry", o.geometry,
                  "Geometry term of the reference: smith-schlick-direct (default), "
                  "smith-schlick-ibl, smith-ggx-height-correlated");
  sub->add_option("--diffuse", o.diffuse,
                  "Diffuse term of the reference: lambert (default), lambert-fresnel-weighted");
  sub->add_option("--min-roughness", o.min_roughness,
                  "Roughness clamp of D_GGX in the reference (default 0.045)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--min-nov", o.min_NoV, "NoV clamp in the reference (default 1e-4)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_flag("--no-ibl", o.no_ibl, "Leave out the image-based lighting checks");
  sub->add_flag("--no-frame", o.no_frame, "Leave out the pixel-level check of a whole frame");
  sub->add_option("--ibl-env", o.ibl_environments,
                  "Environment of the IBL checks (repeatable): a .hdr/.exr file or builtin:NAME; "
                  "default builtin:sky and builtin:studio")
      ->take_all();
  sub->add_flag("--long", o.long_run,
                "The long sweeps: 10^7 BRDF configurations, the IBL equivalence at 64^2 with "
                "10^5 lookups, accuracy on every built-in environment");
  sub->add_flag("--quiet", o.quiet, "Print the verdict only");
}

int runValidate(const ValidateOptions& o) {
  if (o.print_sweep) {
    std::cout << check::defaultSweepJson();
    return kExitPass;
  }
  // Every input is read and checked before the GPU is touched.
  check::SweepSpec sweep =
      o.sweep_file.empty() ? check::defaultSweep() : check::loadSweep(o.sweep_file);
  if (o.count) sweep.count = *o.count;
  const ref::BrdfModel model = modelFrom(o);
  const check::BrdfUnderTest brdf =
      o.brdf_file.empty() ? check::shippedBrdf() : check::userBrdf(o.brdf_file);
  std::optional<check::MutantSet> mutants;
  if (o.mutants || !o.mutants_file.empty()) {
    if (!o.brdf_file.empty() && o.mutants_file.empty())
      throw InputError("--mutants seeds its bugs into brdf/brdf.glsl; for --brdf " + o.brdf_file +
                       " give mutants of your own with --mutants-file FILE");
    mutants = check::loadMutants(o.mutants_file.empty() ? check::shippedMutantsFile()
                                                        : std::filesystem::path(o.mutants_file));
    for (const auto& m : mutants->mutants) check::applyMutant(brdf, m);  // each applies once
  }
  checkOutputPath(o.json_file, "--json");
  checkOutputPath(o.out_dir, "--out");
  check::IblValidationOptions ibl_options;
  if (o.long_run) {
    if (!o.count) sweep.count = 10'000'000;
    ibl_options.equivalence_bake.size = 64;
    ibl_options.lookup_samples = 100000;
    ibl_options.accuracy.texels_per_axis = 9;
    ibl_options.accuracy_environments = {"builtin:sky", "builtin:studio", "builtin:gradient"};
  }
  if (!o.ibl_environments.empty()) {
    for (const auto& spec : o.ibl_environments)
      if (spec.rfind("builtin:", 0) != 0) ibl::loadEnvironment(spec);  // a bad file: exit 2 now
    ibl_options.equivalence_environments = o.ibl_environments;
    ibl_options.accuracy_environments = o.ibl_environments;
    ibl_options.split_sum_environments = o.ibl_environments;
  }
  ibl_options.mutants = o.mutants && o.brdf_file.empty();

  auto ctx = gpu::Context::create({.device = o.gpu.device, .debug = true});
  reports::ValidateRun run;
  run.gpu = ctx->info();
  run.brdf = brdf.display_name;
  run.sweep_source = o.sweep_file.empty() ? "built-in default" : o.sweep_file;
  run.sweep = sweep;
  run.model = model;

  std::ostream& out = std::cout;
  if (!o.quiet) {
    out << "pbrcheck " << reports::pbrcheckVersion() << "\n"
        << "GPU: " << run.gpu.renderer << " | " << run.gpu.vendor << " | " << run.gpu.version
        << " [" << run.gpu.platform << "]\n"
        << "BRDF under test: " << brdf.display_name << "\n"
        << "Reference model: geometry " << ref::name(model.geometry) << ", diffuse "
        << ref::name(model.diffuse) << ", min roughness " << model.min_roughness << ", min NoV "
        << model.min_NoV << "\n"
        << "Sweep: " << sweep.count << " configurations, seed " << sweep.seed << " ("
        << run.sweep_source << ")\n"
        << "Tolerance: |gpu - ref| <= " << check::kBoundSafetyFactor
        << " x fp32 error bound of the reference's own operations (GLSL 4.60 §4.7.1)\n\n"
        << std::flush;
  }

  const auto t0 = std::chrono::steady_clock::now();
  check::BrdfKernel kernel(brdf);
  Progress bar("BRDF sweep", sweep.count, {.quiet = o.quiet});
  run.comparison = check::checkBrdf(kernel, sweep, model, 1 << 18,
                                    [&](int64_t done, int64_t) { bar.update(done); });
  bar.finish();
  run.seconds_brdf = secondsSince(t0);
  if (!o.quiet) {
    reports::printTermTable(out, run.comparison);
    out << "\n";
    reports::printWorstCases(out, run.comparison, sweep);
    out << "\n";
  }

  if (mutants) {
    run.ran_mutants = true;
    const auto t1 = std::chrono::steady_clock::now();
    Progress mutant_bar("BRDF mutants", static_cast<int64_t>(mutants->mutants.size()),
                        {.quiet = o.quiet});
    for (const auto& m : mutants->mutants) {
      run.mutants.push_back(check::runMutant(brdf, m, sweep, model));
      mutant_bar.advance();
    }
    mutant_bar.finish();
    run.seconds_mutants = secondsSince(t1);
    if (!o.quiet) {
      reports::printMutationTable(out, run.mutants);
      out << "\n";
    }
  }
  if (!o.no_ibl) {
    run.ran_ibl = true;
    run.ibl = check::validateIbl(ibl_options, model, [&](const std::string& m) {
      if (!o.quiet) out << "... " << m << "\n" << std::flush;
    });
    if (!o.quiet) {
      out << "\n";
      reports::printIblEquivalence(out, run.ibl);
      out << "\n";
      reports::printIblAccuracy(out, run.ibl);
      out << "\n";
      if (!run.ibl.mutants.empty()) {
        out << "IBL mutants (on " << ibl_options.equivalence_environments.front() << "):\n";
        reports::printMutationTable(out, run.ibl.mutants);
        out << "\n";
      }
    }
  }
  // The frame is drawn with the shipped shaders: it is left out when validating a shader of one's
  // own (--brdf).
  if (!o.no_frame && o.brdf_file.empty()) {
    run.ran_frame = true;
    run.frame = check::validateFrame(check::frameCheckScene(), check::frameCheckRendererOptions(),
                                     o.mutants, model, [&](const std::string& m) {
                                       if (!o.quiet) out << "... " << m << "\n" << std::flush;
                                     });
    if (!o.quiet) {
      out << "\n";
      reports::printFrameCheck(out, run.frame.comparison);
      out << "\n";
      if (!run.frame.mutants.empty()) {
        out << "Frame mutants (render/mutants.json):\n";
        reports::printMutationTable(out, run.frame.mutants);
        out << "\n";
      }
    }
  }
  run.debug_messages = ctx->takeDebugMessages();

  if (!o.json_file.empty()) writeFileAtomic(o.json_file, reports::toJson(run).dump(2) + "\n");
  if (!o.out_dir.empty()) reports::writeValidateOutput(o.out_dir, run, reports::toJson(run));

  const bool pass = run.pass();
  char line[256];
  std::snprintf(line, sizeof line, "validate: %s (BRDF %.2f s", pass ? "PASS" : "FAIL",
                run.seconds_brdf);
  out << line;
  if (run.ran_ibl) {
    std::snprintf(line, sizeof line, ", IBL %.1f s: equivalence %s, accuracy %s", run.ibl.seconds,
                  run.ibl.equivalencePass() ? "pass" : "FAIL",
                  run.ibl.accuracyPass() ? "pass" : "FAIL");
    out << line;
  }
  if (mutants) {
    std::snprintf(line, sizeof line, ", %d/%zu BRDF mutants caught in %.2f s", run.mutantsCaught(),
                  run.mutants.size(), run.seconds_mutants);
    out << line;
  }
  if (!run.ibl.mutants.empty()) {
    int caught = 0;
    for (const auto& m : run.ibl.mutants) caught += m.caught ? 1 : 0;
    std::snprintf(line, sizeof line, ", %d/%zu IBL mutants caught in %.1f s", caught,
                  run.ibl.mutants.size(), run.ibl.seconds_mutants);
    out << line;
  }
  if (run.ran_frame) {
    std::snprintf(line, sizeof line, ", frame %.1f s: pixel check %s", run.frame.seconds,
                  run.frame.comparison.pass() ? "pass" : "FAIL");
    out << line;
    if (!run.frame.mutants.empty()) {
      int caught = 0;
      for (const auto& m : run.frame.mutants) caught += m.caught ? 1 : 0;
      std::snprintf(line, sizeof line, ", %d/%zu frame mutants caught in %.1f s", caught,
                    run.frame.mutants.size(), run.frame.seconds_mutants);
      out << line;
    }
  }
  out << ")\n";
  return pass ? kExitPass : kExitCheckFailed;
}

}  // namespace pbrcheck::cli
